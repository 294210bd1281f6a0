// GUI tests of the wheelset model editor under Xvfb (xcb platform): the default wheelset's section drawn,
// an edit and its undo, a bad value reported at its field, a coarse mesh made on the worker thread with the
// same counts as fe::wheelsetMesh of the same geometry, its .vtu export, save and reopen; screenshot in
// build/screenshots/wheelset_editor.png.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDialog>
#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>

#include "core/fe/rfmodal.h"
#include "core/fe/wheelset_mesh.h"
#include "ui/gui_test_support.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/track_property_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"
#include "ui/widgets/wheelset_document.h"
#include "ui/widgets/wheelset_editor.h"

namespace railflex {
namespace {

using widgets::WheelsetEditor;

// Waits for the worker's mesh (coarse: a few seconds), processing events.
bool waitForMesh(WheelsetEditor& editor, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  while (editor.isMeshing()) {
    QTest::qWait(50);
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > seconds) return false;
  }
  return true;
}

void makeCoarse(WheelsetEditor& editor) {
  editor.propertyPanel()->commit("/mesh/element_size", "0.05");
  editor.propertyPanel()->commit("/mesh/d_alpha", QString::number(10.0 * std::numbers::pi / 180.0, 'g', 12));
}

TEST(WheelsetEditorGui, DefaultWheelsetIsValidAndItsSectionIsDrawn) {
  testing::guiApplication();
  qputenv("RAILFLEX_NO_DIALOGS", "1");
  WheelsetEditor editor;
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  EXPECT_TRUE(editor.document()->issues().empty()) << editor.document()->issues().front().toString();
  ASSERT_TRUE(editor.document()->geometry().has_value());
  const auto outline = fe::wheelsetOutline(*editor.document()->geometry());
  EXPECT_EQ(editor.sectionPlot().outlinePointCount(), static_cast<int>(outline.points.size()) + 1);  // closed
  EXPECT_EQ(editor.sectionPlot().profilePointCount(),
            static_cast<int>(outline.profile_points[0].size() + outline.profile_points[1].size()));
  EXPECT_GT(editor.sectionPlot().profilePointCount(), 20);
  // The profile (red) is on screen in the section view.
  QTest::qWait(200);
  const QImage section = editor.sectionView()->grabFramebuffer();
  EXPECT_GT(testing::pixelsNear(section, QColor(214, 39, 40)), 150);
  EXPECT_GT(testing::pixelsNear(section, QColor(45, 62, 85)), 300);
}

TEST(WheelsetEditorGui, EditUndoAndProblemAtTheField) {
  testing::guiApplication();
  qputenv("RAILFLEX_NO_DIALOGS", "1");
  WheelsetEditor editor;
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  auto* panel = editor.propertyPanel();
  ASSERT_NE(panel->itemOf("/wheel/rim_inner_radius"), nullptr);
  ASSERT_NE(panel->itemOf("/axle/segments/3/radius"), nullptr);  // array elements are editable rows
  const int outline_before = editor.sectionPlot().outlinePointCount();

  panel->commit("/wheel/rim_inner_radius", "0.38");
  EXPECT_DOUBLE_EQ(editor.document()->geometry()->wheel.rim_inner_radius, 0.38);
  EXPECT_TRUE(editor.document()->isModified());
  EXPECT_EQ(panel->itemOf("/wheel/rim_inner_radius")->text(1), "0.38");
  editor.document()->undoStack()->undo();
  EXPECT_DOUBLE_EQ(editor.document()->geometry()->wheel.rim_inner_radius, 0.40);
  EXPECT_FALSE(editor.document()->isModified());

  // A rim inside the hub: reported at the field, highlighted, the section cleared, meshing refused.
  panel->commit("/wheel/rim_inner_radius", "0.1");
  EXPECT_FALSE(editor.document()->geometry().has_value());
  ASSERT_GE(editor.problemList()->count(), 1);
  EXPECT_TRUE(editor.problemList()->item(0)->text().contains("Rim inner radius"))
      << editor.problemList()->item(0)->text().toStdString();
  EXPECT_TRUE(editor.problemList()->item(0)->text().contains("hub radius"));
  EXPECT_EQ(panel->itemOf("/wheel/rim_inner_radius")->background(1).color(), QColor(255, 205, 205));
  EXPECT_EQ(editor.sectionPlot().outlinePointCount(), 0);
  EXPECT_FALSE(editor.startMesh());
  panel->setCurrentItem(panel->itemOf("/wheel/rim_inner_radius"));
  QTest::qWait(200);
  testing::windowPicture(editor).save(
      QString::fromStdString((testing::screenshotFolder() / "wheelset_editor_bad_value.png").string()));
  // Not a number: nothing changes, the status bar says why.
  panel->commit("/wheel/nominal_radius", "abc");
  EXPECT_EQ(editor.document()->value("/wheel/nominal_radius"), 0.46);
  editor.document()->undoStack()->undo();
  EXPECT_TRUE(editor.document()->geometry().has_value());
  EXPECT_EQ(editor.sectionPlot().outlinePointCount(), outline_before);

  // Array elements (the context menu): an axle segment duplicated, another removed, both undone.
  ASSERT_TRUE(panel->duplicateArrayElement("/axle/segments/0"));  // a second journal: the hub then misses its seat
  EXPECT_EQ(editor.document()->value("/axle/segments").size(), 8u);
  EXPECT_FALSE(editor.document()->geometry().has_value());
  ASSERT_TRUE(panel->removeArrayElement("/axle/segments/1"));
  EXPECT_EQ(editor.document()->value("/axle/segments").size(), 7u);
  EXPECT_TRUE(editor.document()->geometry().has_value());
  EXPECT_FALSE(panel->removeArrayElement("/axle/segments/9"));
  editor.document()->undoStack()->undo();
  editor.document()->undoStack()->undo();
  EXPECT_EQ(editor.document()->value("/axle/segments").size(), 7u);
  EXPECT_FALSE(editor.document()->isModified());
}

TEST(WheelsetEditorGui, CoarseMeshOnTheWorkerMatchesTheCoreExportsSavesAndReopens) {
  testing::guiApplication();
  qputenv("RAILFLEX_NO_DIALOGS", "1");
  WheelsetEditor editor;
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  makeCoarse(editor);
  ASSERT_TRUE(editor.document()->geometry().has_value());
  const fe::Mesh reference = fe::wheelsetMesh(*editor.document()->geometry());

  // Cancel: the result of that run is discarded.
  ASSERT_TRUE(editor.startMesh());
  EXPECT_TRUE(editor.isMeshing());
  EXPECT_FALSE(editor.propertyPanel()->isEnabled());
  editor.cancelMesh();
  EXPECT_FALSE(editor.isMeshing());
  EXPECT_TRUE(editor.propertyPanel()->isEnabled());

  QSignalSpy finished(&editor, &WheelsetEditor::meshFinished);
  ASSERT_TRUE(editor.startMesh());
  ASSERT_TRUE(waitForMesh(editor, 60.0));
  ASSERT_EQ(finished.count(), 1);  // the cancelled run did not report
  ASSERT_TRUE(editor.mesh().has_value());
  const auto& m = *editor.mesh();
  EXPECT_EQ(m.nodeCount(), reference.nodeCount());
  EXPECT_EQ(m.countOf(fe::ElementType::Hex8), reference.countOf(fe::ElementType::Hex8));
  EXPECT_EQ(m.countOf(fe::ElementType::Wedge6), reference.countOf(fe::ElementType::Wedge6));
  EXPECT_EQ(m.revolved.section_count, 36);
  EXPECT_TRUE(editor.statisticsLabel()->text().contains(QString::number(reference.nodeCount())));
  EXPECT_EQ(editor.meshScene().shownElementCount(), m.elementCount());

  const auto dir = std::filesystem::path(RAILFLEX_BINARY_DIR) / "wheelset_editor_test";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(editor.exportMesh(dir / "coarse.vtu"));
  EXPECT_GT(std::filesystem::file_size(dir / "coarse.vtu"), 10000u);

  // Screenshot with the mesh clipped to show the section.
  auto* clip = editor.findChild<QCheckBox*>();
  ASSERT_NE(clip, nullptr);
  clip->setChecked(true);
  EXPECT_GT(editor.meshScene().shownElementCount(), m.elementCount() / 3);
  EXPECT_LT(editor.meshScene().shownElementCount(), 2 * m.elementCount() / 3);
  editor.propertyPanel()->setCurrentItem(editor.propertyPanel()->itemOf("/wheel/rim_inner_radius"));
  QTest::qWait(300);
  const QImage shot = testing::windowPicture(editor);
  EXPECT_GT(testing::colourCount(shot), 40);
  shot.save(QString::fromStdString((testing::screenshotFolder() / "wheelset_editor.png").string()));

  // Save, edit, reopen: the saved value comes back and the document is clean.
  ASSERT_TRUE(editor.saveTo(dir / "coarse_wheelset.json"));
  EXPECT_FALSE(editor.document()->isModified());
  editor.propertyPanel()->commit("/wheel/hub/radius", "0.14");
  ASSERT_TRUE(editor.openFile(dir / "coarse_wheelset.json"));
  EXPECT_FALSE(editor.document()->isModified());
  EXPECT_DOUBLE_EQ(editor.document()->geometry()->wheel.hub_radius, 0.13);
  EXPECT_DOUBLE_EQ(editor.document()->geometry()->mesh.element_size, 0.05);
  EXPECT_NO_THROW(fe::readWheelsetFile(dir / "coarse_wheelset.json"));
  // A file that is not a wheelset is refused with the window unchanged.
  EXPECT_FALSE(editor.openFile(std::filesystem::path(RAILFLEX_SOURCE_DIR) / "tests/data/fe/no_such_file.json"));
  EXPECT_EQ(editor.file(), dir / "coarse_wheelset.json");
}

TEST(WheelsetEditorGui, ProfileFileReplacesTheRunningSurface) {
  testing::guiApplication();
  qputenv("RAILFLEX_NO_DIALOGS", "1");
  WheelsetEditor editor;
  const auto before = editor.document()->geometry()->wheel.profile;
  ASSERT_TRUE(editor.importProfile(std::string(RAILFLEX_SHARED_DIR) + "/profiles/MBench_S1002_v3.prw"));
  ASSERT_TRUE(editor.document()->geometry().has_value()) << editor.document()->issues().front().toString();
  const auto& after = editor.document()->geometry()->wheel.profile;
  ASSERT_GT(after.size(), 20u);
  // The same S1002: the flange top (largest z) within 1 mm of the built-in one, ~28 mm above the tape.
  double z_before = -1, z_after = -1;
  for (const auto& p : before) z_before = std::max(z_before, p.y());
  for (const auto& p : after) z_after = std::max(z_after, p.y());
  EXPECT_NEAR(z_after, z_before, 1e-3);
  EXPECT_NEAR(z_after, 0.028, 1.5e-3);
  editor.document()->undoStack()->undo();
  EXPECT_EQ(editor.document()->geometry()->wheel.profile.size(), before.size());
  EXPECT_FALSE(editor.importProfile(std::string(RAILFLEX_SOURCE_DIR) + "/tests/data/fe/wheelset_coarse.json"));
  EXPECT_EQ(editor.document()->geometry()->wheel.profile.size(), before.size());
}

TEST(WheelsetEditorGui, ReductionOnTheWorkerWritesAModalBody) {
  testing::guiApplication();
  qputenv("RAILFLEX_NO_DIALOGS", "1");
  WheelsetEditor editor;
  editor.propertyPanel()->commit("/mesh/element_size", "0.08");
  editor.propertyPanel()->commit("/mesh/d_alpha", QString::number(15.0 * std::numbers::pi / 180.0, 'g', 12));
  const auto out = std::filesystem::path(RAILFLEX_BINARY_DIR) / "wheelset_editor_test" / "very_coarse.rfmodal";
  std::filesystem::create_directories(out.parent_path());
  std::filesystem::remove(out);
  EXPECT_FALSE(editor.startReduce(4, out));  // no mesh yet
  ASSERT_TRUE(editor.startMesh());
  ASSERT_TRUE(waitForMesh(editor, 60.0));
  QSignalSpy finished(&editor, &WheelsetEditor::reduceFinished);
  ASSERT_TRUE(editor.startReduce(4, out));
  EXPECT_TRUE(editor.isReducing());
  EXPECT_FALSE(editor.startMesh());  // one worker at a time
  ASSERT_TRUE(finished.wait(120000));
  EXPECT_FALSE(editor.isReducing());
  // 4 fixed-interface modes + 2 x 6 interface DOFs - 6 rigid modes + 12 static-correction vectors (the
  // default for a wheelset).
  ASSERT_EQ(editor.reducedFrequencies().size(), 22u) << editor.statisticsLabel()->text().toStdString();
  EXPECT_EQ(editor.reducedCorrectionVectors(), 12);
  for (size_t i = 1; i < editor.reducedFrequencies().size(); ++i)
    EXPECT_GE(editor.reducedFrequencies()[i], editor.reducedFrequencies()[i - 1]);
  EXPECT_GT(editor.reducedFrequencies().front(), 10.0);
  const auto body = fe::readRfmodal(out);
  EXPECT_EQ(body.mesh.nodeCount(), editor.mesh()->nodeCount());
  EXPECT_EQ(body.H.cols(), 22);
  EXPECT_EQ(body.static_correction, "tread");
  EXPECT_TRUE(editor.statisticsLabel()->text().contains("very_coarse.rfmodal"));
  EXPECT_TRUE(editor.statisticsLabel()->text().contains("12 of them static correction"));
  std::cout << editor.statisticsLabel()->text().toStdString() << '\n';
  // Without the correction.
  const auto plain = out.parent_path() / "very_coarse_plain.rfmodal";
  std::filesystem::remove(plain);
  ASSERT_TRUE(editor.startReduce(4, plain, fe::StaticCorrection::None));
  ASSERT_TRUE(finished.wait(120000));
  EXPECT_EQ(editor.reducedFrequencies().size(), 10u) << editor.statisticsLabel()->text().toStdString();
  EXPECT_EQ(fe::readRfmodal(plain).static_correction, "none");
  // The Reduce... dialog offers both, the correction checked.
  std::unique_ptr<QDialog> dialog(editor.createReduceDialog());
  auto* correction = dialog->findChild<QCheckBox*>("static_correction");
  ASSERT_NE(correction, nullptr);
  EXPECT_TRUE(correction->isChecked());
  ASSERT_NE(dialog->findChild<QSpinBox*>("modes"), nullptr);
  EXPECT_EQ(dialog->findChild<QSpinBox*>("modes")->value(), 20);
}

TEST(WheelsetEditorGui, ToolsMenuOpensTheEditor) {
  testing::guiApplication();
  widgets::MainWindow window;
  window.newScenario();
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QAction* action = nullptr;
  for (auto* a : window.findChildren<QAction*>())
    if (a->text() == "&Wheelset Model...") action = a;
  ASSERT_NE(action, nullptr);
  EXPECT_EQ(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
  action->trigger();
  QTest::qWait(50);
  auto* editor = window.findChild<WheelsetEditor*>();
  ASSERT_NE(editor, nullptr);
  EXPECT_TRUE(editor->isVisible());
  EXPECT_TRUE(editor->document()->issues().empty());
  editor->close();
}

}  // namespace
}  // namespace railflex
