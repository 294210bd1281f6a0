// GUI tests of the modal import wizard under Xvfb (xcb platform): the CalculiX bar fixture
// (tests/data/fe/calculix/bar_modes.inp + bar_modes.frd: 99 nodes, 40 C3D8, 16 modes written by ccx 2.20,
// tests/data/fe/calculix/make_fixture.py) imported through the pages as a user would. Reference values:
// the bar's mass rho * V = 7850 kg/m^3 * 1.0 * 0.1 * 0.1 m^3 = 78.5 kg and its centre (0.5, 0.05, 0.05) m;
// CalculiX's own frequencies in the .frd, which RailFlex's plain hex8 (the C3D8 element, consistent mass)
// must reproduce to the .frd's printed digits (tests/core/fe/import_matrices_test.cpp found < 2e-6);
// the saved .rfmodal read back with fe::readRfmodal. The import, eigen-solution and reduction run on worker
// threads: the tests wait for them as a user would, and check that the GUI thread stays free, that
// Cancel discards the work and that closing the wizard during it does not wait for it. Screenshots in
// build/screenshots/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QPointer>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include "core/fe/mesh_export.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"
#include "core/fe/rfmodal.h"
#include "ui/gui_test_support.h"
#include "ui/scene/modal_mode_view.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/modal_frequency_page.h"
#include "ui/widgets/modal_import_wizard.h"
#include "ui/widgets/modal_reduction_page.h"
#include "ui/widgets/modal_shape_page.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex {
namespace {

using widgets::ModalImportWizard;

std::filesystem::path fixture(const std::string& relative) {
  return std::filesystem::path(RAILFLEX_SOURCE_DIR) / "tests" / "data" / "fe" / relative;
}

widgets::ModalImportInputs calculixBar() {
  widgets::ModalImportInputs in;
  in.request.mesh = fixture("calculix/bar_modes.inp");
  in.request.shapes = fixture("calculix/bar_modes.frd");
  in.material = {2.1e11, 0.3, 7850};                       // the fixture's *ELASTIC / *DENSITY
  in.assembly.formulation = fe::HexFormulation::Standard;  // C3D8
  in.assembly.mass = fe::MassType::Consistent;
  return in;
}

void save(QWidget& window, const char* name) {
  QApplication::processEvents();
  const QImage shot = testing::windowPicture(window);
  ASSERT_TRUE(shot.save(QString::fromStdString((testing::screenshotFolder() / name).string())));
}

// Next on the files page: starts the import on a worker thread and waits for it to end.
void nextFromFiles(ModalImportWizard& wizard) {
  wizard.next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !wizard.filesPage()->isImporting(); }, 60000));
}

// Opens the wizard on the bar and moves to the statistics page.
void importBar(ModalImportWizard& wizard) {
  wizard.filesPage()->setInputs(calculixBar());
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  nextFromFiles(wizard);
  ASSERT_EQ(wizard.currentId(), ModalImportWizard::StatisticsPage) << wizard.filesPage()->errorText().toStdString();
}

