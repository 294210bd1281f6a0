// GUI tests of the Campbell diagram page (ui/widgets/campbell_panel.h) under Xvfb (xcb platform):
// * the panel on the coarse elastic wheelset of the engine tests (tests/core/wheelrail/
//   elastic_wheelset_fixture.h): computed on the worker (the GUI thread keeps serving events meanwhile),
//   its curves those of engine::CampbellStudy (at rest the .rfmodal's frequencies), drawn in the colours of
//   their nodal diameters, in the rotating and the non-rotating frame; screenshots
//   build/screenshots/campbell_rotating.png, campbell_fixed.png;
// * the wheelset editor's Campbell tab after a reduction on its worker (screenshot wheelset_editor_campbell.png);
// * the modal import wizard's last page on the CalculiX bar (no section structure: rotating frame only,
//   labels unknown, the frame selector disabled).
#include <gtest/gtest.h>

#include <chrono>
#include <numbers>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>

#include "core/engine/campbell_study.h"
#include "core/fe/rfmodal.h"
#include "core/wheelrail/elastic_wheelset_fixture.h"
#include "ui/gui_test_support.h"
#include "ui/scene/campbell_chart.h"
#include "ui/widgets/campbell_panel.h"
#include "ui/widgets/modal_campbell_page.h"
#include "ui/widgets/modal_import_wizard.h"
#include "ui/widgets/modal_reduction_page.h"
#include "ui/widgets/track_property_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"
#include "ui/widgets/wheelset_editor.h"

