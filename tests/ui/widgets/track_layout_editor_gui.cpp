// GUI tests of the track layout editor under Xvfb (xcb platform): the methods paper's route built row by
// row through the element table as a user would, its end position and heading checked against the closed
// form, undo, the validation messages for bad values, the irregularities and the elastic-track deflection
// computed off the GUI thread, the Tools menu entry of the main window; screenshots in build/screenshots/.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QPainter>
#include <QSet>
#include <QStatusBar>
#include <QTabWidget>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include "core/base/schema.h"
#include "core/track/elastic_track.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/scene/track_structure_view.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/scenario_document.h"
#include "ui/widgets/track_document.h"
#include "ui/widgets/track_irregularity_panel.h"
#include "ui/widgets/track_layout_editor.h"
#include "ui/widgets/track_property_panel.h"
#include "ui/widgets/track_route_table.h"
#include "ui/widgets/track_structure_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex {
namespace {

using widgets::TrackLayoutEditor;
using widgets::TrackRouteTable;

QApplication& application() {
  return testing::guiApplication();
}

QImage screenshot(QWidget& window) {
  return testing::windowPicture(window);
}

QString screenshotFile(const char* name) {
  return QString::fromStdString((testing::screenshotFolder() / name).string());
}

int pixelsNear(const QImage& image, QColor colour) {
  return testing::pixelsNear(image, colour);
}

QAction* actionNamed(QWidget& window, const QString& text) {
  for (auto* action : window.findChildren<QAction*>())
    if (action->text() == text) return action;
  return nullptr;
}

// Closed form of the paper route's end (as tests/core/track/alignment_validation.cpp): the entry clothoid
// by the Fresnel integrals (power series, Abramowitz & Stegun 7.3.11/13), the arc by the circle, the exit
// clothoid as the mirrored entry one, the straight.
struct Pose {
  double x, y, heading;
};
Pose paperRouteEnd() {
  const double R = 300, L = 50, Lc = 200, A = std::sqrt(R * L);
  const long double k = A * std::sqrt(std::numbers::pi_v<long double>), t = L / k;
  const long double a = std::numbers::pi_v<long double> / 2 * t * t;
  long double term = t, C = 0, S = 0;
  for (int n = 0; n < 60; ++n) {
    C += term / (4 * n + 1);
    const long double t_s = term * a / (2 * n + 1);
    S += t_s / (4 * n + 3);
    term = -t_s * a / (2 * n + 2);
  }
  const double cx = static_cast<double>(k * C), cy = static_cast<double>(k * S);
  const double th1 = L / (2 * R);
  double x = 10 + cx, y = cy, h = th1;
  // Arc.
  x += R * (std::sin(h + Lc / R) - std::sin(h));
  y += R * (std::cos(h) - std::cos(h + Lc / R));
  h += Lc / R;
  // Exit clothoid: seen backwards from its end (heading he, curvature 0) it is the entry clothoid turning
  // the other way, so its chord is (cx, -cy) in the frame of its end heading.
  const double he = h + th1;
  x += cx * std::cos(he) + cy * std::sin(he);
  y += cx * std::sin(he) - cy * std::cos(he);
  h = he;
  x += 1000 * std::cos(h);
  y += 1000 * std::sin(h);
  return {x, y, h};
}

void setCell(TrackRouteTable* table, int row, int column, const QString& text) {
  ASSERT_NE(table->item(row, column), nullptr) << "row " << row << " column " << column;
  table->item(row, column)->setText(text);  // as typed into the cell: itemChanged commits it
  QTest::qWait(20);                         // the queued refresh
}

TEST(TrackLayoutEditorGui, BuildsThePaperRouteUndoesAndReportsBadValues) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  TrackLayoutEditor editor;
  editor.setTrack({{"route", {{"elements", {{{"type", "straight"}, {"length", 100.0}}}}}}});
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  QTest::qWait(50);
  auto* table = editor.routeTable();
  ASSERT_EQ(table->rowCount(), 1);