TEST(ModalImportWizard, CalculixBarThroughAllPages) {
  testing::guiApplication();
  ModalImportWizard wizard;
  wizard.filesPage()->setInputs(calculixBar());
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  save(wizard, "modal_wizard_files.png");
  importBar(wizard);

  const auto& st = wizard.session().statistics;
  EXPECT_EQ(st.nodes, 99);
  EXPECT_EQ(st.elements, 40);
  EXPECT_EQ(st.hex8, 40);
  EXPECT_EQ(st.dofs, 297);
  EXPECT_EQ(st.fixed_dofs, 0);
  EXPECT_EQ(st.imported_modes, 16);
  ASSERT_EQ(st.node_sets.count("X0"), 1u);
  EXPECT_EQ(st.node_sets.at("X0"), 9);
  EXPECT_EQ(st.node_sets.at("X1"), 9);
  EXPECT_NEAR(st.mass, 78.5, 78.5 * 1e-10);
  EXPECT_NEAR(st.centre_of_mass.x(), 0.5, 1e-12);
  EXPECT_NEAR(st.centre_of_mass.y(), 0.05, 1e-12);
  EXPECT_NEAR(st.centre_of_mass.z(), 0.05, 1e-12);
  EXPECT_LT(st.mass_normalization_error, 1e-4);  // .frd values carry 6 digits
  // The page shows the same numbers.
  auto* table = wizard.statisticsPage()->table();
  ASSERT_GE(table->rowCount(), 4);
  EXPECT_EQ(table->item(0, 1)->text(), "99");
  EXPECT_EQ(table->item(3, 1)->text(), "297");
  save(wizard, "modal_wizard_statistics.png");

  // Frequencies: computed on entering the page, on a worker thread.
  wizard.next();
  ASSERT_EQ(wizard.currentId(), ModalImportWizard::FrequencyPage);
  auto* freq = wizard.frequencyPage();
  EXPECT_TRUE(freq->isComputing());
  EXPECT_FALSE(freq->isComplete());  // Next is disabled while the solver runs
  EXPECT_FALSE(wizard.button(QWizard::NextButton)->isEnabled());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !freq->isComputing(); }, 60000));
  ASSERT_NE(wizard.session().eigen, nullptr) << freq->statusText().toStdString();
  EXPECT_EQ(wizard.session().eigen->rigid_modes, 6);
  auto* ft = freq->table();
  ASSERT_EQ(ft->rowCount(), 16);
  const auto& tool = wizard.session().model->frequencies_hz;
  const auto& own = wizard.session().eigen->frequencies_hz;
  for (int i = 0; i < 6; ++i) EXPECT_EQ(ft->item(i, 4)->text(), "rigid") << "mode " << i + 1;
  for (int i = 6; i < 16; ++i) {
    EXPECT_NEAR(own[i] / tool[i], 1.0, 1e-5) << "mode " << i + 1;
    bool ok = false;
    const double shown = ft->item(i, 4)->text().toDouble(&ok);
    ASSERT_TRUE(ok) << ft->item(i, 4)->text().toStdString();
    EXPECT_LT(std::abs(shown), 1e-5) << "mode " << i + 1;
  }
  save(wizard, "modal_wizard_frequencies.png");

  // Mode shapes: the first elastic mode is shown, deformed and coloured.
  wizard.next();
  ASSERT_EQ(wizard.currentId(), ModalImportWizard::ShapePage);
  auto* shape = wizard.shapePage();
  EXPECT_EQ(shape->modeCount(), 16);
  EXPECT_EQ(shape->modeList()->currentRow(), 6);
  EXPECT_EQ(shape->scene().faceCount(), 4 * 10 * 2 + 2 * 2 * 2);  // skin of 10 x 2 x 2 bricks: 4 long sides, 2 ends
  shape->setScale(15);
  shape->setAnimated(true);
  QTest::qWait(300);          // a few animation frames
  shape->setAnimated(false);  // the still picture at the largest displacement
  shape->showMode(true, 7);   // the source tool's second elastic mode
  EXPECT_GT(shape->scene().maxDisplacement(), 0);
  EXPECT_NEAR(shape->scene().drawingFactor() * shape->scene().maxDisplacement(), 0.15 * 1.0, 1e-12);
  QApplication::processEvents();
  const QImage view = shape->view()->grabFramebuffer();
  EXPECT_GT(testing::colourCount(view), 40);  // shaded, colour-mapped surface, colour bar, text
  save(wizard, "modal_wizard_mode_shape.png");

  // Reduction with both end faces as interfaces, saved and read back.
  wizard.next();
  ASSERT_EQ(wizard.currentId(), ModalImportWizard::ReductionPage);
  auto* red = wizard.reductionPage();
  red->setInterfaceSets({"X0", "X1"});
  EXPECT_EQ(red->interfaceSets(), QStringList({"X0", "X1"}));
  red->setModeCount(20);
  red->reduce();
  EXPECT_TRUE(red->isReducing());
  EXPECT_FALSE(wizard.button(QWizard::FinishButton)->isEnabled());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !red->isReducing(); }, 60000));
  ASSERT_NE(red->body(), nullptr) << red->statusText().toStdString();
  // 12 interface DOFs + 20 fixed-interface modes, 6 rigid-body modes removed.
  EXPECT_EQ(red->body()->frequencies_hz.size(), 26);
  EXPECT_EQ(red->table()->rowCount(), 26);
  EXPECT_EQ(red->table()->item(0, 1)->text(), QString::number(red->body()->frequencies_hz[0], 'f', 3));
  EXPECT_NE(red->table()->item(0, 3)->text(), "-");  // relative difference to the full model shown
  const auto file = std::filesystem::path(RAILFLEX_BINARY_DIR) / "modal_wizard_bar.rfmodal";
  std::filesystem::remove(file);
  ASSERT_TRUE(red->saveTo(QString::fromStdString(file.string()))) << red->statusText().toStdString();
  const auto back = fe::readRfmodal(file);
  EXPECT_EQ(back.mesh.nodeCount(), 99);
  ASSERT_EQ(back.frequencies_hz.size(), 26);
  EXPECT_LT((back.frequencies_hz - red->body()->frequencies_hz).norm(), 1e-9);
  EXPECT_EQ(back.interface_sets, (std::vector<std::string>{"X0", "X1"}));
  EXPECT_NEAR(back.mass, 78.5, 1e-6);
  // The CB set against the full model with the same rigid end ties (solved by the page on request): a
  // Rayleigh-Ritz bound from above, within 1e-3 for the first bending pair, torsion, second bending pair
  // (measured 9.6e-5, 4.8e-4, 2.1e-4 with 20 fixed-interface modes; 7e-4 and a missed torsion mode with 8).
  const auto& full = red->fullModelHz();
  ASSERT_GE(full.size(), 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_GE(back.frequencies_hz[i], full[i] * (1 - 1e-9)) << "mode " << i + 1;
    EXPECT_NEAR(back.frequencies_hz[i] / full[i], 1.0, 1e-3) << "mode " << i + 1;
  }
  EXPECT_NEAR(back.frequencies_hz[0] / own[6], 1.0, 1e-2);
  EXPECT_GE(red->orthonormalityError(), 0);
  EXPECT_LT(red->orthonormalityError(), 1e-8);
  save(wizard, "modal_wizard_reduction.png");
  wizard.close();
}