namespace railflex {
namespace {

using mbs::CampbellFrame;
using widgets::CampbellPanel;

void save(QWidget& window, const char* name) {
  QApplication::processEvents();
  const QImage shot = testing::windowPicture(window);
  ASSERT_TRUE(shot.save(QString::fromStdString((testing::screenshotFolder() / name).string())));
}

QColor colourOf(int n) {
  const auto c = scene::CampbellChart::colourOf(n);
  return QColor(c[0], c[1], c[2]);
}

// Waits for the panel's next delivery; returns the GUI thread's largest stall meanwhile [ms]
// (testing::GuiThreadGapWatch: painting left out), or -1 on timeout.
double waitForDiagram(CampbellPanel& panel, int timeout_ms) {
  QSignalSpy computed(&panel, &CampbellPanel::computed);
  testing::GuiThreadGapWatch gaps;
  gaps.start();
  if (!computed.wait(timeout_ms)) return -1;
  return gaps.largestMs();
}

TEST(CampbellGui, PanelDrawsTheWheelsetsCurvesInBothFrames) {
  testing::guiApplication();
  qputenv("RAILFLEX_NO_DIALOGS", "1");
  const auto body = std::make_shared<const fe::ModalBody>(fe::readRfmodal(testing::coarseWheelsetModal()));
  CampbellPanel panel;
  panel.resize(1100, 650);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  EXPECT_FALSE(panel.compute());  // no body yet
  panel.setBody(body, "coarse wheelset");
  panel.setSpeedRange(0, 300, 31);
  panel.setMaxFrequency(1500);
  ASSERT_TRUE(panel.compute());
  EXPECT_TRUE(panel.isComputing());  // on the worker: compute() returned at once
  ASSERT_GE(waitForDiagram(panel, 60000), 0) << panel.statusText().toStdString();
  ASSERT_TRUE(panel.diagram());
  const auto& d = *panel.diagram();
  EXPECT_EQ(d.frame, CampbellFrame::Rotating);
  ASSERT_EQ(d.speeds.size(), 31u);
  EXPECT_DOUBLE_EQ(d.speeds.back(), 300.0);
  ASSERT_EQ(d.curves.size(), static_cast<size_t>(body->H.cols()));
  // The same curves as the engine's study, and at rest the .rfmodal's frequencies.
  const engine::CampbellStudy study(*body);
  const auto reference = study.diagram(panel.speeds(), CampbellFrame::Rotating);
  for (size_t i = 0; i < d.curves.size(); ++i) {
    EXPECT_EQ(d.curves[i].frequencies_hz, reference.curves[i].frequencies_hz);
    EXPECT_NEAR(d.curves[i].frequencies_hz[0] / body->frequencies_hz[static_cast<Eigen::Index>(i)], 1.0, 1e-6);
  }
  // Curves below the 1500 Hz axis limit: all but the two torsional modes at 4.3 kHz.
  EXPECT_EQ(panel.chart().curveCount(), 16);
  EXPECT_TRUE(panel.statusText().contains("nodal diameters from 24 sections")) << panel.statusText().toStdString();
  QApplication::processEvents();
  const QImage rotating = panel.view()->grabFramebuffer();
  const int blue = testing::pixelsNear(rotating, colourOf(1)), red = testing::pixelsNear(rotating, colourOf(2));
  EXPECT_GT(blue, 300);  // the n = 1 bending pairs
  EXPECT_GT(red, 60);    // the n = 2 pair
  save(panel, "campbell_rotating.png");

  // The non-rotating frame: the frame selector recomputes on its own.
  panel.setFrame(CampbellFrame::Fixed);
  EXPECT_TRUE(panel.isComputing());
  ASSERT_GE(waitForDiagram(panel, 60000), 0) << panel.statusText().toStdString();
  const auto& f = *panel.diagram();
  EXPECT_EQ(f.frame, CampbellFrame::Fixed);
  // Each n = 1 pair: the forward wave above the backward one at 300 rad/s (gyroscopic stiffening of the
  // forward whirl).
  int pairs = 0;
  for (const auto& fw : f.curves)
    for (const auto& bw : f.curves)
      if (fw.nodal_diameters == 1 && bw.nodal_diameters == 1 && fw.wave == mbs::WaveDirection::Forward &&
          bw.wave == mbs::WaveDirection::Backward && fw.rotating_hz[0] == bw.rotating_hz[0]) {
        EXPECT_GT(fw.frequencies_hz.back() - bw.frequencies_hz.back(), 1.0);
        ++pairs;
      }
  EXPECT_EQ(pairs, 5);
  QApplication::processEvents();
  const QImage fixed = panel.view()->grabFramebuffer();
  EXPECT_GT(testing::pixelsNear(fixed, colourOf(1)), 300);
  EXPECT_NE(fixed, rotating);
  save(panel, "campbell_fixed.png");

  // A long list (1500 speeds, about a second of work): the GUI thread is not blocked meanwhile.
  panel.setSpeedRange(0, 300, 1500);
  ASSERT_TRUE(panel.compute());
  const double gap = waitForDiagram(panel, 120000);
  ASSERT_GE(gap, 0);
  EXPECT_LT(gap, 250) << "the GUI thread waited " << gap << " ms";
  EXPECT_EQ(panel.diagram()->speeds.size(), 1500u);
  // A bad range is refused with a message, the last diagram kept.
  panel.setSpeedRange(100, 50, 10);
  EXPECT_FALSE(panel.compute());
  EXPECT_TRUE(panel.statusText().contains("above its start")) << panel.statusText().toStdString();
  EXPECT_EQ(panel.diagram()->speeds.size(), 1500u);

  // Open .rfmodal...: read on the worker, then computed; a missing file is reported.
  panel.setSpeedRange(0, 100, 11);
  QSignalSpy failed(&panel, &CampbellPanel::failed);
  panel.openFile("/nonexistent/none.rfmodal");
  ASSERT_TRUE(failed.wait(30000));
  EXPECT_TRUE(panel.statusText().contains("file not found")) << panel.statusText().toStdString();
  panel.openFile(QString::fromStdString(testing::coarseWheelsetModal().string()));
  ASSERT_GE(waitForDiagram(panel, 60000), 0) << panel.statusText().toStdString();
  EXPECT_EQ(panel.diagram()->speeds.size(), 11u);
  EXPECT_FALSE(panel.isComputing());
}

TEST(CampbellGui, WheelsetEditorShowsTheCampbellDiagramOfItsReduction) {
  testing::guiApplication();
  qputenv("RAILFLEX_NO_DIALOGS", "1");
  widgets::WheelsetEditor editor;
  editor.propertyPanel()->commit("/mesh/element_size", "0.08");
  editor.propertyPanel()->commit("/mesh/d_alpha", QString::number(15.0 * std::numbers::pi / 180.0, 'g', 12));
  editor.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&editor));
  const auto out = std::filesystem::path(RAILFLEX_BINARY_DIR) / "wheelset_editor_test" / "campbell.rfmodal";
  std::filesystem::create_directories(out.parent_path());
  ASSERT_TRUE(editor.startMesh());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !editor.isMeshing(); }, 60000));
  QSignalSpy reduced(&editor, &widgets::WheelsetEditor::reduceFinished);
  ASSERT_TRUE(editor.startReduce(6, out, fe::StaticCorrection::None));
  ASSERT_TRUE(reduced.wait(120000));
  auto* panel = editor.campbellPanel();
  ASSERT_NE(panel->body(), nullptr);
  EXPECT_EQ(panel->body()->H.cols(), static_cast<Eigen::Index>(editor.reducedFrequencies().size()));
  panel->setSpeedRange(0, 250, 26);
  QSignalSpy computed(panel, &CampbellPanel::computed);
  editor.showCampbell();
  EXPECT_EQ(editor.viewTabs()->currentWidget(), panel);
  ASSERT_TRUE(computed.wait(60000)) << panel->statusText().toStdString();
  ASSERT_TRUE(panel->diagram());
  EXPECT_TRUE(panel->diagram()->labelled);
  EXPECT_EQ(panel->diagram()->curves.size(), editor.reducedFrequencies().size());
  for (size_t i = 0; i < editor.reducedFrequencies().size(); ++i)
    EXPECT_NEAR(panel->diagram()->curves[i].frequencies_hz[0] / editor.reducedFrequencies()[i], 1.0, 1e-6);
  EXPECT_GT(panel->chart().curveCount(), 0);
  EXPECT_TRUE(panel->statusText().contains("campbell.rfmodal")) << panel->statusText().toStdString();
  save(editor, "wheelset_editor_campbell.png");
}