  // Build the paper route through the table and the toolbar.
  int edits = 0;
  QObject::connect(&editor, &TrackLayoutEditor::trackEdited, [&](const nlohmann::json&) { ++edits; });
  setCell(table, 0, TrackRouteTable::kLength, "10");
  for (const char* type : {"transition", "curve", "transition", "straight"}) {
    QAction* add = actionNamed(editor, QString("Add %1").arg(type));
    ASSERT_NE(add, nullptr) << type;
    add->trigger();
    QTest::qWait(20);
  }
  ASSERT_EQ(table->rowCount(), 5);
  setCell(table, 2, TrackRouteTable::kLength, "200");
  setCell(table, 2, TrackRouteTable::kRadius, "300");
  setCell(table, 2, TrackRouteTable::kCant, "0.1");
  setCell(table, 4, TrackRouteTable::kLength, "1000");
  EXPECT_GE(edits, 9);
  const nlohmann::json expected = {
      {{"type", "straight"}, {"length", 10.0}},
      {{"type", "transition"}, {"length", 50.0}},
      {{"type", "curve"}, {"length", 200.0}, {"radius", 300.0}, {"direction", "left"}, {"cant", 0.1}},
      {{"type", "transition"}, {"length", 50.0}},
      {{"type", "straight"}, {"length", 1000.0}}};
  EXPECT_EQ(editor.document()->elements(), expected);
  EXPECT_TRUE(editor.document()->issues().empty());
  EXPECT_EQ(table->item(4, TrackRouteTable::kStart)->text(), "310.00");

  // End position and heading shown against the closed form (heading 250/300 rad exactly).
  const Pose closed = paperRouteEnd();
  EXPECT_NEAR(closed.heading, 250.0 / 300.0, 1e-15);
  ASSERT_TRUE(editor.endPoint().has_value());
  EXPECT_NEAR(editor.endPoint()->x, closed.x, 1e-6);
  EXPECT_NEAR(editor.endPoint()->y, closed.y, 1e-6);
  EXPECT_NEAR(editor.endPoint()->heading, closed.heading, 1e-12);
  const QString summary = editor.summaryLabel()->text();
  EXPECT_TRUE(summary.contains(QString("x = %1 m").arg(closed.x, 0, 'f', 4))) << summary.toStdString();
  EXPECT_TRUE(summary.contains(QString("y = %1 m").arg(closed.y, 0, 'f', 4))) << summary.toStdString();
  EXPECT_TRUE(summary.contains(QString("heading = %1 rad").arg(closed.heading, 0, 'f', 6))) << summary.toStdString();
  EXPECT_TRUE(summary.contains("1310.000 m")) << summary.toStdString();

  // An edit and its undo (Ctrl+Z in the editor window).
  setCell(table, 2, TrackRouteTable::kRadius, "250");
  EXPECT_NEAR(editor.endPoint()->heading, (25.0 + 200.0 + 25.0) / 250, 1e-12);  // transitions turn L / (2R)
  QApplication::setActiveWindow(&editor);                                       // no window manager under Xvfb
  table->setFocus();
  QTest::keyClick(table, Qt::Key_Z, Qt::ControlModifier);
  QTest::qWait(20);
  EXPECT_EQ(editor.document()->value("/route/elements/2/radius"), 300.0);
  EXPECT_EQ(table->item(2, TrackRouteTable::kRadius)->text(), "300");
  EXPECT_NEAR(editor.endPoint()->heading, closed.heading, 1e-12);

  // A bad value is kept, highlighted and named by row and field; the end is not shown then.
  setCell(table, 2, TrackRouteTable::kLength, "-5");
  ASSERT_FALSE(editor.document()->issues().empty());
  EXPECT_EQ(editor.document()->issues().front().location, "/route/elements/2/length");
  EXPECT_EQ(table->item(2, TrackRouteTable::kLength)->background().color(), QColor(255, 205, 205));
  const QString problem = editor.problemList()->item(0)->text();
  EXPECT_TRUE(problem.startsWith("Row 3 (curve), Length: ")) << problem.toStdString();
  EXPECT_FALSE(editor.endPoint().has_value());
  EXPECT_TRUE(editor.summaryLabel()->text().contains("problems"));
  const QImage bad = screenshot(editor);
  bad.save(screenshotFile("track_layout_editor_bad_value.png"));
  editor.document()->undoStack()->undo();
  QTest::qWait(20);
  EXPECT_TRUE(editor.document()->issues().empty());

