// GUI tests of results in the main window (docs/gui.md "Results"): result files written by short headless
// runs (engine::runModel, as `railflex run`) opened as the command line opens them (MainWindow::openResult),
// a channel chosen in the browser by typing in its filter and double-clicking it, two runs in one plot,
// PNG and CSV export checked against the file, a killed run's file (status running), and the Runs list of
// a scenario whose runs go beside it. Screenshots in build/screenshots/results_*.png.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <QAction>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QLineEdit>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTreeWidget>

#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/model/scenario.h"
#include "core/results/power_spectrum.h"
#include "core/results/result_file.h"
#include "test_support.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

namespace fs = std::filesystem;
using testing::screenshotFolder;

using testing::openAndWait;
using testing::shortRun;
using testing::showWindow;
using testing::waitIdle;

void save(const QImage& image, const char* name) {
  testing::saveScreenshot(image, name);
}

TEST(ResultsGui, OpenFromTheCommandLineAndPlotAChannelChosenInTheBrowser) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  const auto file = shortRun(dir, "klingel-8s", 8.0, 0.003);  // 1601 samples
  widgets::MainWindow window;
  window.newScenario();
  showWindow(window);

  // Open + first plot, timed as the user sees it (the file is read on a worker).
  const auto start = std::chrono::steady_clock::now();
  const auto result = openAndWait(window, file);
  ASSERT_TRUE(result);
  const double open_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result->info.status, "completed");
  EXPECT_EQ(result->time.size(), 1601u);
  EXPECT_NE(window.statusText().indexOf("completed"), -1) << window.statusText().toStdString();
  auto* browser = window.resultBrowser();
  EXPECT_NE(browser->runInfoText().indexOf("completed"), -1);
  EXPECT_NE(browser->scenarioText()->toPlainText().indexOf("\"wheelset1\""), -1);  // /run/scenario, read-only
  EXPECT_TRUE(browser->scenarioText()->isReadOnly());
  const int all = browser->visibleChannelCount();
  EXPECT_EQ(all, static_cast<int>(result->channels.size()));

  // Type into the filter as a user would, then double-click the channel.
  browser->filter()->setFocus();
  QTest::keyClicks(browser->filter(), "wheelset1/y");
  EXPECT_EQ(browser->visibleChannelCount(), 2);  // y and yaw
  EXPECT_FALSE(browser->channelItem(result->id, "/wheelset1/yaw")->isHidden());
  EXPECT_TRUE(browser->channelItem(result->id, "/wheelset1/x")->isHidden());
  auto* item = browser->channelItem(result->id, "/wheelset1/y");
  ASSERT_NE(item, nullptr);
  EXPECT_FALSE(item->isHidden());
  EXPECT_EQ(item->text(1), "mm");
  EXPECT_FALSE(item->text(2).isEmpty());  // the description
  auto* tree = browser->channelTree();
  tree->scrollToItem(item);
  const QRect rect = tree->visualItemRect(item);
  const auto plot_start = std::chrono::steady_clock::now();
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, rect.center());
  QTest::mouseDClick(tree->viewport(), Qt::LeftButton, {}, rect.center());
  ASSERT_NE(window.currentPlot(), nullptr) << "double-click made no plot";
  ASSERT_TRUE(waitIdle(window));
  const double plot_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - plot_start).count();
  std::cout << "open 1601-sample file: " << open_ms << " ms, first plot: " << plot_ms << " ms\n";
  auto* plot = window.currentPlot();
  ASSERT_EQ(plot->curves().size(), 1u);
  ASSERT_EQ(plot->shownSpec().curves.size(), 1u);
  const auto& curve = plot->shownSpec().curves[0];
  EXPECT_EQ(curve.label, "/wheelset1/y [mm]");
  const results::ResultFile reader(file);
  const auto y = reader.read("/wheelset1/y");
  ASSERT_EQ(curve.y.size(), y.size());  // 1601 < the display limit: not decimated
  for (size_t i = 0; i < y.size(); i += 100) EXPECT_DOUBLE_EQ(curve.y[i], 1e3 * y[i]);
  EXPECT_EQ(plot->chart().curveCount(), 1);

  // A channel dragged from the browser onto the plot joins it (the tree's own drag data, dropped as Qt does).
  browser->filter()->clear();
  auto* fn_item = browser->channelItem(result->id, "/wheelset1/contact/left/fn");
  ASSERT_NE(fn_item, nullptr);
  std::unique_ptr<QMimeData> mime(tree->model()->mimeData({tree->indexFromItem(fn_item)}));
  ASSERT_TRUE(mime && mime->hasFormat(widgets::kChannelMime));
  const QPoint inside = plot->rect().center();
  QDragEnterEvent enter(inside, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(plot, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(inside), Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(plot, &drop);
  ASSERT_TRUE(waitIdle(window));
  ASSERT_EQ(plot->shownSpec().curves.size(), 2u);
  EXPECT_EQ(plot->shownSpec().curves[1].label, "/wheelset1/contact/left/fn [kN]");
  EXPECT_EQ(plot->shownSpec().y_label, "value (units in the legend)");

  // Playback: the slider moves the plots' time marker.
  ASSERT_TRUE(window.playbackSlider()->isEnabled());
  window.playbackSlider()->setValue(800);  // t = 4 s
  QTest::qWait(150);
  const QImage shot = testing::windowPicture(window);
  save(shot, "results_browser_plot.png");
  const QImage plot_picture = testing::regionOf(shot, window, plot->view());
  EXPECT_GT(testing::pixelsNear(plot_picture, QColor(31, 119, 180)), 200) << "no blue curve in the plot";
  EXPECT_GT(testing::pixelsNear(plot_picture, QColor(30, 30, 30), 30), 50) << "no time marker";
}

TEST(ResultsGui, TwoRunsInOnePlotWithTheirOwnLineStyles) {
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  const auto a = shortRun(dir, "klingel-y3mm", 4.0, 0.003);
  const auto b = shortRun(dir, "klingel-y6mm", 4.0, 0.006);
  widgets::MainWindow window;
  window.newScenario();
  showWindow(window);
  const auto ra = openAndWait(window, a);
  const auto rb = openAndWait(window, b);
  ASSERT_TRUE(ra && rb);
  window.plotChannel(ra->id, "/wheelset1/y");
  window.plotChannel(rb->id, "/wheelset1/y");
  ASSERT_TRUE(waitIdle(window));
  auto* plot = window.currentPlot();
  ASSERT_NE(plot, nullptr);
  ASSERT_EQ(plot->shownSpec().curves.size(), 2u);
  const auto& c0 = plot->shownSpec().curves[0];
  const auto& c1 = plot->shownSpec().curves[1];
  EXPECT_EQ(c0.label, "klingel-y3mm: /wheelset1/y [mm]");
  EXPECT_EQ(c1.label, "klingel-y6mm: /wheelset1/y [mm]");
  EXPECT_EQ(c0.colour, c1.colour);  // the same channel
  EXPECT_EQ(c0.style, scene::LineStyle::Solid);
  EXPECT_EQ(c1.style, scene::LineStyle::Dash);
  EXPECT_NEAR(c0.y[0], 3.0, 1e-9);
  EXPECT_NEAR(c1.y[0], 6.0, 1e-9);
  EXPECT_EQ(plot->chart().curveCount(), 2);
  QTest::qWait(150);
  const QImage shot = testing::windowPicture(window);
  save(shot, "results_two_runs.png");
  EXPECT_GT(testing::pixelsNear(testing::regionOf(shot, window, plot->view()), QColor(31, 119, 180)), 200);
}

std::vector<std::vector<std::string>> readCsv(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"')
        quoted = !quoted;
      else if (ch == ',' && !quoted)
        cells.push_back(std::exchange(cell, {}));
      else
        cell += ch;
    }
    cells.push_back(cell);
    rows.push_back(std::move(cells));
  }
  return rows;
}

