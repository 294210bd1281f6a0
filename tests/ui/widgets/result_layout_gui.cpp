// GUI tests of plot layouts saved with the scenario (docs/gui.md "Plot layouts"): File > Save writes the plot
// panels beside the scenario (<stem>.plots.json); opening the scenario and a result again shows the same
// plots (channels, x axis, PSD view and settings), drawn from the file alike. Screenshot in
// build/screenshots/result_layout_restored.png.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include <QAction>
#include <QTest>

#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/plot_layout.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

std::vector<widgets::PlotPanel*> plotsWithCurves(const widgets::MainWindow& window) {
  std::vector<widgets::PlotPanel*> out;
  for (auto* p : window.plots())
    if (!p->curves().empty()) out.push_back(p);
  return out;
}

std::vector<std::string> channelsOf(const widgets::PlotPanel& plot) {
  std::vector<std::string> paths;
  for (const auto& c : plot.curves()) paths.push_back(c.path);
  return paths;
}

TEST(ResultLayoutGui, SavedWithTheScenarioAndShownAgainWhenReopened) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  const auto scenario_file = dir / "layout.json";
  std::ofstream(scenario_file) << nlohmann::json::parse(std::ifstream(testing::exampleScenario())).dump(2);
  const auto result_file = testing::shortRun(dir, "layout-run", 3.0, 0.004);
  const auto layout_file = widgets::plotLayoutFile(scenario_file);
  ASSERT_EQ(layout_file, dir / "layout.plots.json");

  std::vector<scene::ChartSpec> before;
  {
    widgets::MainWindow window;
    ASSERT_TRUE(window.openFile(QString::fromStdString(scenario_file.string())));
    testing::showWindow(window);
    const auto result = testing::openAndWait(window, result_file);
    ASSERT_TRUE(result);
    window.plotChannel(result->id, "/wheelset1/y");
    window.plotChannel(result->id, "/wheelset1/yaw");
    window.currentPlot()->setXAxis("s");
    auto* psd = window.newPlot();
    window.plotChannel(result->id, "/wheelset1/contact/left/fy");
    widgets::PlotOptions options = psd->options();
    options.psd = true;
    options.welch.resolution = 1.0;
    options.f_max = 40;
    psd->setOptions(options);
    ASSERT_TRUE(testing::waitIdle(window));
    EXPECT_FALSE(std::filesystem::exists(layout_file));
    window.saveAction()->trigger();  // File > Save: the scenario and its plot layout
    ASSERT_TRUE(std::filesystem::exists(layout_file));
    for (auto* p : plotsWithCurves(window)) before.push_back(p->shownSpec());
    ASSERT_EQ(before.size(), 2u);
  }

  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(QString::fromStdString(scenario_file.string())));
  testing::showWindow(window);
  ASSERT_TRUE(plotsWithCurves(window).empty());  // nothing to plot before a result is open
  ASSERT_TRUE(testing::openAndWait(window, result_file));
  ASSERT_TRUE(testing::waitIdle(window));
  const auto plots = plotsWithCurves(window);
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(channelsOf(*plots[0]), (std::vector<std::string>{"/wheelset1/y", "/wheelset1/yaw"}));
  EXPECT_EQ(plots[0]->xAxis(), "s");
  EXPECT_FALSE(plots[0]->isPsd());
  EXPECT_EQ(channelsOf(*plots[1]), (std::vector<std::string>{"/wheelset1/contact/left/fy"}));
  EXPECT_TRUE(plots[1]->isPsd());
  EXPECT_DOUBLE_EQ(plots[1]->options().welch.resolution, 1.0);
  EXPECT_DOUBLE_EQ(plots[1]->options().f_max, 40);
  // The same pictures: the same curves, labels and axes.
  for (size_t k = 0; k < 2; ++k) {
    const auto& a = before[k];
    const auto& b = plots[k]->shownSpec();
    EXPECT_EQ(a.x_label, b.x_label);
    EXPECT_EQ(a.log_x, b.log_x);
    ASSERT_EQ(a.curves.size(), b.curves.size());
    for (size_t c = 0; c < a.curves.size(); ++c) {
      EXPECT_EQ(a.curves[c].label, b.curves[c].label);
      EXPECT_EQ(a.curves[c].x, b.curves[c].x);
      EXPECT_EQ(a.curves[c].y, b.curves[c].y);
    }
  }
  EXPECT_LE(plots[1]->shownSpec().curves[0].x.back(), 40.0);  // the saved frequency range
  QTest::qWait(200);
  const QImage shot = testing::windowPicture(window, {plots[0]->view(), plots[1]->view()});
  testing::saveScreenshot(shot, "result_layout_restored.png");
}

}  // namespace
}  // namespace railflex