  // Text that is not a number is refused with a status message; the value stays.
  setCell(table, 2, TrackRouteTable::kLength, "abc");
  EXPECT_EQ(editor.document()->value("/route/elements/2/length"), 200.0);
  EXPECT_TRUE(editor.statusBar()->currentMessage().contains("Row 3 (curve), Length: \"abc\" is not a number"))
      << editor.statusBar()->currentMessage().toStdString();

  // A straight turned into a curve needs a radius: the message names the row and the field.
  auto* type = qobject_cast<QComboBox*>(table->cellWidget(0, TrackRouteTable::kType));
  ASSERT_NE(type, nullptr);
  type->setCurrentText("curve");
  QTest::qWait(20);
  ASSERT_FALSE(editor.document()->issues().empty());
  EXPECT_TRUE(editor.problemList()->item(0)->text().startsWith("Row 1 (curve), Radius: a curve needs"))
      << editor.problemList()->item(0)->text().toStdString();
  editor.document()->undoStack()->undo();
  QTest::qWait(20);
  EXPECT_EQ(editor.document()->elements(), expected);

  // The curve selected: highlighted in the plan view.
  table->setCurrentCell(2, TrackRouteTable::kRadius);
  QTest::qWait(200);
  const QImage shot = screenshot(editor);
  const QString file = screenshotFile("track_layout_editor.png");
  shot.save(file);
  const QImage plan = shot.copy(QRect(editor.planView()->mapTo(&editor, QPoint(0, 0)), editor.planView()->size()));
  EXPECT_GT(pixelsNear(plan, QColor(255, 127, 14)), 300)
      << "no highlighted curve in the plan view; see " << file.toStdString();
  EXPECT_GT(pixelsNear(plan, QColor(31, 119, 180)), 300)
      << "no centre line in the plan view; see " << file.toStdString();
}

TEST(TrackLayoutEditorGui, IrregularitiesAndDeflectionAreComputedOffTheGuiThread) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  TrackLayoutEditor editor;  // opens on the default track: the paper route, ORE B176 high, elastic track
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  EXPECT_TRUE(QTest::qWaitFor([&] { return !editor.isBusy(); }, 30000)) << "the workers did not finish";
  const auto& data = editor.irregularityPanel()->data();
  ASSERT_FALSE(data.s.empty());
  EXPECT_EQ(data.spectrum, "ore_b176_high");
  EXPECT_NEAR(data.channel[0].rms_signal / data.channel[0].rms_target, 1.0, 0.15);
  const double deflection = editor.structurePanel()->structureScene().maxDeflection();
  EXPECT_GT(deflection, 0.6e-3);
  EXPECT_LT(deflection, 2.5e-3);

  editor.tabs()->setCurrentIndex(1);
  QTest::qWait(200);
  screenshot(editor).save(screenshotFile("track_layout_editor_irregularities.png"));
  editor.tabs()->setCurrentIndex(2);
  QTest::qWait(200);
  const QImage model = screenshot(editor);
  model.save(screenshotFile("track_layout_editor_track_model.png"));
  auto* view = editor.structurePanel()->sceneView();
  const QImage scene3d = model.copy(QRect(view->mapTo(&editor, QPoint(0, 0)), view->size()));
  EXPECT_GT(pixelsNear(scene3d, QColor(26, 71, 204)), 100) << "no deflection colouring in the 3D view";

  // A run feeds the track state: one wheel of 80 kN per rail at x = 10 m, the section starting at s = 100 m.
  const track::ElasticTrack elastic(track::ElasticTrackSpec{}, 1.5);
  const auto run = scene::deflectionOf(elastic, scene::staticDeflection(elastic, {{10.0, 80e3}}));
  double largest = 0;
  for (double w : run.rail[0]) largest = std::max(largest, std::abs(w));
  editor.structurePanel()->showRunDeflection(run, 100.0, 1.25);
  EXPECT_NEAR(editor.structurePanel()->structureScene().maxDeflection(), largest, 1e-12);
  EXPECT_FALSE(editor.structurePanel()->deflectionToggle()->isChecked());
  QTest::qWait(100);
  screenshot(editor).save(screenshotFile("track_layout_editor_run_deflection.png"));

  // An edit while the worker may run: the stale result is dropped, the last one shown.
  editor.document()->edit("/irregularities/seed", 7, "seed");
  editor.document()->edit("/irregularities/spectrum", "fra_class_4", "spectrum");
  QTest::qWait(20);  // the queued refresh starts the debounce timer
  EXPECT_TRUE(QTest::qWaitFor([&] { return !editor.isBusy(); }, 30000));
  EXPECT_EQ(editor.irregularityPanel()->data().spectrum, "fra_class_4");
}