TEST(CampbellGui, ImportWizardsLastPageShowsTheRotatingFrameOfAnImportedMesh) {
  testing::guiApplication();
  widgets::ModalImportWizard wizard;
  widgets::ModalImportInputs in;
  in.request.mesh = std::filesystem::path(RAILFLEX_SOURCE_DIR) / "tests/data/fe/calculix/bar_modes.inp";
  in.material = {2.1e11, 0.3, 7850};
  in.assembly.formulation = fe::HexFormulation::Standard;
  in.assembly.mass = fe::MassType::Lumped;  // the multibody engine's elastic body lumps the masses
  wizard.filesPage()->setInputs(in);
  wizard.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
  wizard.next();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !wizard.filesPage()->isImporting(); }, 60000));
  ASSERT_EQ(wizard.currentId(), widgets::ModalImportWizard::StatisticsPage);
  wizard.next();  // frequencies (computed on entering)
  ASSERT_TRUE(QTest::qWaitFor([&] { return wizard.currentPage()->isComplete(); }, 60000));
  wizard.next();  // shapes
  wizard.next();  // reduction
  ASSERT_EQ(wizard.currentId(), widgets::ModalImportWizard::ReductionPage);
  auto* red = wizard.reductionPage();
  red->setInterfaceSets({"X0", "X1"});
  red->setModeCount(8);
  red->reduce();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !red->isReducing(); }, 60000));
  ASSERT_NE(red->body(), nullptr) << red->statusText().toStdString();
  EXPECT_TRUE(wizard.button(QWizard::FinishButton)->isVisible());  // Finish here, or Next to the diagram
  auto* panel = wizard.campbellPage()->panel();
  QSignalSpy computed(panel, &CampbellPanel::computed);
  wizard.next();
  ASSERT_EQ(wizard.currentId(), widgets::ModalImportWizard::CampbellPage);
  ASSERT_TRUE(computed.wait(60000)) << panel->statusText().toStdString();
  const auto& d = *panel->diagram();
  EXPECT_FALSE(d.labelled);
  EXPECT_EQ(d.curves.size(), static_cast<size_t>(red->body()->H.cols()));
  for (const auto& c : d.curves) EXPECT_EQ(c.nodal_diameters, -1);
  EXPECT_FALSE(panel->findChild<QComboBox*>()->isEnabled());
  EXPECT_TRUE(panel->statusText().contains("not revolved")) << panel->statusText().toStdString();
  save(wizard, "modal_wizard_campbell.png");
}

}  // namespace
}  // namespace railflex
