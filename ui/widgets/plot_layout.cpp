#include "ui/widgets/plot_layout.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/base/json_file.h"

namespace railflex::widgets {

namespace {
constexpr const char* kFormat = "railflex-plot-layout";
constexpr int kVersion = 1;

const char* windowName(results::SpectralWindow w) {
  return w == results::SpectralWindow::Rectangular ? "rectangular" : "hann";
}
}  // namespace

std::filesystem::path plotLayoutFile(const std::filesystem::path& scenario_file) {
  return scenario_file.parent_path() / (scenario_file.stem().string() + ".plots.json");
}

void writePlotLayout(const std::filesystem::path& file, const std::vector<PlotLayoutEntry>& plots) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : plots)
    list.push_back({{"channels", p.channels},
                    {"x_axis", p.options.x_axis},
                    {"psd", p.options.psd},
                    {"psd_resolution", p.options.welch.resolution},
                    {"psd_window", windowName(p.options.welch.window)},
                    {"psd_f_min", p.options.f_min},
                    {"psd_f_max", p.options.f_max}});
  writeJsonFile(file, {{"format", kFormat}, {"version", kVersion}, {"plots", list}});
}

std::vector<PlotLayoutEntry> readPlotLayout(const std::filesystem::path& file) {
  const nlohmann::json doc = readJsonFile(file);
  const std::string name = file.string();
  if (!doc.is_object() || doc.value("format", std::string()) != kFormat)
    throw InputError(name, "/format", fmt::format("expected \"{}\"", kFormat));
  if (doc.value("version", 0) != kVersion)
    throw InputError(name, "/version", fmt::format("expected {} (a newer RailFlex wrote it?)", kVersion));
  if (!doc.contains("plots") || !doc["plots"].is_array()) throw InputError(name, "/plots", "expected an array");
  std::vector<PlotLayoutEntry> plots;
  for (size_t i = 0; i < doc["plots"].size(); ++i) {
    const auto& p = doc["plots"][i];
    const std::string at = fmt::format("/plots/{}", i);
    PlotLayoutEntry entry;
    try {
      entry.channels = p.at("channels").get<std::vector<std::string>>();
      entry.options.x_axis = p.value("x_axis", std::string());
      entry.options.psd = p.value("psd", false);
      entry.options.welch.resolution = p.value("psd_resolution", 0.0);
      entry.options.f_min = p.value("psd_f_min", 0.0);
      entry.options.f_max = p.value("psd_f_max", 0.0);
      const std::string window = p.value("psd_window", std::string("hann"));
      if (window != "hann" && window != "rectangular")
        throw InputError(name, at + "/psd_window", "expected \"hann\" or \"rectangular\", got \"" + window + "\"");
      entry.options.welch.window =
          window == "rectangular" ? results::SpectralWindow::Rectangular : results::SpectralWindow::Hann;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(name, at,
                       std::string("expected channels (an array of paths), x_axis, psd, psd_resolution, "
                                   "psd_window, psd_f_min, psd_f_max: ") +
                           e.what());
    }
    plots.push_back(std::move(entry));
  }
  return plots;
}

}  // namespace railflex::widgets
