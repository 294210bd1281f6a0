// GUI tests: the real main window under Xvfb (xcb platform; Qt's offscreen platform crashes with
// QOpenGLWidget in Qt 6.4). A run is started through the Run action as a user would, and the
// window's picture must show the 3D scene and the plotted results.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include <QAction>
#include <QApplication>
#include <QColor>
#include <QImage>
#include <QMessageBox>
#include <QPainter>
#include <QSet>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

#include "core/results/result_file.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/property_editor.h"
#include "ui/widgets/scenario_document.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex {
namespace {

const QString kExample = QString(RAILFLEX_SOURCE_DIR) + "/examples/wheelset-klingel.json";

QApplication& application() {
  return testing::guiApplication();
}

QImage screenshot(widgets::MainWindow& window) {
  return testing::windowPicture(window, {window.sceneView(), window.plotView()});
}

using testing::colourCount;
using testing::pixelsNear;
using testing::regionOf;
using testing::screenshotFolder;

TEST(MainWindowGui, RunThroughTheUiShowsSceneAndPlots) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(kExample));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QTest::qWait(200);

  const QImage before = screenshot(window);
  before.save(QString::fromStdString((screenshotFolder() / "main_window_start.png").string()));
  EXPECT_GT(colourCount(regionOf(before, window, window.sceneView())), 60) << "the 3D view shows no scene";
  EXPECT_GT(colourCount(regionOf(before, window, window.plotView())), 4) << "the plot panel shows no axes";

  ASSERT_TRUE(window.runAction()->isEnabled());
  // Click the Run button of the toolbar, as a user would.
  QWidget* run_button = nullptr;
  for (auto* bar : window.findChildren<QToolBar*>())
    if (!run_button) run_button = bar->widgetForAction(window.runAction());
  ASSERT_NE(run_button, nullptr);
  QTest::mouseClick(run_button, Qt::LeftButton);
  EXPECT_TRUE(window.isRunning() || window.lastOutcome().has_value());
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.lastOutcome().has_value(); }, 60000)) << "the run did not finish";
  ASSERT_TRUE(window.lastOutcome().has_value());
  EXPECT_EQ(window.lastOutcome()->status, engine::RunStatus::Completed) << window.lastOutcome()->message;
  EXPECT_EQ(window.recordedSamples(), 1601u);  // 8 s at 200 Hz, both ends
  // The static equilibrium ran first, on the engine's thread (docs/methods/equilibrium.md), and the status says so.
  EXPECT_TRUE(window.lastOutcome()->equilibrium.solved);
  EXPECT_TRUE(window.statusText().contains("started in equilibrium")) << window.statusText().toStdString();
  EXPECT_TRUE(std::filesystem::exists(window.lastOutcome()->result_file));
  EXPECT_TRUE(window.runAction()->isEnabled());
  QTest::qWait(200);

  const QImage after = screenshot(window);
  const auto file = screenshotFolder() / "main_window_after_run.png";
  after.save(QString::fromStdString(file.string()));
  const QImage scene_part = regionOf(after, window, window.sceneView());
  const QImage plot_part = regionOf(after, window, window.plotView());
  EXPECT_GT(colourCount(scene_part), 60) << "the 3D view shows no scene; see " << file;
  EXPECT_GT(colourCount(plot_part), 8) << "the plot panel is uniform; see " << file;
  // The first series (lateral displacement) is drawn in the first palette colour.
  EXPECT_GT(pixelsNear(plot_part, QColor(31, 119, 180)), 400) << "no plotted line; see " << file;

  // The GUI's run path and `railflex run` give the same channels, bit for bit (DESIGN.md section 2).
  const auto cli_dir = screenshotFolder() / "cli-run";
  std::filesystem::remove_all(cli_dir);
  const std::string command = std::string(RAILFLEX_BINARY_DIR) + "/bin/railflex run " + kExample.toStdString() +
                              " --out " + cli_dir.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const results::ResultFile gui(window.lastOutcome()->result_file);
  const results::ResultFile cli(cli_dir / window.lastOutcome()->result_file.filename());
  ASSERT_EQ(gui.channels().size(), cli.channels().size());
  EXPECT_EQ(gui.read("/time"), cli.read("/time"));
  for (const auto& c : gui.channels()) EXPECT_EQ(gui.read(c.path), cli.read(c.path)) << c.path;
}

TEST(MainWindowGui, EditsAreValidatedHighlightedAndUndoable) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(kExample));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* editor = window.findChild<widgets::PropertyEditor*>();
  ASSERT_NE(editor, nullptr);
  ASSERT_EQ(editor->objectPointer(), "/vehicle/wheelsets/0");
  const int row = editor->rowOf("/vehicle/wheelsets/0/mass");
  ASSERT_GE(row, 0);

  // The user types a negative mass into the value cell.
  editor->item(row, 1)->setText("-5");
  QTest::qWait(50);
  auto* document = window.document();
  EXPECT_EQ(document->value("/vehicle/wheelsets/0/mass"), -5.0);
  EXPECT_TRUE(document->isModified());
  ASSERT_FALSE(document->issues().empty());
  EXPECT_EQ(document->issues().front().location, "/vehicle/wheelsets/0/mass");
  const QColor problem(255, 205, 205);
  EXPECT_TRUE(QTest::qWaitFor([&] { return editor->item(row, 1)->background().color() == problem; }, 5000))
      << "invalid field not highlighted";

  // Text that is not a number is refused and the cell shows the document's value again.
  editor->item(row, 1)->setText("heavy");
  QTest::qWait(50);
  EXPECT_EQ(document->value("/vehicle/wheelsets/0/mass"), -5.0);

  document->undoStack()->undo();
  EXPECT_TRUE(QTest::qWaitFor([&] { return editor->item(row, 1)->text() == "1500"; }, 5000));
  EXPECT_EQ(document->value("/vehicle/wheelsets/0/mass"), 1500.0);
  EXPECT_FALSE(document->isModified());
  EXPECT_TRUE(document->issues().empty());
  EXPECT_NE(editor->item(row, 1)->background().color(), problem);
  document->undoStack()->redo();
  QTest::qWait(50);
  EXPECT_EQ(document->value("/vehicle/wheelsets/0/mass"), -5.0);
  document->undoStack()->undo();
}

