#include "core/results/result_file.h"

#include <hdf5.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/base/json_file.h"

namespace railflex::results {

namespace {
hid_t id(long long v) {
  return static_cast<hid_t>(v);
}

std::string readTextAttribute(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  hid_t type = H5Aget_type(attr);
  std::string value(H5Tget_size(type), '\0');
  hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, value.size());
  H5Aread(attr, mem, value.data());
  H5Tclose(mem), H5Tclose(type), H5Aclose(attr);
  return value.substr(0, value.find('\0'));
}

// A scalar string dataset, "" when the file has none there (or it cannot be read).
std::string readText(hid_t fid, const char* path) {
  if (H5Lexists(fid, "run", H5P_DEFAULT) <= 0 || H5Lexists(fid, path, H5P_DEFAULT) <= 0) return {};
  hid_t d = H5Dopen2(fid, path, H5P_DEFAULT);
  if (d < 0) return {};
  H5Drefresh(d);  // a run still writing (SWMR) rewrites its status at the end
  hid_t type = H5Dget_type(d);
  std::string value(H5Tget_size(type), '\0');
  hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, value.size());
  const herr_t status = H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.data());
  H5Tclose(mem), H5Tclose(type), H5Dclose(d);
  return status < 0 ? std::string() : value.substr(0, value.find('\0'));
}

// Read-only, in SWMR mode first (a run still writing), else plainly (a finished or killed run's file).
hid_t openForReading(const std::filesystem::path& file) {
  const hid_t fid = H5Fopen(file.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  return fid >= 0 ? fid : H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
}
}  // namespace

RunStatus readRunStatus(const std::filesystem::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  RunStatus run;
  const hid_t fid = openForReading(file);
  if (fid < 0) {
    run.problem = file.string() + ": not an HDF5 file (or damaged)";
    return run;
  }
  run.status = readText(fid, "/run/status");
  if (run.status.empty())
    run.problem = file.string() + ": no /run/status";
  else
    run.message = readText(fid, "/run/message");
  H5Fclose(fid);
  return run;
}

ResultFile::ResultFile(const std::filesystem::path& file) : file_(file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "", "file does not exist");
  fid_ = openForReading(file);
  if (fid_ < 0) throw InputError(file.string(), "", "not an HDF5 file (or damaged)");
  if (H5Lexists(id(fid_), "time", H5P_DEFAULT) <= 0 || H5Lexists(id(fid_), "run", H5P_DEFAULT) <= 0) {
    H5Fclose(id(fid_));
    fid_ = -1;
    throw InputError(file.string(), "", "not a RailFlex result file (no /time or /run)");
  }
  // /run/channels lists the channel paths in the order the run defined them, one per line.
  std::istringstream list(readText(id(fid_), "/run/channels"));
  for (std::string path; std::getline(list, path);) {
    if (path.empty()) continue;
    hid_t d = H5Dopen2(id(fid_), path.c_str(), H5P_DEFAULT);
    if (d < 0) continue;
    channels_.push_back({path, readTextAttribute(d, "unit"), readTextAttribute(d, "description")});
    H5Dclose(d);
  }
}

ResultFile::~ResultFile() {
  if (fid_ >= 0) H5Fclose(id(fid_));
}

std::vector<double> ResultFile::read(const std::string& path) const {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // per thread: a worker reads what another opened
  hid_t d = H5Dopen2(id(fid_), path.c_str(), H5P_DEFAULT);
  if (d < 0) throw InputError(file_.string(), path, "no such dataset in the result file");
  H5Drefresh(d);
  hid_t space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> values(static_cast<size_t>(std::max<hssize_t>(n, 0)));
  const herr_t status = n > 0 ? H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) : 0;
  H5Sclose(space), H5Dclose(d);
  // Never zeros in place of data: a damaged file, or one a run has written past this handle's end of file.
  if (status < 0) throw InputError(file_.string(), path, "cannot read the dataset (damaged, or written since opened)");
  return values;
}

std::vector<double> ResultFile::readSample(const std::vector<std::string>& paths, size_t sample) const {
  std::vector<double> values(paths.size(), std::numeric_limits<double>::quiet_NaN());
  const hsize_t offset[1] = {static_cast<hsize_t>(sample)}, count[1] = {1};
  hid_t mem = H5Screate_simple(1, count, nullptr);
  for (size_t k = 0; k < paths.size(); ++k) {
    hid_t d = H5Dopen2(id(fid_), paths[k].c_str(), H5P_DEFAULT);
    if (d < 0) continue;
    H5Drefresh(d);
    hid_t space = H5Dget_space(d);
    if (H5Sget_simple_extent_ndims(space) == 1 && static_cast<hsize_t>(H5Sget_simple_extent_npoints(space)) > sample) {
      H5Sselect_hyperslab(space, H5S_SELECT_SET, offset, nullptr, count, nullptr);
      double v = 0;
      if (H5Dread(d, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, &v) >= 0) values[k] = v;
    }
    H5Sclose(space), H5Dclose(d);
  }
  H5Sclose(mem);
  return values;
}

RunInfo ResultFile::runInfo() const {
  RunInfo info;
  info.status = readText(id(fid_), "/run/status");
  info.message = readText(id(fid_), "/run/message");
  info.program_version = readText(id(fid_), "/run/program_version");
  info.scenario = readText(id(fid_), "/run/scenario");
  info.scenario_file = readText(id(fid_), "/run/scenario_file");
  const auto wall = read("/run/wall_seconds");
  info.wall_seconds = wall.empty() ? 0 : wall[0];
  return info;
}

