// GUI tests of the PSD settings of a plot (docs/gui.md "Results"): in the PSD view the panel shows the
// resolution, window and frequency range; set there, the plotted spectrum is results::welch of the file's
// channel with those settings (as `railflex psd --resolution --window`, cut to the band), in display units.
// Screenshot in build/screenshots/result_psd_settings.png.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QTest>

#include "core/results/power_spectrum.h"
#include "core/results/result_file.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

TEST(ResultPsdGui, TheSettingsShapeTheSpectrumAsRailflexPsdDoes) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto file = testing::shortRun(testing::scratchDir(), "psd-run", 8.0, 0.004);
  widgets::MainWindow window;
  window.newScenario();
  testing::showWindow(window);
  const auto result = testing::openAndWait(window, file);
  ASSERT_TRUE(result);
  window.plotChannel(result->id, "/wheelset1/y");
  ASSERT_TRUE(testing::waitIdle(window));
  auto* plot = window.currentPlot();
  EXPECT_FALSE(plot->psdResolutionField()->isVisible());  // only in the PSD view
  window.psdAction()->trigger();
  ASSERT_TRUE(testing::waitIdle(window));
  ASSERT_TRUE(plot->isPsd());
  EXPECT_TRUE(plot->psdResolutionField()->isVisible());
  const size_t default_bins = plot->shownSpec().curves.at(0).x.size();

  plot->psdResolutionField()->setValue(0.5);
  auto* window_choice = plot->psdWindowChoice();
  window_choice->setCurrentIndex(window_choice->findText("rectangular"));
  emit window_choice->activated(window_choice->currentIndex());
  plot->psdMinField()->setValue(1.0);
  plot->psdMaxField()->setValue(20.0);
  ASSERT_TRUE(testing::waitIdle(window));
  EXPECT_DOUBLE_EQ(plot->options().welch.resolution, 0.5);
  EXPECT_EQ(plot->options().welch.window, results::SpectralWindow::Rectangular);

  const results::ResultFile reader(file);
  std::vector<double> y = reader.read("/wheelset1/y");
  for (double& v : y) v *= 1e3;  // mm, the display unit
  const auto& time = result->time;
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  const auto s = results::welch(y, dt, {0.5, results::SpectralWindow::Rectangular});
  EXPECT_LE(s.df, 0.5);
  std::vector<double> f, psd;
  for (size_t i = 0; i < s.frequency.size(); ++i)
    if (s.frequency[i] >= 1.0 && s.frequency[i] <= 20.0) f.push_back(s.frequency[i]), psd.push_back(s.psd[i]);
  ASSERT_EQ(plot->shownSpec().curves.size(), 1u) << plot->message().toStdString();
  const auto& curve = plot->shownSpec().curves[0];
  ASSERT_EQ(curve.x.size(), f.size());
  EXPECT_NE(curve.x.size(), default_bins);
  for (size_t i = 0; i < f.size(); ++i) {
    ASSERT_DOUBLE_EQ(curve.x[i], f[i]) << i;
    ASSERT_DOUBLE_EQ(curve.y[i], psd[i]) << i;
  }
  EXPECT_GE(curve.x.front(), 1.0);
  EXPECT_LE(curve.x.back(), 20.0);
  // The legend gives the rms of the band shown, not of the whole spectrum.
  double band = 0;
  for (double p : psd) band += p * s.df;
  char rms[64];
  std::snprintf(rms, sizeof rms, "rms %.4g in 1-20 Hz", std::sqrt(band));
  EXPECT_NE(curve.label.find(rms), std::string::npos) << curve.label << " (expected " << rms << ")";
  EXPECT_GT(std::abs(std::sqrt(band) / s.rms - 1), 1e-3);  // the band leaves something out: a different number
  QTest::qWait(200);
  const QImage shot = testing::windowPicture(window, {plot->view()});
  testing::saveScreenshot(testing::regionOf(shot, window, plot), "result_psd_settings.png");
}

}  // namespace
}  // namespace railflex