TEST(MainWindowGui, PauseHoldsTheRunAndStopCancelsIt) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(kExample));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.runAction()->trigger();
  window.pauseAction()->trigger();  // checkable: pauses
  ASSERT_TRUE(window.isRunning());
  EXPECT_TRUE(window.pauseAction()->isChecked());
  QTest::qWait(300);
  const size_t held = window.recordedSamples();
  QTest::qWait(300);
  EXPECT_TRUE(window.isRunning()) << "the run went on while paused";
  EXPECT_EQ(window.recordedSamples(), held) << "samples arrived while paused";
  EXPECT_LT(held, 1601u);
  window.stopAction()->trigger();
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.lastOutcome().has_value(); }, 20000));
  ASSERT_TRUE(window.lastOutcome().has_value());
  EXPECT_EQ(window.lastOutcome()->status, engine::RunStatus::Cancelled);
  EXPECT_TRUE(std::filesystem::exists(window.lastOutcome()->result_file)) << "a stopped run keeps its results";
  EXPECT_FALSE(window.pauseAction()->isChecked());
  EXPECT_TRUE(window.runAction()->isEnabled());
}

TEST(MainWindowGui, RunWithAnInvalidFieldShowsADialogAndSelectsTheField) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(kExample));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.document()->edit("/simulation/end_time", -1.0, "test");
  QTest::qWait(50);

  QString dialog_text;
  QTimer::singleShot(300, [&] {  // the dialog is modal: read and close it from the event loop
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      dialog_text = box->text();
      box->accept();
    }
  });
  window.runAction()->trigger();
  EXPECT_FALSE(window.isRunning());
  EXPECT_TRUE(dialog_text.contains("/simulation/end_time")) << dialog_text.toStdString();
  auto* editor = window.findChild<widgets::PropertyEditor*>();
  ASSERT_NE(editor, nullptr);
  EXPECT_EQ(editor->objectPointer(), "/simulation");
  EXPECT_EQ(editor->currentRow(), editor->rowOf("/simulation/end_time"));
  window.document()->undoStack()->undo();
}

}  // namespace
}  // namespace railflex

namespace railflex {
namespace {

// The first run of examples/elastic-wheelset.json with an empty reduction cache: the wheelset geometry is
// reduced off the GUI thread (the window keeps painting and says what it does, Stop would cancel), then
// the run starts and completes, and the reduction is in the cache for the next run.
TEST(MainWindowGui, AWheelsetGeometryIsReducedOffTheGuiThreadBeforeItsFirstRun) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  const auto cache = screenshotFolder() / "reduction-cache-gui";
  std::filesystem::remove_all(cache);
  const char* previous = std::getenv("RAILFLEX_CACHE_DIR");
  const std::string restore = previous ? previous : "";
  ::setenv("RAILFLEX_CACHE_DIR", cache.c_str(), 1);
  auto doc = nlohmann::json::parse(std::ifstream(std::string(RAILFLEX_SOURCE_DIR) + "/examples/elastic-wheelset.json"));
  doc["simulation"]["end_time"] = 0.02;
  doc["vehicle"]["wheelsets"][0]["elastic"]["geometry"] =
      std::string(RAILFLEX_SOURCE_DIR) + "/examples/elastic-wheelset-geometry.json";
  const auto file = screenshotFolder() / "elastic-first-run.json";
  std::ofstream(file) << doc.dump(2);

  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(QString::fromStdString(file.string())));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.runAction()->trigger();
  EXPECT_TRUE(window.isReducing());
  EXPECT_FALSE(window.isRunning());
  EXPECT_TRUE(window.statusText().contains("Reducing")) << window.statusText().toStdString();
  EXPECT_TRUE(window.stopAction()->isEnabled());
  // The GUI thread is free: a 100 ms wait returns in about 100 ms while the reduction runs.
  const auto t0 = std::chrono::steady_clock::now();
  QTest::qWait(100);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  screenshot(window).save(QString::fromStdString((screenshotFolder() / "main_window_reducing.png").string()));
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.lastOutcome().has_value(); }, 120000)) << "the run did not finish";
  ASSERT_TRUE(window.lastOutcome().has_value());
  EXPECT_EQ(window.lastOutcome()->status, engine::RunStatus::Completed) << window.lastOutcome()->message;
  bool cached = false;
  for (const auto& entry : std::filesystem::directory_iterator(cache)) cached |= entry.path().extension() == ".rfmodal";
  EXPECT_TRUE(cached);
  if (previous)
    ::setenv("RAILFLEX_CACHE_DIR", restore.c_str(), 1);
  else
    ::unsetenv("RAILFLEX_CACHE_DIR");
}

}  // namespace
}  // namespace railflex
