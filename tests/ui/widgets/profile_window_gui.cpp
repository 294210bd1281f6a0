// GUI tests of the profile view (Tools > Profile View...): the real window under Xvfb (xcb platform).
// It generates S1002 / 60E1, moves the lateral-shift slider to flange contact, checks the patches in the
// table and the picture, edits and undoes, saves in every format, and refuses bad files with an error
// dialog naming the file and line (no crash). Screenshots go to build/screenshots/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QMessageBox>
#include <QPainter>
#include <QSet>
#include <QSlider>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "core/profile/profile_edit.h"
#include "core/profile/profile_io.h"
#include "core/profile/standard_profiles.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/profile_window.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex {
namespace {

using profile::ProfileSide;

void ensureApplication() {
  testing::guiApplication();
}

QImage screenshot(widgets::ProfileWindow& window) {
  return testing::windowPicture(window, {window.sceneView(), window.plotView()});
}

using testing::colourCount;
using testing::regionOf;
using testing::screenshotFolder;

int flangePatches(const contact::WheelsetResult& r) {
  int n = 0;
  for (const auto* w : {&r.left, &r.right})
    for (int i = 0; i < w->count; ++i) n += std::abs(w->patches[static_cast<size_t>(i)].contact_angle) > 0.785398;
  return n;
}

// Closes the next modal message box and returns its text through `text`.
void closeNextMessageBox(QString& text) {
  QTimer::singleShot(200, [&text] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      text = box->text();
      box->accept();
    }
  });
}

std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("railflex_gui_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(ProfileWindowGui, GeneratedPairShowsFlangeContactAtSevenMillimetres) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  ensureApplication();
  widgets::ProfileWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.generateS1002();
  window.generate60E1();
  ASSERT_TRUE(window.hasContact()) << window.lastError().toStdString();
  EXPECT_EQ(window.profileOf(ProfileSide::Wheel).name(), "S1002");
  // The contact-geometry functions are computed on a worker thread: the GUI stays responsive.
  EXPECT_TRUE(window.geometryPending());
  EXPECT_TRUE(QTest::qWaitFor([&] { return !window.geometryPending(); }, 10000));
  // Centred: tread contact on both wheels, mirror-equal, no flange contact.
  const auto& centred = window.result();
  EXPECT_GE(centred.left.count, 1);
  EXPECT_EQ(centred.left.count, centred.right.count);
  EXPECT_EQ(flangePatches(centred), 0);
  EXPECT_EQ(window.patchTable()->rowCount(), centred.left.count + centred.right.count);
  // S1002 / 60E1 1:40, standard gauge: conicity at 3 mm about 0.18 (`railflex conicity` gives 0.185).
  EXPECT_GT(window.equivalentConicity(), 0.1);
  EXPECT_LT(window.equivalentConicity(), 0.3);

  // 7 mm to the left closes the flangeway clearance of the left wheel.
  window.lateralSlider()->setValue(140);
  EXPECT_TRUE(QTest::qWaitFor([&] { return std::abs(window.result().pose.y - 0.007) < 1e-9; }, 2000));
  EXPECT_NEAR(window.lateralShift(), 0.007, 1e-12);
  EXPECT_GE(flangePatches(window.result()), 1) << "no flange contact at y = 7 mm";
  const auto& r = window.result();
  ASSERT_GE(r.left.count, 1);
  EXPECT_GT(r.left.patches[0].contact_angle, 0.9);  // about 61 degrees
  QStringList labels;
  for (int i = 0; i < window.patchTable()->rowCount(); ++i) labels << window.patchTable()->item(i, 0)->text();
  EXPECT_TRUE(labels.contains("L1 flange")) << labels.join(", ").toStdString();
  EXPECT_EQ(window.patchTable()->rowCount(), r.left.count + r.right.count);

  QTest::qWait(300);
  const QImage shot = screenshot(window);
  const auto file = screenshotFolder() / "profile_window_flange.png";
  ASSERT_TRUE(shot.save(QString::fromStdString(file.string())));
  EXPECT_GT(colourCount(regionOf(shot, window, window.sceneView())), 40) << "the cross-section view is empty";
  EXPECT_GT(colourCount(regionOf(shot, window, window.plotView())), 6) << "the plots are empty";

  // Yaw: the flange contact point leads its wheel circle's lowest point (contact locus of the yawed wheel).
  window.yawBox()->setValue(5.0);
  EXPECT_TRUE(QTest::qWaitFor([&] { return std::abs(window.result().pose.yaw - 0.005) < 1e-12; }, 2000));
  ASSERT_GE(window.result().left.count, 1);
  EXPECT_GT(std::abs(window.result().left.patches[0].yaw_shift), 1e-4);
}

