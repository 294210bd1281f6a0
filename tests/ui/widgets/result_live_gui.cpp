// GUI tests of live results (docs/gui.md "Results", ui/widgets/main_window_live.cpp): a result file that a
// running `railflex run` is writing (status running) is opened; its plot and the playback slider grow every
// second or so with what the run flushed, the GUI thread never waits for the reads, and the file's status
// turns completed in the browser when the run ends.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <iostream>

#include <QSlider>
#include <QTest>

#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

TEST(ResultLiveGui, ARunningFilesPlotGrowsAndTurnsCompleted) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  const pid_t pid = testing::startRailflexRun(dir, "live", 400);  // a few seconds of wall time here
  ASSERT_GT(pid, 0);
  const auto file = dir / "live" / "results.h5";
  usleep(300000);  // a first flush

  widgets::MainWindow window;
  window.newScenario();
  testing::showWindow(window);
  testing::GuiThreadGapWatch gaps;  // while the run is followed
  const auto first = testing::openAndWait(window, file);
  ASSERT_TRUE(first);
  if (first->info.status != "running") {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    GTEST_SKIP() << "the run ended before the GUI opened its file (a machine faster than planned)";
  }
  window.plotChannel(first->id, "/wheelset1/y");
  ASSERT_TRUE(testing::waitIdle(window));
  auto* plot = window.currentPlot();
  ASSERT_EQ(plot->shownSpec().curves.size(), 1u);
  const double first_end = plot->shownSpec().curves[0].x.back();
  const size_t first_samples = first->time.size();
  gaps.start();

  // Grows while the run writes: the open result, the curve's end and the slider's range.
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.openResults().back()->time.size() > first_samples; }, 10000));
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return !plot->isBusy() && plot->shownSpec().curves[0].x.back() > first_end; }, 10000));
  EXPECT_GT(window.playbackSlider()->maximum() + 1, static_cast<int>(first_samples));
  EXPECT_EQ(window.openResults().back()->id, first->id);  // the same open result, read again

  // The run ends: the browser says completed, and the last plot reaches the end time.
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window.openResults().back()->isRunning(); }, 60000));
  EXPECT_EQ(window.openResults().back()->info.status, "completed") << window.openResults().back()->info.message;
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !plot->isBusy(); }, 10000));
  QTest::qWait(300);
  gaps.stop();
  EXPECT_NEAR(plot->shownSpec().curves[0].x.back(), 400.0, 1e-6);
  EXPECT_NE(window.resultBrowser()->runInfoText().indexOf("completed"), -1);
  std::cout << "samples when opened: " << first_samples << ", at the end: " << window.openResults().back()->time.size()
            << ", largest GUI gap while following: " << gaps.largestMs() << " ms (" << gaps.largestRawMs()
            << " ms with painting)\n";
  EXPECT_LT(gaps.largestMs(), 200.0);      // 100 ms aimed at (20-35 measured, 180-230 with painting, loaded)
  EXPECT_LT(gaps.largestRawMs(), 1500.0);  // painting included: only a gross regression (see results_gui.cpp)
  testing::saveScreenshot(testing::windowPicture(window, {plot->view()}), "result_live.png");
}

}  // namespace
}  // namespace railflex
