#pragma once
// Reading RailFlex result files (HDF5, layout in core/engine/recorder.h and docs/results.md):
// the list of channels, their data, and the run's status and provenance.
#include <filesystem>
#include <string>
#include <vector>

namespace railflex::results {

struct ChannelInfo {
  std::string path;
  std::string unit;
  std::string description;
};

struct RunInfo {
  std::string status;  // running | completed | cancelled | failed
  std::string message;
  std::string program_version;
  std::string scenario;       // JSON text of the scenario that ran
  std::string scenario_file;  // absolute path it was read from ("" for older files and in-memory scenarios)
  double wall_seconds = 0;
};

// The status and message of a result file's run alone: what ResultFile::info() says of them, without reading
// the channel list (a study asks it of each of thousands of files). `problem` says why not when the file is
// no HDF5 file or has no /run/status; status is then "".
struct RunStatus {
  std::string status, message, problem;
};
RunStatus readRunStatus(const std::filesystem::path& file);

// One sample of the elastic track's deformation (/track_deformation, docs/results.md): the DOF vector q
// of track::ElasticTrack (its numbering; build the track from the run's scenario, /run/scenario) at time t
// with the section starting at route s = origin.
struct TrackDeformationFrame {
  double t = 0;       // [s]
  double origin = 0;  // [m]
  std::vector<double> q;
};

// Where the rail nodes' and sleepers' displacements are in q (-1: a constrained DOF, zero).
struct TrackDeformationLayout {
  std::vector<double> node_x, sleeper_x;  // section x [m]
  std::vector<int> rail_w[2], rail_v[2];  // per rail (0 left, 1 right) and node: vertical w, lateral v
  std::vector<int> sleeper_z, sleeper_y, sleeper_roll;
};

class ResultFile {
 public:
  // Opens for reading (also while a run is writing it); throws InputError if not a result file.
  explicit ResultFile(const std::filesystem::path& file);
  ~ResultFile();
  ResultFile(const ResultFile&) = delete;
  ResultFile& operator=(const ResultFile&) = delete;

  const std::vector<ChannelInfo>& channels() const { return channels_; }
  // The channel with `path`; throws InputError (file, path) naming the way to list them when there is none.
  const ChannelInfo& channel(const std::string& path) const;
  std::vector<double> read(const std::string& path) const;  // "/time" or a channel path
  // Output sample `sample` of each dataset in `paths` (one value each, read from the file, not the whole
  // column): what playback needs per frame. NaN for a path the file lacks or a sample it does not hold yet.
  std::vector<double> readSample(const std::vector<std::string>& paths, size_t sample) const;
  RunInfo runInfo() const;
  double solverStatistic(const std::string& name) const;  // "/solver/<name>"

  // Elastic track deformation (absent for other track models or a deformation_output_rate of 0).
  bool hasTrackDeformation() const;
  long trackDeformationSamples() const;
  std::vector<double> trackDeformationTimes() const;
  TrackDeformationFrame readTrackDeformation(long sample) const;  // throws InputError if out of range
  TrackDeformationLayout trackDeformationLayout() const;

 private:
  std::filesystem::path file_;
  long long fid_ = -1;
  std::vector<ChannelInfo> channels_;
};

// The samples [first, last) of a run's times within [from, to] (a negative bound leaves that side open).
struct SampleWindow {
  size_t first = 0, last = 0;
  size_t size() const { return last - first; }
};
SampleWindow sampleWindow(const std::vector<double>& time, double from, double to);
// The constant sampling interval of the window; throws InputError (file, "/time") at the first step that
// differs from it by more than 1e-6 of it.
double uniformStep(const std::vector<double>& time, const SampleWindow& window, const std::string& file);

// Writes the selected channels (all when `paths` is empty) as CSV with a header of path [unit].
void exportCsv(const ResultFile& results, const std::vector<std::string>& paths, const std::filesystem::path& csv);

}  // namespace railflex::results
