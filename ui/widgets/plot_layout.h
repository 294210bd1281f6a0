#pragma once
// The plot layout of a scenario (docs/gui.md "Plot layouts"): the plot panels (their channels, x axis, PSD
// view and PSD settings) saved beside the scenario as `<scenario stem>.plots.json`, so that opening the
// scenario and a result of it again shows the same plots. Channels are kept by path, not by run: the layout
// applies to whichever result of the scenario is opened. A file of its own, because the scenario format is
// strict (unknown fields are errors) and a plot layout is not part of what a run computes.
#include <filesystem>
#include <string>
#include <vector>

#include "ui/widgets/plot_spec.h"

namespace railflex::widgets {

struct PlotLayoutEntry {
  std::vector<std::string> channels;
  PlotOptions options;  // psd, x_axis, welch, f_min, f_max (not units: a preference of the user's)
};

// `<folder>/<stem>.plots.json` for `<folder>/<stem>.json`.
std::filesystem::path plotLayoutFile(const std::filesystem::path& scenario_file);
// Writes atomically; throws SystemError when it cannot.
void writePlotLayout(const std::filesystem::path& file, const std::vector<PlotLayoutEntry>& plots);
// Throws InputError naming the file and the JSON pointer of a field that is wrong.
std::vector<PlotLayoutEntry> readPlotLayout(const std::filesystem::path& file);

}  // namespace railflex::widgets