TEST(ProfileWindowGui, BadFilesGiveAnErrorDialogWithTheLine) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  ensureApplication();
  widgets::ProfileWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const auto before = window.profileOf(ProfileSide::Rail).points().size();

  const std::string table = writeFile("bad.csv", "y z\n-30 -5\n-20 -1\n-10 0\nten 0.5\n10 0\n20 -1\n");
  QString text;
  closeNextMessageBox(text);
  EXPECT_FALSE(window.loadProfile(ProfileSide::Rail, QString::fromStdString(table)));
  EXPECT_TRUE(text.contains("line 5")) << text.toStdString();
  EXPECT_TRUE(text.contains("bad.csv")) << text.toStdString();

  const std::string simpack = writeFile("truncated.prr",
                                        "header.begin\n type = 0\nheader.end\nspline.begin\n"
                                        "point.begin\n -30 5\n -20 1\n -10 0\n 10 0\n 20 1\n");
  text.clear();
  closeNextMessageBox(text);
  EXPECT_FALSE(window.loadProfile(ProfileSide::Rail, QString::fromStdString(simpack)));
  EXPECT_TRUE(text.contains("point.end")) << text.toStdString();

  // A wheel file opened as the rail is refused, naming what it holds.
  text.clear();
  closeNextMessageBox(text);
  EXPECT_FALSE(window.loadProfile(ProfileSide::Rail, QString(RAILFLEX_SHARED_DIR) + "/profiles/MBench_S1002_v3.prw"));
  EXPECT_TRUE(text.contains("wheel")) << text.toStdString();

  EXPECT_EQ(window.profileOf(ProfileSide::Rail).points().size(), before);  // nothing changed
  EXPECT_TRUE(window.hasContact());
  EXPECT_EQ(window.undoStack()->count(), 0);

  // The real benchmark files load (and the pair stays in contact).
  EXPECT_TRUE(window.loadProfile(ProfileSide::Wheel, QString(RAILFLEX_SHARED_DIR) + "/profiles/MBench_S1002_v3.prw"));
  EXPECT_TRUE(window.loadProfile(ProfileSide::Rail, QString(RAILFLEX_SHARED_DIR) + "/profiles/MBench_UIC60_v3.ban"));
  EXPECT_TRUE(window.hasContact()) << window.lastError().toStdString();
  EXPECT_GE(window.result().left.count, 1);
}