TEST(ResultsGui, ExportPictureAndDataMatchTheFile) {
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  const auto file = shortRun(dir, "klingel-4s", 4.0, 0.003);
  widgets::MainWindow window;
  window.newScenario();
  showWindow(window);
  const auto r = openAndWait(window, file);
  ASSERT_TRUE(r);
  auto* plot = window.newPlot();
  plot->addChannel(r, "/wheelset1/y");
  plot->addChannel(r, "/wheelset1/contact/left/fn");
  ASSERT_TRUE(waitIdle(window));
  QTest::qWait(150);

  const auto png = dir / "plot.png";
  EXPECT_TRUE(plot->exportPng(QString::fromStdString(png.string())).isEmpty());
  const QImage image(QString::fromStdString(png.string()));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), plot->view()->grabFramebuffer().size());
  EXPECT_GT(testing::pixelsNear(image, QColor(31, 119, 180)), 100);  // y, blue
  EXPECT_GT(testing::pixelsNear(image, QColor(214, 39, 40)), 100);   // fn, red
  save(image, "results_export.png");

  const auto csv = dir / "plot.csv";
  QSignalSpy exported(plot, &widgets::PlotPanel::csvExported);
  plot->exportCsv(QString::fromStdString(csv.string()));
  ASSERT_TRUE(exported.wait(20000));
  EXPECT_TRUE(exported.front().at(1).toString().isEmpty()) << exported.front().at(1).toString().toStdString();
  const auto rows = readCsv(csv);
  const results::ResultFile reader(file);
  const auto t = reader.read("/time"), y = reader.read("/wheelset1/y"), fn = reader.read("/wheelset1/contact/left/fn");
  ASSERT_EQ(rows.size(), t.size() + 1);  // header, then every sample (full resolution)
  EXPECT_EQ(rows[0], (std::vector<std::string>{"time t [s]", "/wheelset1/y [mm]", "/wheelset1/contact/left/fn [kN]"}));
  for (size_t i = 0; i < t.size(); ++i) {
    ASSERT_EQ(rows[i + 1].size(), 3u);
    EXPECT_DOUBLE_EQ(std::stod(rows[i + 1][0]), t[i]);
    EXPECT_DOUBLE_EQ(std::stod(rows[i + 1][1]), 1e3 * y[i]);
    EXPECT_DOUBLE_EQ(std::stod(rows[i + 1][2]), 1e-3 * fn[i]);
  }

  // The PSD view (Plot > Power Spectral Density) on log axes, as `railflex psd` computes it.
  plot->clear();
  plot->addChannel(r, "/wheelset1/y");
  window.psdAction()->trigger();
  ASSERT_TRUE(plot->isPsd());
  ASSERT_TRUE(waitIdle(window));
  ASSERT_EQ(plot->shownSpec().curves.size(), 1u);
  EXPECT_TRUE(plot->shownSpec().log_x && plot->shownSpec().log_y);
  EXPECT_EQ(plot->shownSpec().y_label, "PSD [mm^2/Hz]");
  std::vector<double> y_mm(y);
  for (double& v : y_mm) v *= 1e3;
  const auto s = results::welch(y_mm, t[1] - t[0]);
  ASSERT_EQ(plot->shownSpec().curves[0].y.size(), s.psd.size());
  for (size_t i = 0; i < s.psd.size(); ++i) EXPECT_NEAR(plot->shownSpec().curves[0].y[i], s.psd[i], 1e-9 * s.psd[i]);
  QTest::qWait(150);
  save(testing::windowPicture(window), "results_psd.png");
  const auto psd_csv = dir / "psd.csv";
  QSignalSpy exported_psd(plot, &widgets::PlotPanel::csvExported);
  plot->exportCsv(QString::fromStdString(psd_csv.string()));
  ASSERT_TRUE(exported_psd.wait(20000));
  const auto psd_rows = readCsv(psd_csv);
  ASSERT_EQ(psd_rows.size(), s.psd.size() + 1);
  EXPECT_EQ(psd_rows[0][0], "frequency f [Hz]");
  EXPECT_DOUBLE_EQ(std::stod(psd_rows[5][1]), s.psd[4]);
}

