// GUI tests of the vehicle editor, on the real main window under Xvfb: force elements appear in the tree
// and the property panel, selecting an item highlights it in the 3D view, Add / Duplicate / Delete are
// undoable edits, and bodies with visual mesh files are drawn with them (a bad file: the box and a
// warning, no crash).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <QAction>
#include <QTableWidget>
#include <QTest>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>

#include "core/model/json_file.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/property_editor.h"
#include "ui/widgets/scenario_document.h"
#include "ui/widgets/scenario_tree.h"
#include "ui/widgets/vehicle_editor_actions.h"

namespace railflex {
namespace {

const QString kBogie = QString(RAILFLEX_SOURCE_DIR) + "/examples/bogie.json";

size_t arraySize(const widgets::MainWindow& window, const std::string& pointer) {
  const auto v = window.document()->value(pointer);
  return v.is_array() ? v.size() : 0;
}

int treeItemsUnder(widgets::ScenarioTree* tree, const std::string& prefix) {
  int n = 0;
  for (QTreeWidgetItemIterator it(tree); *it; ++it) {
    const std::string p = (*it)->data(0, Qt::UserRole + 1).toString().toStdString();  // the item's pointer
    if (p.rfind(prefix, 0) == 0 && p.find('/', prefix.size()) == std::string::npos) ++n;
  }
  return n;
}

// Lets the queued document signals (tree and scene rebuild, selection of new items) run.
void settle() {
  QTest::qWait(80);
}

class VehicleEditorGui : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
    testing::guiApplication();
    window_ = std::make_unique<widgets::MainWindow>();
    window_->vehicleActions()->setConfirmDeletes(false);
  }
  void open(const QString& file) {
    ASSERT_TRUE(window_->openFile(file));
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    settle();
  }
  std::unique_ptr<widgets::MainWindow> window_;
};

TEST_F(VehicleEditorGui, ForceElementsAreListedDrawnAndHighlighted) {
  open(kBogie);
  auto& w = *window_;
  EXPECT_EQ(treeItemsUnder(w.scenarioTree(), "/vehicle/force_elements/"), 8);
  // 8 force elements and 4 joints drawn.
  EXPECT_EQ(w.scene().connectionCount(), 12u);

  w.scenarioTree()->selectPointer("/vehicle/force_elements/0");
  settle();
  EXPECT_EQ(w.scene().highlighted(), "/vehicle/force_elements/0");
  // The property panel shows the spring's own fields (type, name, bodies, points, spring and damper).
  auto* table = w.findChild<widgets::PropertyEditor*>();
  ASSERT_NE(table, nullptr);
  EXPECT_GE(table->rowCount(), 10);

  w.scenarioTree()->selectPointer("/vehicle/bodies/4/mass");  // a field of the frame: the frame is highlighted
  settle();
  EXPECT_EQ(w.scene().highlighted(), "/vehicle/bodies/4");

  // The highlight orange covers the frame, and nothing is orange once the frame is deselected.
  const QColor orange(240, 110, 30);
  const QImage frame_shot = testing::windowPicture(w, {w.sceneView()});
  EXPECT_GT(testing::pixelsNear(testing::regionOf(frame_shot, w, w.sceneView()), orange, 90), 20000);
  w.scenarioTree()->selectPointer("/vehicle/force_elements/0");
  settle();
  const QImage shot = testing::windowPicture(w, {w.sceneView(), w.plotView()});
  const auto file = testing::screenshotFolder() / "vehicle_editor.png";
  shot.save(QString::fromStdString(file.string()));
  const QImage view = testing::regionOf(shot, w, w.sceneView());
  EXPECT_GT(testing::colourCount(view), 60) << "the 3D view shows no scene; see " << file;
  // Only the spring is orange now: a few hundred pixels, not the frame's tens of thousands.
  const int spring_pixels = testing::pixelsNear(view, orange, 90);
  EXPECT_GT(spring_pixels, 30) << "the highlighted spring is not seen; see " << file;
  EXPECT_LT(spring_pixels, 5000) << "the frame is still highlighted; see " << file;
}