TEST(TrackLayoutEditorGui, RouteFromATableFileIsShownNotEditedAsElements) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  const auto dir = std::filesystem::path(RAILFLEX_BINARY_DIR) / "track_layout_editor_gui";
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "arc.csv");
    csv << "s,curvature,cant\n0,0.002,0\n100,0.002,0\n";  // a left circle of R = 500 m, 100 m long
  }
  TrackLayoutEditor editor;
  editor.setTrack({{"route", {{"table_file", "arc.csv"}}}}, dir);
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  QTest::qWait(50);
  ASSERT_TRUE(editor.endPoint().has_value());
  EXPECT_NEAR(editor.endPoint()->heading, 0.2, 1e-12);
  EXPECT_NEAR(editor.endPoint()->x, 500 * std::sin(0.2), 1e-9);
  EXPECT_NEAR(editor.endPoint()->y, 500 * (1 - std::cos(0.2)), 1e-9);
  EXPECT_FALSE(editor.routeTable()->isEnabled());
  EXPECT_TRUE(editor.summaryLabel()->text().contains("Route from the table"));
  EXPECT_TRUE(QTest::qWaitFor([&] { return !editor.isBusy(); }, 30000));
}

TEST(TrackLayoutEditorGui, FileFieldsAreChosenWithTheBrowseButton) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  const auto dir = std::filesystem::path(RAILFLEX_BINARY_DIR) / "track_layout_editor_gui";
  std::filesystem::create_directories(dir / "measured");
  {
    std::ofstream csv(dir / "measured" / "run1.csv");
    csv << "s,vertical\n0,0\n100,0.001\n";
  }
  TrackLayoutEditor editor;
  editor.setTrack({{"route", {{"elements", {{{"type", "straight"}, {"length", 100.0}}}}}},
                   {"irregularities", {{"source", "measured"}}}},
                  dir);
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  QString offered_start;
  QString answer = QString::fromStdString((dir / "measured" / "run1.csv").string());
  widgets::setFileChooser([&](QWidget*, const schema::Field& f, const QString& start) {
    EXPECT_EQ(f.key, "file");
    offered_start = start;
    return answer;
  });
  auto browse = [&] {
    auto* button = editor.irregularityPanel()->properties()->findChild<QToolButton*>("browse_file");
    EXPECT_NE(button, nullptr) << "no browse button for the measured irregularity file";
    if (button) button->click();
    QTest::qWait(30);
  };
  browse();
  EXPECT_EQ(offered_start.toStdString(), dir.string()) << "the dialog starts in the track's folder";
  // Inside the folder: stored relative to it, as scenario files keep file names.
  EXPECT_EQ(editor.document()->value("/irregularities/file"), "measured/run1.csv");
  answer = "/opt/elsewhere/run2.csv";
  browse();
  EXPECT_EQ(QString::fromStdString((dir / "measured" / "run1.csv").string()), offered_start)
      << "the dialog starts at the current file";
  EXPECT_EQ(editor.document()->value("/irregularities/file"), "/opt/elsewhere/run2.csv") << "outside: absolute";
  editor.document()->undoStack()->undo();
  EXPECT_EQ(editor.document()->value("/irregularities/file"), "measured/run1.csv");
  answer.clear();  // cancelled: nothing changes
  browse();
  EXPECT_EQ(editor.document()->value("/irregularities/file"), "measured/run1.csv");
  widgets::setFileChooser({});
  EXPECT_TRUE(QTest::qWaitFor([&] { return !editor.isBusy(); }, 30000));
}