double ResultFile::solverStatistic(const std::string& name) const {
  const auto v = read("/solver/" + name);
  return v.empty() ? 0 : v[0];
}

bool ResultFile::hasTrackDeformation() const {
  return H5Lexists(id(fid_), "track_deformation", H5P_DEFAULT) > 0 &&
         H5Lexists(id(fid_), "/track_deformation/q", H5P_DEFAULT) > 0;
}

long ResultFile::trackDeformationSamples() const {
  return hasTrackDeformation() ? static_cast<long>(read("/track_deformation/time").size()) : 0;
}

std::vector<double> ResultFile::trackDeformationTimes() const {
  return hasTrackDeformation() ? read("/track_deformation/time") : std::vector<double>{};
}

TrackDeformationFrame ResultFile::readTrackDeformation(long sample) const {
  const auto times = trackDeformationTimes();
  if (sample < 0 || sample >= static_cast<long>(times.size()))
    throw InputError(file_.string(), "/track_deformation",
                     fmt::format("no deformation sample {} (the file has {})", sample, times.size()));
  TrackDeformationFrame frame;
  frame.t = times[static_cast<size_t>(sample)];
  frame.origin = read("/track_deformation/origin")[static_cast<size_t>(sample)];
  hid_t d = H5Dopen2(id(fid_), "/track_deformation/q", H5P_DEFAULT);
  H5Drefresh(d);
  hid_t space = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  frame.q.resize(dims[1]);
  const hsize_t offset[2] = {static_cast<hsize_t>(sample), 0}, count[2] = {1, dims[1]};
  H5Sselect_hyperslab(space, H5S_SELECT_SET, offset, nullptr, count, nullptr);
  hid_t mem = H5Screate_simple(2, count, nullptr);
  const herr_t status = H5Dread(d, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, frame.q.data());
  H5Sclose(mem), H5Sclose(space), H5Dclose(d);
  if (status < 0 || sample >= static_cast<long>(dims[0]))
    throw InputError(file_.string(), "/track_deformation/q", fmt::format("cannot read sample {}", sample));
  return frame;
}

TrackDeformationLayout ResultFile::trackDeformationLayout() const {
  TrackDeformationLayout layout;
  if (!hasTrackDeformation()) return layout;
  const auto ints = [&](const std::string& name) {
    const auto v = read("/track_deformation/index/" + name);
    return std::vector<int>(v.begin(), v.end());
  };
  layout.node_x = read("/track_deformation/node_x");
  layout.sleeper_x = read("/track_deformation/sleeper_x");
  const char* rails[] = {"left", "right"};
  for (int r = 0; r < 2; ++r) {
    layout.rail_w[r] = ints(fmt::format("rail_{}_w", rails[r]));
    layout.rail_v[r] = ints(fmt::format("rail_{}_v", rails[r]));
  }
  layout.sleeper_z = ints("sleeper_z");
  layout.sleeper_y = ints("sleeper_y");
  layout.sleeper_roll = ints("sleeper_roll");
  return layout;
}

const ChannelInfo& ResultFile::channel(const std::string& path) const {
  for (const auto& c : channels_)
    if (c.path == path) return c;
  throw InputError(file_.string(), path, "no such channel (see railflex export --list)");
}

SampleWindow sampleWindow(const std::vector<double>& time, double from, double to) {
  SampleWindow w{0, time.size()};
  while (w.first < time.size() && from >= 0 && time[w.first] < from - 1e-12) ++w.first;
  while (w.last > w.first && to >= 0 && time[w.last - 1] > to + 1e-12) --w.last;
  return w;
}

double uniformStep(const std::vector<double>& time, const SampleWindow& w, const std::string& file) {
  if (w.size() < 2) return 0.0;
  const double dt = (time[w.last - 1] - time[w.first]) / static_cast<double>(w.size() - 1);
  for (size_t i = w.first + 1; i < w.last; ++i)
    if (std::abs(time[i] - time[i - 1] - dt) > 1e-6 * dt)
      throw InputError(file, "/time",
                       fmt::format("the samples are not uniform (step {} s at t = {} s against {} s): a PSD needs a "
                                   "constant output rate",
                                   time[i] - time[i - 1], time[i], dt));
  return dt;
}

void exportCsv(const ResultFile& results, const std::vector<std::string>& paths, const std::filesystem::path& csv) {
  std::vector<std::string> selected = paths;
  if (selected.empty())
    for (const auto& c : results.channels()) selected.push_back(c.path);
  std::vector<std::vector<double>> columns;
  columns.push_back(results.read("/time"));
  std::ostringstream out;
  out.precision(10);
  out << "/time [s]";
  for (const auto& p : selected) {
    std::string unit;
    for (const auto& c : results.channels())
      if (c.path == p) unit = c.unit;
    columns.push_back(results.read(p));
    out << ',' << p << (unit.empty() ? "" : " [" + unit + "]");
  }
  out << '\n';
  for (size_t i = 0; i < columns[0].size(); ++i) {
    for (size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << (i < columns[c].size() ? columns[c][i] : 0.0);
    out << '\n';
  }
  railflex::writeTextFileAtomic(csv, out.str());
}

}  // namespace railflex::results
