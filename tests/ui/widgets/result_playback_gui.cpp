// GUI tests of the 3D playback of an opened result file (docs/gui.md "Results", ui/widgets/main_window_playback.cpp):
// the run's model is rebuilt from the scenario the file stores, and each slider position poses the bodies from
// that output sample, read from the file. Screenshot in build/screenshots/result_playback.png.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <QSlider>
#include <QStatusBar>
#include <QTest>

#include "core/results/result_file.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

TEST(ResultPlaybackGui, TheSliderPosesTheBodiesFromTheOpenedFile) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto file = testing::shortRun(testing::scratchDir(), "klingel-2s", 2.0, 0.004);
  widgets::MainWindow window;
  window.newScenario();
  testing::showWindow(window);
  const auto result = testing::openAndWait(window, file);
  ASSERT_TRUE(result);
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.playedResult() != nullptr; }, 20000)) << "no 3D playback";
  EXPECT_EQ(window.playedResult(), result);
  EXPECT_EQ(window.recordedSamples(), 0u);  // nothing of the run is held: each position reads its sample

  const results::ResultFile reader(file);
  const auto x = reader.read("/wheelset1/x"), y = reader.read("/wheelset1/y"), yaw = reader.read("/wheelset1/yaw");
  auto* slider = window.playbackSlider();
  ASSERT_TRUE(slider->isEnabled());
  ASSERT_EQ(slider->maximum() + 1, static_cast<int>(result->time.size()));
  for (int k : {0, 37, slider->maximum() / 2, slider->maximum()}) {
    slider->setValue(k);
    const auto& pose = window.scene().wheelsetPose(0);
    const auto i = static_cast<size_t>(k);
    EXPECT_DOUBLE_EQ(pose.x, x[i]) << "sample " << k;
    EXPECT_DOUBLE_EQ(pose.y, y[i]) << "sample " << k;
    EXPECT_DOUBLE_EQ(pose.yaw, yaw[i]) << "sample " << k;
  }
  // The bodies move with the slider: the wheelset's drawn position differs between the ends.
  slider->setValue(0);
  const Eigen::Matrix4d first = window.scene().shownPose(0);
  slider->setValue(slider->maximum());
  EXPECT_GT((window.scene().shownPose(0) - first).norm(), 1.0);  // travelled along the track
  QTest::qWait(200);
  const QImage shot = testing::windowPicture(window, {window.sceneView()});
  testing::saveScreenshot(shot, "result_playback.png");
  EXPECT_GT(testing::colourCount(testing::regionOf(shot, window, window.sceneView())), 50);
}

TEST(ResultPlaybackGui, AFileWithoutItsScenarioPlotsButSaysWhyThereIsNoPlayback) {
  ASSERT_TRUE(scene::haveDisplay());
  testing::guiApplication();
  const auto file = testing::shortRun(testing::scratchDir(), "klingel-broken", 0.5, 0.0);
  {  // The stored scenario removed: a file of an older or another tool.
    const auto fid = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(fid, 0);
    H5Ldelete(fid, "/run/scenario", H5P_DEFAULT);
    H5Fclose(fid);
  }
  widgets::MainWindow window;
  window.newScenario();
  testing::showWindow(window);
  const auto result = testing::openAndWait(window, file);
  ASSERT_TRUE(result);
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.statusBar()->currentMessage().contains("No 3D playback"); }, 20000));
  EXPECT_EQ(window.playedResult(), nullptr);
  EXPECT_TRUE(window.playbackSlider()->isEnabled());  // the plots' time marker still follows it
}

}  // namespace
}  // namespace railflex