// A run on the elastic track feeds the track layout window: its 3D structure view shows the rails and
// sleepers deflected under the running wheelset (the engine's track state, not the static preview).
TEST(TrackLayoutEditorGui, RunOnTheElasticTrackShowsItsDeflection) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(QString(RAILFLEX_SOURCE_DIR) + "/examples/elastic-track.json"));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QAction* action = actionNamed(window, "&Track Layout...");
  ASSERT_NE(action, nullptr);
  action->trigger();
  QTest::qWait(100);
  auto* editor = window.findChild<TrackLayoutEditor*>();
  ASSERT_NE(editor, nullptr);
  EXPECT_TRUE(QTest::qWaitFor([&] { return !editor->isBusy(); }, 30000));
  // The example's track has no route (a straight of its length), as scenarios may: the editor reads it.
  for (const auto& issue : editor->document()->issues()) ADD_FAILURE() << issue.location << ": " << issue.message;
  window.runAction()->trigger();
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.lastOutcome().has_value(); }, 90000)) << "the run did not finish";
  ASSERT_TRUE(window.lastOutcome().has_value());
  EXPECT_EQ(window.lastOutcome()->status, engine::RunStatus::Completed) << window.lastOutcome()->message;
  QTest::qWait(100);
  auto* panel = editor->structurePanel();
  EXPECT_FALSE(panel->deflectionToggle()->isChecked()) << "the static preview still shows, not the run";
  // A 1.5 t wheelset (7.4 kN per wheel) deflects the ballasted track by tenths of a millimetre.
  EXPECT_GT(panel->structureScene().maxDeflection(), 2e-5);
  EXPECT_LT(panel->structureScene().maxDeflection(), 2e-3);
  for (auto* tabs : editor->findChildren<QTabWidget*>())
    for (int i = 0; i < tabs->count(); ++i)
      if (tabs->tabText(i) == "Track model") tabs->setCurrentIndex(i);
  QTest::qWait(200);
  screenshot(*editor).save(screenshotFile("track_layout_editor_live_run.png"));
}

TEST(TrackLayoutEditorGui, ToolsMenuOpensTheEditor) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  widgets::MainWindow window;
  window.newScenario();
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QAction* action = actionNamed(window, "&Track Layout...");
  ASSERT_NE(action, nullptr);
  EXPECT_EQ(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T));
  action->trigger();
  QTest::qWait(50);
  auto* editor = window.findChild<TrackLayoutEditor*>();
  ASSERT_NE(editor, nullptr);
  EXPECT_TRUE(editor->isVisible());
  // The editor shows the scenario's own track object.
  EXPECT_EQ(editor->track(), window.document()->value("/track"));
  EXPECT_TRUE(QTest::qWaitFor([&] { return !editor->isBusy(); }, 30000));
  editor->close();
}

// The editor works on the scenario's track: its edits are scenario edits (undoable in the main window,
// which the editor then follows), and opening another scenario shows that one's track.
TEST(TrackLayoutEditorGui, EditsAreEditsOfTheScenario) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  application();
  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(QString(RAILFLEX_SOURCE_DIR) + "/examples/curve-bogie.json"));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  actionNamed(window, "&Track Layout...")->trigger();
  QTest::qWait(50);
  auto* editor = window.findChild<TrackLayoutEditor*>();
  ASSERT_NE(editor, nullptr);
  const nlohmann::json original = window.document()->value("/track");
  ASSERT_EQ(editor->track(), original);
  const nlohmann::json elements = original["route"]["elements"];
  ASSERT_GE(elements.size(), 3u);
  size_t curve = 0;
  while (curve < elements.size() && elements[curve]["type"] != "curve") ++curve;
  ASSERT_LT(curve, elements.size());
  const std::string radius = "/route/elements/" + std::to_string(curve) + "/radius";

  editor->document()->edit(radius, 750.0, "radius");
  QTest::qWait(80);
  EXPECT_EQ(window.document()->value("/track" + radius), 750.0);
  EXPECT_TRUE(window.document()->isModified());
  EXPECT_TRUE(window.document()->issues().empty()) << window.document()->issues().front().toString();

  window.document()->undoStack()->undo();  // undone in the main window: the editor follows
  QTest::qWait(80);
  EXPECT_EQ(window.document()->value("/track"), original);
  EXPECT_EQ(editor->track(), original);

  ASSERT_TRUE(window.openFile(QString(RAILFLEX_SOURCE_DIR) + "/examples/bogie.json"));
  QTest::qWait(80);
  EXPECT_EQ(editor->track(), window.document()->value("/track"));
  EXPECT_TRUE(QTest::qWaitFor([&] { return !editor->isBusy(); }, 30000));
  editor->close();
}

}  // namespace
}  // namespace railflex
