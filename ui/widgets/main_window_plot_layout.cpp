// The main window's plot layout (docs/gui.md "Plot layouts", plot_layout.h): the plot panels saved beside
// the scenario with it, and shown again for the first result opened after the scenario.
#include <algorithm>

#include <QLabel>
#include <QStatusBar>

#include "core/base/error.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/plot_layout.h"
#include "ui/widgets/result_plot_panel.h"
#include "ui/widgets/scenario_document.h"

namespace railflex::widgets {

bool MainWindow::savePlotLayout() {
  if (document_->file().empty()) return false;
  std::vector<PlotLayoutEntry> layout;
  for (const auto* plot : plots()) {
    if (plot->curves().empty()) continue;
    PlotLayoutEntry entry;
    for (const auto& c : plot->curves())
      if (std::find(entry.channels.begin(), entry.channels.end(), c.path) == entry.channels.end())
        entry.channels.push_back(c.path);
    entry.options = plot->options();
    layout.push_back(std::move(entry));
  }
  // No plot shows a channel (e.g. no result is open): an earlier layout is kept, not emptied.
  if (layout.empty()) return false;
  const auto file = plotLayoutFile(document_->file());
  try {
    writePlotLayout(file, layout);
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("The plot layout was not saved: %1").arg(e.what()), 15000);
    return false;
  }
  plot_layout_pending_ = false;  // what is shown is the layout now
  return true;
}

void MainWindow::applyPlotLayout(const std::shared_ptr<const OpenResult>& result) {
  if (!plot_layout_pending_ || document_->file().empty()) return;
  plot_layout_pending_ = false;
  const auto file = plotLayoutFile(document_->file());
  std::vector<PlotLayoutEntry> layout;
  try {
    layout = readPlotLayout(file);
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("The plot layout is not shown: %1").arg(e.what()), 15000);
    return;
  }
  std::vector<PlotPanel*> free;  // panels without curves are filled first
  for (auto* p : plots())
    if (p->curves().empty()) free.push_back(p);
  int missing = 0;
  for (const auto& entry : layout) {
    PlotPanel* panel = nullptr;
    if (!free.empty()) {
      panel = free.front();
      free.erase(free.begin());
    } else {
      panel = newPlot();
    }
    PlotOptions options = entry.options;
    options.units = preferences_.units;
    panel->setOptions(options);
    for (const auto& path : entry.channels) {
      const bool present =
          std::any_of(result->channels.begin(), result->channels.end(), [&](const auto& c) { return c.path == path; });
      if (present)
        panel->addChannel(result, path);
      else
        ++missing;
    }
  }
  if (missing > 0)
    statusBar()->showMessage(
        tr("Plot layout %1: %n channel(s) not in %2", "", missing).arg(toQString(file.filename()), result->label),
        15000);
}

}  // namespace railflex::widgets
