// GUI tests of a plot's x axis (docs/gui.md "Results"): a plot panel's x choice puts route position s or
// another channel (here Y against Q: the left wheel's lateral force against its normal force) on the
// abscissa, in display units, and the plotted points are the file's. Screenshot in
// build/screenshots/result_y_against_q.png.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QTest>

#include "core/results/result_file.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

// Chooses `data` in the panel's x choice as a user does (the activated signal of the combo box).
void chooseX(widgets::PlotPanel& plot, const QString& data) {
  auto* combo = plot.xAxisChoice();
  const int index = combo->findData(data);
  ASSERT_GE(index, 0) << data.toStdString() << " is not offered";
  combo->setCurrentIndex(index);
  emit combo->activated(index);
}

TEST(ResultAxesGui, YAgainstQAndAgainstRoutePositionAreTheFilesData) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto file = testing::shortRun(testing::scratchDir(), "klingel-3s", 3.0, 0.004);
  widgets::MainWindow window;
  window.newScenario();
  testing::showWindow(window);
  const auto result = testing::openAndWait(window, file);
  ASSERT_TRUE(result);
  const std::string y_path = "/wheelset1/contact/left/fy", q_path = "/wheelset1/contact/left/fn";
  window.plotChannel(result->id, QString::fromStdString(y_path));
  ASSERT_TRUE(testing::waitIdle(window));
  auto* plot = window.currentPlot();
  ASSERT_NE(plot, nullptr);
  EXPECT_EQ(plot->shownSpec().x_label, "time t [s]");
  EXPECT_GT(plot->xAxisChoice()->count(), 10);  // time, s and the result's channels

  const results::ResultFile reader(file);
  const auto y = reader.read(y_path), q = reader.read(q_path), s = reader.read("/wheelset1/x");
  ASSERT_EQ(y.size(), result->time.size());
  ASSERT_LT(y.size(), widgets::PlotPanel::kDisplayPoints);  // shown undecimated: every point compares

  chooseX(*plot, QString::fromStdString(q_path));
  ASSERT_TRUE(testing::waitIdle(window));
  EXPECT_EQ(plot->xAxis(), q_path);
  ASSERT_EQ(plot->shownSpec().curves.size(), 1u) << plot->message().toStdString();
  const auto& yq = plot->shownSpec().curves[0];
  EXPECT_EQ(plot->shownSpec().x_label, q_path + " [kN]");
  EXPECT_EQ(yq.label, y_path + " [kN]");
  ASSERT_EQ(yq.x.size(), y.size());
  for (size_t i = 0; i < y.size(); ++i) {
    ASSERT_DOUBLE_EQ(yq.x[i], q[i] * 1e-3) << i;
    ASSERT_DOUBLE_EQ(yq.y[i], y[i] * 1e-3) << i;
  }
  QTest::qWait(200);
  const QImage shot = testing::windowPicture(window, {plot->view()});
  testing::saveScreenshot(testing::regionOf(shot, window, plot), "result_y_against_q.png");

  chooseX(*plot, "s");
  ASSERT_TRUE(testing::waitIdle(window));
  ASSERT_EQ(plot->shownSpec().curves.size(), 1u);
  EXPECT_EQ(plot->shownSpec().x_label, "route position s [m]");
  const auto& ys = plot->shownSpec().curves[0];
  ASSERT_EQ(ys.x.size(), s.size());
  for (size_t i = 0; i < s.size(); i += 50) EXPECT_DOUBLE_EQ(ys.x[i], s[i]) << i;
  EXPECT_GT(ys.x.back() - ys.x.front(), 10.0);  // the wheelset travelled

  chooseX(*plot, "");
  ASSERT_TRUE(testing::waitIdle(window));
  EXPECT_EQ(plot->shownSpec().x_label, "time t [s]");
  EXPECT_DOUBLE_EQ(plot->shownSpec().curves[0].x.back(), result->time.back());
}

}  // namespace
}  // namespace railflex
