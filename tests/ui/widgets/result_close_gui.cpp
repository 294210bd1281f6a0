// GUI tests of closing result files (docs/gui.md "Results"): File > Close Result and the Results panel's
// Close Result button remove the result from the browser and its curves from every plot, stop its 3D
// playback, and release the file (HDF5 lets this process open it for writing only once no handle is left).
#include <gtest/gtest.h>

#include <hdf5.h>

#include <QAction>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <QTreeWidget>

#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

// Whether this process can open `file` for writing: false while a read handle of it is still open.
bool writable(const std::filesystem::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t fid = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (fid < 0) return false;
  H5Fclose(fid);
  return true;
}

TEST(ResultCloseGui, CloseRemovesTheCurvesStopsPlaybackAndReleasesTheFile) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  const auto a = testing::shortRun(dir, "run-a", 1.0, 0.002);
  const auto b = testing::shortRun(dir, "run-b", 1.0, 0.004);
  widgets::MainWindow window;
  window.newScenario();
  testing::showWindow(window);
  EXPECT_FALSE(window.closeResultAction()->isEnabled());
  auto result_a = testing::openAndWait(window, a);
  auto result_b = testing::openAndWait(window, b);
  ASSERT_TRUE(result_a && result_b);
  EXPECT_TRUE(window.closeResultAction()->isEnabled());
  EXPECT_FALSE(writable(a));  // held open for plotting
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.playedResult() != nullptr; }, 20000));
  EXPECT_EQ(window.playedResult(), result_b);  // the newest opened plays
  window.plotChannel(result_a->id, "/wheelset1/y");
  window.plotChannel(result_b->id, "/wheelset1/y");
  ASSERT_TRUE(testing::waitIdle(window));
  auto* plot = window.currentPlot();
  ASSERT_EQ(plot->curves().size(), 2u);
  ASSERT_EQ(plot->shownSpec().curves.size(), 2u);

  // The Results panel's button closes the result of the selected channel (run-a; run-b goes on playing).
  auto* browser = window.resultBrowser();
  auto* item = browser->channelItem(result_a->id, "/wheelset1/y");
  ASSERT_NE(item, nullptr);
  browser->channelTree()->setCurrentItem(item);
  const std::weak_ptr<const widgets::OpenResult> weak_a = result_a;
  result_a.reset();
  QTest::mouseClick(browser->closeButton(), Qt::LeftButton);
  ASSERT_TRUE(testing::waitIdle(window));
  EXPECT_EQ(window.openResults().size(), 1u);
  EXPECT_EQ(browser->channelTree()->topLevelItemCount(), 1);
  EXPECT_EQ(browser->channelItem(result_b->id, "/wheelset1/y") != nullptr, true);
  ASSERT_EQ(plot->curves().size(), 1u);
  EXPECT_EQ(plot->curves().front().result, result_b);
  EXPECT_EQ(plot->shownSpec().curves.size(), 1u);
  EXPECT_EQ(window.playedResult(), result_b);
  EXPECT_TRUE(QTest::qWaitFor([&] { return weak_a.expired(); }, 5000)) << "something still holds run-a";
  EXPECT_TRUE(writable(a)) << "run-a's file handle was not released";
  EXPECT_FALSE(writable(b));

  // File > Close Result closes the remaining one.
  window.closeResultAction()->trigger();
  ASSERT_TRUE(testing::waitIdle(window));
  EXPECT_TRUE(window.openResults().empty());
  EXPECT_TRUE(plot->curves().empty());
  EXPECT_FALSE(window.closeResultAction()->isEnabled());
  EXPECT_FALSE(browser->closeButton()->isEnabled());
  EXPECT_EQ(window.playedResult(), nullptr);  // the 3D view shows the scenario again
  EXPECT_FALSE(window.playbackSlider()->isEnabled());
  const std::weak_ptr<const widgets::OpenResult> weak_b = result_b;
  result_b.reset();
  EXPECT_TRUE(QTest::qWaitFor([&] { return weak_b.expired(); }, 5000));
  EXPECT_TRUE(writable(b));
  testing::saveScreenshot(testing::windowPicture(window), "result_close.png");
}

}  // namespace
}  // namespace railflex
