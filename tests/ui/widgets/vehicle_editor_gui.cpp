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
#include <QToolButton>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "core/base/json_file.h"
#include "core/base/schema.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/property_editor.h"
#include "ui/widgets/scenario_document.h"
#include "ui/widgets/scenario_tree.h"
#include "ui/widgets/vehicle_editor_actions.h"
#include "ui/widgets/vtk_opengl_widget.h"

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
  auto doc = railflex::readJsonFile(RAILFLEX_SOURCE_DIR "/examples/bogie.json");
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

TEST_F(VehicleEditorGui, VisualMeshFileIsChosenWithTheBrowseButton) {
  open(kBogie);
  auto& w = *window_;
  w.scenarioTree()->selectPointer("/vehicle/bodies/4");
  settle();
  const auto folder = std::filesystem::path(RAILFLEX_SOURCE_DIR) / "examples";
  widgets::setFileChooser([&](QWidget*, const schema::Field& f, const QString& start) {
    EXPECT_EQ(f.key, "visual");
    EXPECT_EQ(std::filesystem::path(start.toStdString()), folder) << "starts in the scenario's folder";
    return QString::fromStdString((folder / "meshes" / "frame.obj").string());
  });
  auto* editor = w.findChild<widgets::PropertyEditor*>();
  ASSERT_NE(editor, nullptr);
  auto* button = editor->findChild<QToolButton*>("browse_visual");
  ASSERT_NE(button, nullptr) << "no browse button for the visual mesh";
  button->click();
  settle();
  widgets::setFileChooser({});
  EXPECT_EQ(w.document()->value("/vehicle/bodies/4/visual"), "meshes/frame.obj");
  w.document()->undoStack()->undo();
  EXPECT_EQ(w.document()->value("/vehicle/bodies/4/visual"), "") << "the box again";
}

// Where the world point p shows in the scene view, in widget coordinates (for QTest mouse events).
QPoint widgetPointOf(const widgets::MainWindow& w, const Eigen::Vector3d& p) {
  vtkRenderer* renderer = w.scene().renderer();
  renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  const int height = w.sceneView()->renderWindow()->GetSize()[1];
  const double ratio = w.sceneView()->devicePixelRatioF();
  return QPoint(static_cast<int>(d[0] / ratio), static_cast<int>((height - 1 - d[1]) / ratio));
}

TEST_F(VehicleEditorGui, ClickingAnObjectInTheViewSelectsIt) {
  open(kBogie);
  auto& w = *window_;
  auto* side = w.findChild<QAction*>("camera_side");
  ASSERT_NE(side, nullptr);
  side->trigger();
  settle();
  w.sceneView()->renderWindow()->Render();
  // The side view looks along y at the wheels: a point on the near wheel's disc, clear of the axle box
  // that sits on the axle (0.3 m long), and a point on the bogie frame's side (2.1 m wide, 0.9 m up).
  const auto& pose = w.scene().wheelsetPose(0);
  const double* camera = w.scene().renderer()->GetActiveCamera()->GetPosition();
  const double near_side = camera[1] > 0 ? 1.0 : -1.0;
  const QPoint on_wheel = widgetPointOf(w, {pose.x + 0.32, near_side * 0.75, pose.z});
  w.scenarioTree()->selectPointer("/vehicle/force_elements/0");  // opening selects the first wheelset
  settle();
  QTest::mouseClick(w.sceneView(), Qt::LeftButton, {}, on_wheel);
  settle();
  EXPECT_EQ(w.scenarioTree()->selectedPointer(), "/vehicle/wheelsets/0");
  EXPECT_EQ(w.scene().highlighted(), "/vehicle/wheelsets/0");

  const QPoint on_frame = widgetPointOf(w, {0.0, near_side * 1.05, 0.9});
  QTest::mouseClick(w.sceneView(), Qt::LeftButton, {}, on_frame);
  settle();
  EXPECT_EQ(w.scenarioTree()->selectedPointer(), "/vehicle/bodies/4") << "the frame";

  // A drag rotates the camera and selects nothing; a click on the sky leaves the selection alone.
  QTest::mousePress(w.sceneView(), Qt::LeftButton, {}, on_wheel);
  QTest::mouseMove(w.sceneView(), on_wheel + QPoint(40, 0));
  QTest::mouseRelease(w.sceneView(), Qt::LeftButton, {}, on_wheel + QPoint(40, 0));
  settle();
  EXPECT_EQ(w.scenarioTree()->selectedPointer(), "/vehicle/bodies/4");
  QTest::mouseClick(w.sceneView(), Qt::LeftButton, {}, QPoint(w.sceneView()->width() / 2, 3));
  settle();
  EXPECT_EQ(w.scenarioTree()->selectedPointer(), "/vehicle/bodies/4");
}

}  // namespace
}  // namespace railflex