// NASTRAN bulk data (pyNastran small field) with SOL 103 punch eigenvectors (tests/data/fe/nastran/
// make_fixture.py): the material comes from the file's MAT1, and the punch frequencies are RailFlex's
// hex8 ones (docs/fe-import.md measured 2.5e-7).
TEST(ModalImportWizard, NastranBarTakesTheFilesMaterial) {
  testing::guiApplication();
  ModalImportWizard wizard;
  auto in = calculixBar();
  in.request.mesh = fixture("nastran/bar_small.bdf");
  in.request.shapes = fixture("nastran/bar.pch");
  in.material = {1e9, 0.2, 1000};  // must be overridden by MAT1
  wizard.filesPage()->setInputs(in);
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  nextFromFiles(wizard);
  ASSERT_EQ(wizard.currentId(), ModalImportWizard::StatisticsPage) << wizard.filesPage()->errorText().toStdString();
  const auto& st = wizard.session().statistics;
  EXPECT_EQ(st.material_source, "file");
  EXPECT_EQ(wizard.session().material.E, 2.1e11);
  EXPECT_EQ(st.nodes, 99);
  EXPECT_EQ(st.imported_modes, 16);
  EXPECT_NEAR(st.mass, 78.5, 1e-8);
  wizard.next();
  auto* freq = wizard.frequencyPage();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !freq->isComputing(); }, 60000));
  ASSERT_NE(wizard.session().eigen, nullptr);
  for (int i = 6; i < 16; ++i)
    EXPECT_NEAR(wizard.session().eigen->frequencies_hz[i] / wizard.session().model->frequencies_hz[i], 1.0, 1e-5);
  wizard.close();
}