TEST(ResultsGui, AKilledRunsFileOpensAndSaysSo) {
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  // A long run killed with SIGKILL once it has flushed: its file says "running" for ever.
  const pid_t pid = testing::startRailflexRun(dir, "killed", 2000);
  ASSERT_GT(pid, 0);
  const auto out = dir / "killed";
  usleep(2000000);  // several flushes
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  widgets::MainWindow window;
  window.newScenario();
  showWindow(window);
  // The GUI thread keeps going while the file is read and plotted: a 10 ms timer's largest gap, less the
  // painting in it (the views' drawing, which the software rasteriser here makes slow).
  testing::GuiThreadGapWatch gaps;
  gaps.start();
  QTest::qWait(50);
  gaps.reset();
  const auto start = std::chrono::steady_clock::now();
  const auto r = openAndWait(window, out / "results.h5");
  ASSERT_TRUE(r);
  const auto opened = std::chrono::steady_clock::now();
  const double open_gap_ms = gaps.largestMs();
  EXPECT_EQ(r->info.status, "running");
  EXPECT_GE(r->time.size(), 2u);  // what was flushed
  EXPECT_NE(window.statusText().indexOf("killed"), -1) << window.statusText().toStdString();
  EXPECT_NE(window.resultBrowser()->runInfoText().indexOf("killed"), -1);
  window.plotChannel(r->id, "/wheelset1/y");
  ASSERT_TRUE(waitIdle(window));
  const auto plotted = std::chrono::steady_clock::now();
  gaps.stop();
  std::cout << "open " << r->time.size() << "-sample file (" << r->channels.size()
            << " channels): " << std::chrono::duration<double, std::milli>(opened - start).count()
            << " ms, first plot: " << std::chrono::duration<double, std::milli>(plotted - opened).count()
            << " ms, largest GUI gap: " << open_gap_ms << " ms opening, " << gaps.largestMs() << " ms overall ("
            << gaps.largestRawMs() << " ms with painting)\n";
  // 100 ms aimed at (about 40 measured, 100 with painting); the margin is for a loaded machine.
  EXPECT_LT(gaps.largestMs(), 200) << "the GUI thread stalled";
  // Painting is left out above, so a view that draws far too much (say every sample undecimated) would hide
  // there: the whole gap is bounded too, loosely (llvmpipe: 100 ms idle, 380 ms seen in a loaded CI run).
  EXPECT_LT(gaps.largestRawMs(), 1500) << "painting stalled the GUI thread";
  ASSERT_EQ(window.currentPlot()->shownSpec().curves.size(), 1u);
  const auto& curve = window.currentPlot()->shownSpec().curves[0];
  EXPECT_LE(curve.y.size(), widgets::PlotPanel::kDisplayPoints);  // decimated for display
  EXPECT_DOUBLE_EQ(curve.x.back(), r->time.back());
  QTest::qWait(150);
  save(testing::windowPicture(window), "results_killed_run.png");
}

