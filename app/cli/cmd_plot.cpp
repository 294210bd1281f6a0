// railflex plot RESULT.h5 [RESULT.h5 ...] --channel PATH [--channel PATH ...] [--psd] [--from T --to T] --out PNG
// [--size WxH]: a chart of result channels against time, or of their PSD on log axes (Welch,
// core/results/power_spectrum.h), rendered offscreen (needs X: xvfb-run, as snapshot). With several result
// files every channel is drawn from each, labelled by its run (runs compared, e.g. two approaches).
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/cli/command.h"
#include "app/cli/image_size.h"
#include "core/base/error.h"
#include "core/results/power_spectrum.h"
#include "core/results/result_file.h"
#include "ui/scene/channel_chart.h"
#include "ui/scene/snapshot.h"

namespace railflex::cli {
namespace {

struct Options {
  std::vector<std::string> results;
  std::vector<std::string> channels;
  bool psd = false;
  double from = -1, to = -1;
  double resolution = 0;
  std::string out;
  std::string size = "1200x700";
};

// A run's name in a legend: the folder of a `results.h5` (what `railflex run --out` makes), else the file's stem.
std::string runLabel(const std::filesystem::path& file) {
  return file.filename() == "results.h5" && file.has_parent_path() ? file.parent_path().filename().string()
                                                                   : file.stem().string();
}

// Adds the curves of `o.channels` from one result file to `spec`.
void addCurves(const Options& o, const std::string& result, bool labelled, scene::ChartSpec& spec, std::string& unit,
               bool& one_unit) {
  const results::ResultFile file(result);
  const std::vector<double> time = file.read("/time");
  const auto window = results::sampleWindow(time, o.from, o.to);
  const size_t first = window.first, last = window.last;
  if (window.size() < (o.psd ? 16u : 2u))
    throw InputError(result, "--from/--to",
                     fmt::format("{} samples in the window: a chart needs at least {}", window.size(), o.psd ? 16 : 2));
  const double dt = o.psd ? results::uniformStep(time, window, result) : 0.0;
  for (const auto& path : o.channels) {
    const results::ChannelInfo* info = &file.channel(path);
    if (!spec.curves.empty() && info->unit != unit) one_unit = false;
    unit = info->unit;
    const std::vector<double> values = file.read(path);
    scene::ChartCurve curve;
    curve.label = info->unit.empty() ? path : fmt::format("{} [{}]", path, info->unit);
    if (labelled) curve.label = fmt::format("{}: {}", runLabel(result), curve.label);
    if (o.psd) {
      results::WelchSettings settings;
      settings.resolution = o.resolution;
      const auto s = results::welch(std::span<const double>(values.data() + first, last - first), dt, settings);
      curve.x = s.frequency;
      curve.y = s.psd;
      curve.label += fmt::format(", rms {:.4g}", s.rms);
    } else {
      curve.x.assign(time.begin() + static_cast<long>(first), time.begin() + static_cast<long>(last));
      curve.y.assign(values.begin() + static_cast<long>(first), values.begin() + static_cast<long>(last));
    }
    spec.curves.push_back(std::move(curve));
  }
}

int plot(const Options& o) {
  const auto [width, height] = parseImageSize(o.size);
  scene::ChartSpec spec;
  std::string unit;
  bool one_unit = true;
  for (const auto& result : o.results) addCurves(o, result, o.results.size() > 1, spec, unit, one_unit);
  const std::string unit_text = one_unit && !unit.empty() ? unit : "";
  if (o.psd) {
    spec.title = "Power spectral density";
    spec.x_label = "frequency f [Hz]";
    spec.y_label = unit_text.empty() ? "PSD [unit^2/Hz]" : fmt::format("PSD [{}^2/Hz]", unit_text);
    spec.log_x = spec.log_y = true;
  } else {
    spec.title = o.channels.size() == 1 ? o.channels.front() : "Result channels";
    spec.x_label = "time t [s]";
    spec.y_label = unit_text.empty() ? "value (units in the legend)" : fmt::format("value [{}]", unit_text);
  }
  scene::requireDisplay();  // before any VTK rendering object is made
  scene::ChannelChart chart;
  chart.show(spec);
  scene::renderPng(chart.renderer(), width, height, o.out);
  std::cout << "plot: " << std::filesystem::absolute(o.out).lexically_normal().string() << '\n';
  return kOk;
}

const RegisterCommand registration{
    "plot", "Chart of result channels against time, or their PSD (offscreen PNG; needs X: xvfb-run)",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("RESULT", o->results, "Result file(s) (.h5); with several, every channel from each")->required();
      app.add_option("--channel", o->channels, "Channel path (repeatable)")->required();
      app.add_flag("--psd", o->psd, "Plot the PSD of each channel (Welch) on log axes");
      app.add_option("--from", o->from, "Start of the time window [s]");
      app.add_option("--to", o->to, "End of the time window [s]");
      app.add_option("--resolution", o->resolution, "PSD bin width [Hz] (as railflex psd)");
      app.add_option("--out", o->out, "PNG file to write")->required();
      app.add_option("--size", o->size, "Image size WIDTHxHEIGHT [pixels] (default 1200x700)");
      return [o] { return plot(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