// The units combo of the files page reaches the import: the SI bar declared as written in mm-t-s becomes a
// bar 1 mm long (coordinates x 1e-3), whose own mass with the wizard's SI material is 78.5 kg x 1e-9.
TEST(ModalImportWizard, UnitsComboScalesTheImport) {
  testing::guiApplication();
  ModalImportWizard wizard;
  wizard.filesPage()->setInputs(calculixBar());
  auto* units = wizard.filesPage()->findChild<QComboBox*>("units");
  ASSERT_NE(units, nullptr);
  EXPECT_EQ(units->currentData().toString(), "m-kg-s");
  EXPECT_EQ(units->count(), 4);
  units->setCurrentIndex(units->findData("mm-t-s"));
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  nextFromFiles(wizard);
  ASSERT_EQ(wizard.currentId(), ModalImportWizard::StatisticsPage) << wizard.filesPage()->errorText().toStdString();
  EXPECT_EQ(wizard.session().inputs.request.units, fe::io::UnitSystem::MillimeterTonneSecond);
  EXPECT_DOUBLE_EQ(wizard.session().model->mesh.nodes[98].x(), 1e-3);
  EXPECT_NEAR(wizard.session().statistics.mass / 78.5e-9, 1.0, 1e-10);
  wizard.close();
}

// CalculiX stiffness without a mass matrix: imported, with checkImport's warning on the statistics page.
TEST(ModalImportWizard, MissingMassMatrixIsWarned) {
  testing::guiApplication();
  ModalImportWizard wizard;
  auto in = calculixBar();
  in.request.mesh = fixture("calculix/bar.inp");
  in.request.shapes.clear();
  in.request.stiffness = fixture("calculix/bar.sti");  // bar.dof found beside it
  wizard.filesPage()->setInputs(in);
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  nextFromFiles(wizard);
  ASSERT_EQ(wizard.currentId(), ModalImportWizard::StatisticsPage) << wizard.filesPage()->errorText().toStdString();
  EXPECT_TRUE(wizard.session().statistics.stiffness_imported);
  EXPECT_FALSE(wizard.session().statistics.mass_imported);
  auto* warnings = wizard.statisticsPage()->warnings();
  bool warned = false;
  for (int i = 0; i < warnings->count(); ++i) warned |= warnings->item(i)->text().contains("no mass matrix");
  EXPECT_TRUE(warned);
  save(wizard, "modal_wizard_statistics_no_mass.png");
  wizard.next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !wizard.frequencyPage()->isComputing(); }, 60000));
  wizard.close();
}

TEST(ModalImportWizard, BadFileShowsErrorWithLine) {
  testing::guiApplication();
  const auto dir = std::filesystem::path(RAILFLEX_BINARY_DIR) / "modal_wizard_test";
  std::filesystem::create_directories(dir);
  const auto bad = dir / "broken.inp";
  std::ofstream(bad) << "*NODE\n1, 0, 0, 0\n2, zero, 0, 0\n";
  ModalImportWizard wizard;
  auto in = calculixBar();
  in.request.mesh = bad;
  in.request.shapes.clear();
  wizard.filesPage()->setInputs(in);
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  nextFromFiles(wizard);
  EXPECT_EQ(wizard.currentId(), ModalImportWizard::FilesPage);  // stays on the page
  const QString error = wizard.filesPage()->errorText();
  EXPECT_TRUE(error.contains("broken.inp")) << error.toStdString();
  EXPECT_TRUE(error.contains("line 3")) << error.toStdString();
  save(wizard, "modal_wizard_error.png");

  // A missing file too.
  in.request.mesh = dir / "no_such_file.inp";
  wizard.filesPage()->setInputs(in);
  nextFromFiles(wizard);
  EXPECT_EQ(wizard.currentId(), ModalImportWizard::FilesPage);
  EXPECT_TRUE(wizard.filesPage()->errorText().contains("no_such_file.inp"));
  wizard.close();
}

