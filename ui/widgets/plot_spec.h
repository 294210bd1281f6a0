#pragma once
// Results in the GUI (docs/gui.md "Results"): an open result file as the browser and the plots see it, and
// the chart of any channels of any open results (against time, route position or another channel, or as
// their PSD), computed from the files on a worker.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <QString>

#include "core/results/power_spectrum.h"
#include "core/results/result_display.h"
#include "core/results/result_file.h"
#include "ui/scene/channel_chart.h"

namespace railflex::widgets {

// An open result file. Immutable once loaded; shared by the browser, the plots and their workers (the
// HDF5 library here is built thread-safe, reads from workers are serialized inside it).
struct OpenResult {
  int id = 0;
  std::filesystem::path file;
  QString label;  // the run folder's name (or the file's), names the run in legends
  results::RunInfo info;
  std::vector<results::ChannelInfo> channels;
  std::vector<double> time;  // for the playback slider
  double steps = 0;          // solver steps (0 when the file has none yet)
  std::shared_ptr<const results::ResultFile> reader;

  bool isRunning() const { return info.status == "running"; }
};
// Reads a result file's channel list, run information and time (call on a worker: it touches the disk).
// Throws InputError when it is not a result file.
std::shared_ptr<OpenResult> loadResult(const std::filesystem::path& file, int id);
// The same open result read again, through a new reader of its file (a run still writing it, status
// running): status, time and solver steps as flushed since. Throws InputError when the file cannot be read
// now (the run is flushing it). Call on a worker.
std::shared_ptr<OpenResult> reloadResult(const OpenResult& result);

// MIME type of channels dragged from the browser: lines "<result id>\t<channel path>".
inline constexpr const char* kChannelMime = "application/x-railflex-channels";

struct PlotCurve {
  std::shared_ptr<const OpenResult> result;
  std::string path;
};
// How a plot panel shows its curves (the x-axis and PSD choices are saved in the plot layout, plot_layout.h).
struct PlotOptions {
  bool psd = false;
  // The abscissa of the time view: "" time t [s]; "s" the route position s [m] (the first wheelset's
  // /NAME/x, "distance along the track"); else a channel path, in its display unit (e.g. Y against Q).
  std::string x_axis;
  results::UnitSystem units = results::UnitSystem::Engineering;
  results::WelchSettings welch;  // PSD: wanted resolution (segment length) and window
  double f_min = 0, f_max = 0;   // PSD: frequencies shown [Hz]; f_max 0: up to fs/2
};
// The route-position channel of a result: the first "/NAME/x" (distance along the track), or "".
std::string routePositionChannel(const std::vector<results::ChannelInfo>& channels);

// The chart of `curves`: values in display units (results::displayUnit in `units`), each channel in its colour and
// each run in its line style; legend "<path> [unit]", prefixed by the run's label when the curves come
// from more than one run. psd: Welch PSD (results::welch, as `railflex psd`) on log-log axes, each label
// with its rms. max_points > 0 decimates every curve to about that many points (min/max per bucket).
// Reads the files: call on a worker. Throws InputError (e.g. a PSD of non-uniform samples).
scene::ChartSpec plotSpec(const std::vector<PlotCurve>& curves, const PlotOptions& options, size_t max_points);
// The spec's curves as CSV: one abscissa column when all curves share it, else an (x, y) pair per curve.
std::string chartCsv(const scene::ChartSpec& spec);

}  // namespace railflex::widgets