TEST(ProfileWindowGui, EditsAreUndoableAndSaveInEveryFormat) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  ensureApplication();
  widgets::ProfileWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const auto original = window.profileOf(ProfileSide::Wheel).points();

  // Point table: moving a tread point down by 0.1 mm is one undoable edit.
  ASSERT_EQ(window.editTarget()->currentIndex(), 0);  // the wheel
  const int row = static_cast<int>(original.size() / 2);
  QTableWidget* table = window.pointTable();
  ASSERT_EQ(table->rowCount(), static_cast<int>(original.size()));
  const double z_mm = table->item(row, 1)->text().toDouble();
  table->item(row, 1)->setText(QString::number(z_mm - 0.1, 'f', 4));
  EXPECT_NEAR(window.profileOf(ProfileSide::Wheel).points()[static_cast<size_t>(row)].z,
              original[static_cast<size_t>(row)].z - 1e-4, 1e-7);  // the table shows 0.1 um
  EXPECT_EQ(window.undoStack()->count(), 1);
  // A y that breaks the order is refused and the cell goes back.
  table->item(row, 0)->setText("1000");
  EXPECT_EQ(window.undoStack()->count(), 1);
  EXPECT_TRUE(window.lastError().contains("refused")) << window.lastError().toStdString();
  EXPECT_NEAR(table->item(row, 0)->text().toDouble(), original[static_cast<size_t>(row)].y * 1e3, 1e-3);
  window.undoStack()->undo();
  EXPECT_EQ(window.profileOf(ProfileSide::Wheel).points()[static_cast<size_t>(row)].z,
            original[static_cast<size_t>(row)].z);

  // Mirroring the wheel turns its flange outward: the pair cannot be placed; no crash, undo restores it.
  window.editProfile(ProfileSide::Wheel, profile::mirrored(window.profileOf(ProfileSide::Wheel)), "Mirror");
  EXPECT_FALSE(window.hasContact());
  EXPECT_FALSE(window.lastError().isEmpty());
  window.undoStack()->undo();
  EXPECT_TRUE(window.hasContact());

  // The Edit tab's operations: a vertical shift, smoothing, and an operation that fails (refused, no crash).
  const double h0 = window.profileOf(ProfileSide::Wheel).height(0.0);
  EXPECT_TRUE(window.applyOperation("Shift", [](const profile::Profile& p) { return profile::shifted(p, 0, 1e-3); }));
  EXPECT_NEAR(window.profileOf(ProfileSide::Wheel).height(0.0), h0 + 1e-3, 1e-9);
  EXPECT_TRUE(window.hasContact());
  window.undoStack()->undo();
  EXPECT_TRUE(window.applyOperation("Smooth", [](const profile::Profile& p) { return profile::smoothed(p, 1e-10); }))
      << window.lastError().toStdString();
  EXPECT_LT(profile::largestPointMove(window.profileOf(ProfileSide::Wheel), profile::s1002Wheel()), 2e-5);
  EXPECT_FALSE(window.applyOperation("Scale", [](const profile::Profile& p) { return profile::scaled(p, 0.0); }));
  EXPECT_TRUE(window.lastError().contains("refused")) << window.lastError().toStdString();
  window.findChild<QTabWidget*>()->setCurrentIndex(1);
  window.pointTable()->setCurrentCell(40, 0);  // marked in the left pane
  EXPECT_TRUE(QTest::qWaitFor([&] { return !window.geometryPending(); }, 10000));
  QTest::qWait(200);
  ASSERT_TRUE(
      screenshot(window).save(QString::fromStdString((screenshotFolder() / "profile_window_edit.png").string())));
  window.undoStack()->undo();

  // Save in every format and read it back.
  for (const char* ext : {".prw", ".ban", ".txt", ".csv"}) {
    const auto path = (std::filesystem::temp_directory_path() / (std::string("railflex_gui_saved") + ext)).string();
    ASSERT_TRUE(window.saveProfile(ProfileSide::Wheel, QString::fromStdString(path))) << ext;
    const auto back = profile::readProfileFile(path, ProfileSide::Wheel);
    ASSERT_EQ(back.points().size(), original.size()) << ext;
    EXPECT_NEAR(back.points()[static_cast<size_t>(row)].z, original[static_cast<size_t>(row)].z, 1e-9) << ext;
  }
  QString text;
  closeNextMessageBox(text);
  EXPECT_FALSE(window.saveProfile(ProfileSide::Wheel, "/nonexistent-folder/wheel.prw"));
  EXPECT_TRUE(text.contains("nonexistent-folder")) << text.toStdString();
}

TEST(ProfileWindowGui, MainWindowOpensTheProfileView) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  ensureApplication();
  widgets::MainWindow main;
  QAction* open = nullptr;
  for (QAction* a : main.findChildren<QAction*>())
    if (a->text().remove('&') == "Profile View...") open = a;
  ASSERT_NE(open, nullptr);
  EXPECT_EQ(open->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
  open->trigger();
  auto* view = main.findChild<widgets::ProfileWindow*>();
  ASSERT_NE(view, nullptr);
  EXPECT_TRUE(view->isVisible());
  EXPECT_TRUE(view->isWindow());
  EXPECT_TRUE(view->hasContact());
  view->close();
}

}  // namespace
}  // namespace railflex