TEST(ResultsGui, RunsGoBesideTheScenarioAndAreListed) {
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  auto scenario = nlohmann::json::parse(std::ifstream(testing::exampleScenario()));
  scenario["simulation"]["end_time"] = 0.5;
  const auto scenario_file = dir / "short.json";
  std::ofstream(scenario_file) << scenario.dump(2);
  const QByteArray root = qgetenv("RAILFLEX_RESULTS_ROOT");
  qunsetenv("RAILFLEX_RESULTS_ROOT");  // the default, as users have it
  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(QString::fromStdString(scenario_file.string())));
  showWindow(window);
  QString why = "unset";
  EXPECT_EQ(window.runFolder(&why).parent_path(), dir / "results");
  EXPECT_EQ(why, "unset");  // nothing to explain: beside the scenario
  window.runAction()->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.lastOutcome().has_value(); }, 60000));
  if (!root.isEmpty()) qputenv("RAILFLEX_RESULTS_ROOT", root);
  const auto result = window.lastOutcome()->result_file;
  EXPECT_EQ(result.parent_path().parent_path(), dir / "results");
  EXPECT_EQ(result.parent_path().filename().string().rfind("short-", 0), 0u) << result;
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.runsListed() >= 1; }, 20000));
  ASSERT_TRUE(waitIdle(window));
  auto* runs = window.resultBrowser()->runList();
  ASSERT_EQ(runs->topLevelItemCount(), 1);
  EXPECT_EQ(runs->topLevelItem(0)->text(1), "completed");
  EXPECT_GT(runs->topLevelItem(0)->text(4).toInt(), 0);  // solver steps
  // The finished run is in the browser at once.
  ASSERT_FALSE(window.openResults().empty());
  EXPECT_EQ(window.openResults().back()->file, result);
  window.resultBrowser()->setCurrentIndex(1);
  QTest::qWait(100);
  save(testing::windowPicture(window), "results_runs_panel.png");
}

}  // namespace
}  // namespace railflex