TEST(ModalImportWizard, CancelDiscardsTheResult) {
  testing::guiApplication();
  ModalImportWizard wizard;
  importBar(wizard);
  wizard.next();  // starts the eigen-solution
  auto* freq = wizard.frequencyPage();
  ASSERT_TRUE(freq->isComputing());
  freq->cancel();
  EXPECT_FALSE(freq->isComputing());
  EXPECT_TRUE(freq->isComplete());
  EXPECT_TRUE(freq->statusText().contains("Cancelled"));
  // The solver thread comes back (well within 5 s for the bar) and its result is dropped.
  QTest::qWait(3000);
  EXPECT_EQ(wizard.session().eigen, nullptr);
  EXPECT_EQ(freq->table()->rowCount(), 0);
  // Computing again works.
  freq->compute();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !freq->isComputing(); }, 60000));
  EXPECT_NE(wizard.session().eigen, nullptr);
  wizard.close();
}

// A revolved steel shaft (40 x 4 cells, 10 deg: 5,945 nodes, 17,835 DOFs) written as a CalculiX deck, large
// enough that its import (hex8i assembly) and eigen-solution take a noticeable time.
std::filesystem::path shaftDeck() {
  const auto dir = std::filesystem::path(RAILFLEX_BINARY_DIR) / "modal_wizard_test";
  std::filesystem::create_directories(dir);
  // One file per process (ctest may run the cases in parallel), written once: a cancelled import of an
  // earlier case may still be reading it.
  const auto file = dir / ("shaft_" + std::to_string(QCoreApplication::applicationPid()) + ".inp");
  static bool written = false;
  if (written) return file;
  written = true;
  fe::writeInp(
      file,
      fe::revolve(fe::rectanglePlaneMesh(0, 1.0, 0, 0.05, 40, 4), fe::RevolveOptions{10 * std::numbers::pi / 180}),
      fe::InpOptions{});
  return file;
}

widgets::ModalImportInputs shaftInputs() {
  auto in = calculixBar();
  in.request.mesh = shaftDeck();
  in.request.shapes.clear();
  in.assembly.formulation = fe::HexFormulation::Incompatible;
  return in;
}

// Next returns at once and the GUI thread keeps serving events while the worker imports; the page shows
// the import as busy (Next disabled, inputs locked, Cancel offered) and the wizard moves on by itself.
TEST(ModalImportWizard, ImportRunsOnAWorkerThread) {
  testing::guiApplication();
  ModalImportWizard wizard;
  wizard.filesPage()->setInputs(shaftInputs());
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
  timer.start(5);
  QElapsedTimer clock;
  clock.start();
  wizard.next();
  EXPECT_LT(clock.elapsed(), 300);  // the import alone takes longer (measured 0.4-1 s)
  ASSERT_TRUE(wizard.filesPage()->isImporting());
  EXPECT_FALSE(wizard.filesPage()->isComplete());
  EXPECT_FALSE(wizard.button(QWizard::NextButton)->isEnabled());
  EXPECT_EQ(wizard.currentId(), ModalImportWizard::FilesPage);
  EXPECT_TRUE(wizard.filesPage()->statusText().contains("Importing")) << wizard.filesPage()->statusText().toStdString();
  save(wizard, "modal_wizard_importing.png");
  ASSERT_TRUE(QTest::qWaitFor([&] { return !wizard.filesPage()->isImporting(); }, 60000));
  const auto import_ms = clock.elapsed();
  timer.stop();
  std::printf("import of %d DOFs on the worker: %lld ms, %d timer events served meanwhile\n",
              wizard.session().statistics.dofs, static_cast<long long>(import_ms), ticks);
  EXPECT_GT(ticks, 0);
  EXPECT_EQ(wizard.currentId(), ModalImportWizard::StatisticsPage) << wizard.filesPage()->errorText().toStdString();
  EXPECT_EQ(wizard.session().statistics.nodes, 41 * (4 * 36) + 41);
  EXPECT_TRUE(wizard.button(QWizard::BackButton)->isEnabled());
  wizard.close();
}