TEST_F(VehicleEditorGui, AddDuplicateDeleteAreUndoable) {
  open(kBogie);
  auto& w = *window_;
  auto* undo = w.document()->undoStack();

  w.vehicleActions()->addBodyAction()->trigger();
  settle();
  ASSERT_EQ(arraySize(w, "/vehicle/bodies"), 6u);
  EXPECT_EQ(w.scenarioTree()->selectedPointer(), "/vehicle/bodies/5") << "the new body is selected";
  EXPECT_EQ(w.document()->value("/vehicle/bodies/5/name"), "body1");
  EXPECT_TRUE(w.document()->issues().empty()) << w.document()->issues().front().toString();
  undo->undo();
  settle();
  EXPECT_EQ(arraySize(w, "/vehicle/bodies"), 5u);

  w.scenarioTree()->selectPointer("/vehicle/force_elements/0");
  settle();
  ASSERT_TRUE(w.vehicleActions()->duplicateAction()->isEnabled());
  w.vehicleActions()->duplicateAction()->trigger();
  settle();
  ASSERT_EQ(arraySize(w, "/vehicle/force_elements"), 9u);
  EXPECT_EQ(w.document()->value("/vehicle/force_elements/8/name"), "spring1_left1");
  EXPECT_EQ(w.document()->value("/vehicle/force_elements/8/type"), "point_to_point");
  EXPECT_TRUE(w.document()->issues().empty());
  EXPECT_EQ(w.scene().connectionCount(), 13u) << "the copy is drawn";

  EXPECT_EQ(w.scenarioTree()->selectedPointer(), "/vehicle/force_elements/8");
  w.vehicleActions()->deleteAction()->trigger();
  settle();
  EXPECT_EQ(arraySize(w, "/vehicle/force_elements"), 8u);
  undo->undo();
  settle();
  EXPECT_EQ(arraySize(w, "/vehicle/force_elements"), 9u);
  undo->undo();
  settle();
  EXPECT_EQ(arraySize(w, "/vehicle/force_elements"), 8u);

  // Deleting a body that others refer to leaves those marked as problems until fixed.
  w.scenarioTree()->selectPointer("/vehicle/bodies/4");
  settle();
  w.vehicleActions()->deleteAction()->trigger();
  settle();
  EXPECT_EQ(arraySize(w, "/vehicle/bodies"), 4u);
  EXPECT_FALSE(w.document()->issues().empty());
  undo->undo();
  settle();
  EXPECT_TRUE(w.document()->issues().empty());
}

TEST_F(VehicleEditorGui, VisualMeshFilesAreDrawnAndBadOnesFallBackToTheBox) {
  const auto dir = std::filesystem::path(RAILFLEX_BINARY_DIR) / "vehicle_editor_gui";
  std::filesystem::create_directories(dir);
  // A 2 x 1 x 0.3 m slab as a Wavefront OBJ (8 vertices, 12 triangles), written here by hand.
  {
    std::ofstream obj(dir / "frame.obj");
    obj << "# test frame\n";
    for (double x : {-1.0, 1.0})
      for (double y : {-0.5, 0.5})
        for (double z : {-0.15, 0.15}) obj << "v " << x << ' ' << y << ' ' << z << '\n';
    const int faces[12][3] = {{1, 2, 4}, {1, 4, 3}, {5, 7, 8}, {5, 8, 6}, {1, 5, 6}, {1, 6, 2},
                              {3, 4, 8}, {3, 8, 7}, {1, 3, 7}, {1, 7, 5}, {2, 6, 8}, {2, 8, 4}};
    for (const auto& f : faces) obj << "f " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    std::ofstream bad(dir / "broken.obj");
    bad << "this is not a mesh\n";
  }
  auto doc = model::readJsonFile(RAILFLEX_SOURCE_DIR "/examples/bogie.json");
  doc["vehicle"]["bodies"][4]["visual"] = "frame.obj";
  std::ofstream(dir / "bogie_visual.json") << doc.dump(2);
  doc["vehicle"]["bodies"][4]["visual"] = "broken.obj";
  std::ofstream(dir / "bogie_broken_visual.json") << doc.dump(2);

  open(QString::fromStdString((dir / "bogie_visual.json").string()));
  EXPECT_TRUE(window_->scene().warnings().empty()) << window_->scene().warnings().front();

  open(QString::fromStdString((dir / "bogie_broken_visual.json").string()));
  ASSERT_EQ(window_->scene().warnings().size(), 1u);
  EXPECT_NE(window_->scene().warnings().front().find("broken.obj"), std::string::npos)
      << window_->scene().warnings().front();
  EXPECT_EQ(window_->scene().connectionCount(), 12u) << "the rest of the vehicle is still drawn";
}

}  // namespace
}  // namespace railflex