TEST(ModalImportWizard, CancelledImportLeavesTheSessionAlone) {
  testing::guiApplication();
  ModalImportWizard wizard;
  wizard.filesPage()->setInputs(shaftInputs());
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  wizard.next();
  ASSERT_TRUE(wizard.filesPage()->isImporting());
  wizard.filesPage()->cancelImport();
  EXPECT_FALSE(wizard.filesPage()->isImporting());
  EXPECT_TRUE(wizard.filesPage()->isComplete());
  EXPECT_TRUE(wizard.filesPage()->statusText().contains("cancelled")) << wizard.filesPage()->statusText().toStdString();
  QTest::qWait(3000);  // the worker comes back (or stops at its next step) and its result is dropped
  EXPECT_EQ(wizard.currentId(), ModalImportWizard::FilesPage);
  EXPECT_EQ(wizard.session().model, nullptr);
  EXPECT_EQ(wizard.session().revision, 0);
  // Importing again works.
  nextFromFiles(wizard);
  EXPECT_EQ(wizard.currentId(), ModalImportWizard::StatisticsPage);
  EXPECT_EQ(wizard.session().revision, 1);
  wizard.close();
}

// Closing the wizard (deleted on close, as the main window opens it) while the import or the eigen-solution
// runs returns at once; the worker finishes in the background and is joined then.
TEST(ModalImportWizard, ClosingDuringWorkDoesNotWaitForIt) {
  testing::guiApplication();
  // Workers that earlier tests detached (a cancelled import still reading) come back first.
  ASSERT_TRUE(QTest::qWaitFor([] { return widgets::BackgroundJob::detachedThreadCount() == 0; }, 120000));
  for (const bool during_import : {true, false}) {
    QPointer<ModalImportWizard> wizard = new ModalImportWizard;
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    wizard->filesPage()->setInputs(shaftInputs());
    wizard->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
    wizard->next();
    if (!during_import) {
      ASSERT_TRUE(QTest::qWaitFor([&] { return !wizard->filesPage()->isImporting(); }, 60000));
      wizard->next();  // to the frequency page: its eigen-solution starts
      ASSERT_EQ(wizard->currentId(), ModalImportWizard::FrequencyPage);
      ASSERT_TRUE(wizard->frequencyPage()->isComputing());
    }
    QElapsedTimer clock;
    clock.start();
    wizard->close();
    QApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    const auto close_ms = clock.elapsed();
    EXPECT_TRUE(wizard.isNull());
    // The eigen-solver cannot be interrupted: its worker is still running. The import stops at its next step
    // and may be done already.
    if (during_import)
      EXPECT_LE(widgets::BackgroundJob::detachedThreadCount(), 1);
    else
      EXPECT_EQ(widgets::BackgroundJob::detachedThreadCount(), 1);
    EXPECT_LT(close_ms, 300) << (during_import ? "during the import" : "during the eigen-solution");
    ASSERT_TRUE(QTest::qWaitFor([] { return widgets::BackgroundJob::detachedThreadCount() == 0; }, 120000));
    std::printf("closed %s in %lld ms; the worker was joined after it came back\n",
                during_import ? "during the import" : "during the eigen-solution", static_cast<long long>(close_ms));
  }
}

TEST(ModalImportWizard, MainWindowToolsMenuOpensIt) {
  testing::guiApplication();
  widgets::MainWindow window;
  window.show();
  QAction* action = nullptr;
  for (auto* a : window.findChildren<QAction*>())
    if (a->text() == "Import &Modal Model...") action = a;
  ASSERT_NE(action, nullptr);
  EXPECT_EQ(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
  action->trigger();
  QTest::qWait(50);
  auto* wizard = window.findChild<ModalImportWizard*>();
  ASSERT_NE(wizard, nullptr);
  EXPECT_TRUE(wizard->isVisible());
  wizard->close();
}

}  // namespace
}  // namespace railflex
