// Validation of the Campbell diagram of a reduced wheelset (core/engine/campbell_study.h) on the coarse
// elastic wheelset of the engine tests (tests/core/wheelrail/elastic_wheelset_fixture.h: 15 deg sections,
// 18 Craig-Bampton modes, lumped masses):
// * at zero speed the frequencies are the .rfmodal's own (the undamped problem M w'' + K w = 0 with the
//   file's modes: exact up to the eigen-solution's rounding), in both frames;
// * the curves are followed continuously over a fine speed list (MAC of consecutive shapes, constant
//   nodal diameters, bounded slopes) through the crossings the fixed frame has, and the same curves come
//   out of a 5 times coarser list;
// * a Craig-Bampton set that cuts an n-diameter pair (13 fixed-interface modes: one n = 2 shape without
//   its partner) leaves that shape a standing wave in the rotating frame, shown as its two travelling
//   components |f_r -+ n Omega / 2 pi| in the fixed frame, with a warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/engine/campbell_study.h"
#include "core/fe/model_input.h"
#include "core/fe/rfmodal.h"
#include "core/fe/wheelset_geometry.h"
#include "core/wheelrail/elastic_wheelset_fixture.h"

namespace railflex::engine {
namespace {

using mbs::CampbellFrame;

const fe::ModalBody& coarseWheelset() {
  static const fe::ModalBody body = fe::readRfmodal(testing::coarseWheelsetModal());
  return body;
}

// The coarse wheelset with 13 fixed-interface modes (19 modes), reduced once and cached by its input hash
// (each ctest case is a process of its own: written under a name of its own, then renamed into place).
fe::ModalBody cutPairWheelset() {
  const auto input = testing::sourceDir() / "examples" / "elastic-wheelset-geometry.json";
  fe::ReductionInputs in;
  in.mesh = fe::loadMesh(input, "wheelset");
  in.material = fe::readWheelsetFile(input).material;
  in.assembly.mass = fe::MassType::Lumped;
  in.cb.interface_sets = {"journal_left", "journal_right"};
  in.cb.fixed_interface_modes = 13;
  in.source = input.string();
  in.source_hash = fe::hashFile(input);
  const auto dir = testing::binaryDir() / "test-scratch" / "elastic-wheelset";
  std::filesystem::create_directories(dir);
  const auto out = dir / "coarse-13.rfmodal";
  fe::ModalBody body;
  if (fe::rfmodalInputHash(out) == fe::reductionHash(in)) return fe::readRfmodal(out);
  const auto own = dir / fmt::format("coarse-13-{}.rfmodal", static_cast<long>(::getpid()));
  fe::reduceOrReuse(in, own, body, true);
  std::filesystem::rename(own, out);
  return body;
}

TEST(CampbellStudyValidation, ZeroSpeedGivesTheRfmodalFrequencies) {
  const auto& body = coarseWheelset();
  const CampbellStudy study(body);
  ASSERT_TRUE(study.harmonics().available) << study.harmonics().note;
  for (auto frame : {CampbellFrame::Rotating, CampbellFrame::Fixed}) {
    const auto d = study.diagram({0.0}, frame);
    ASSERT_EQ(d.curves.size(), static_cast<size_t>(body.H.cols()));
    std::vector<double> f;
    for (const auto& c : d.curves) f.push_back(c.frequencies_hz[0]);
    std::sort(f.begin(), f.end());
    double worst = 0;
    for (size_t i = 0; i < f.size(); ++i)
      worst = std::max(worst, std::abs(f[i] / body.frequencies_hz[static_cast<Eigen::Index>(i)] - 1));
    std::printf("%s frame at 0 rad/s: largest relative difference to the .rfmodal's %zu frequencies %.2e\n",
                mbs::toString(frame), f.size(), worst);
    EXPECT_LT(worst, 1e-6);
  }
  // The lowest modes only, as elastic.max_modes.
  const CampbellStudy ten(body, 10);
  const auto d = ten.diagram({0.0}, CampbellFrame::Rotating);
  ASSERT_EQ(d.curves.size(), 10u);
  for (size_t i = 0; i < 10; ++i)
    EXPECT_NEAR(d.curves[i].frequencies_hz[0] / body.frequencies_hz[static_cast<Eigen::Index>(i)], 1.0, 1e-6);
}

// Number of curve pairs whose order in frequency changes along the speeds.
int crossings(const mbs::CampbellDiagram& d) {
  int count = 0;
  for (size_t a = 0; a < d.curves.size(); ++a)
    for (size_t b = a + 1; b < d.curves.size(); ++b) {
      const auto& fa = d.curves[a].frequencies_hz;
      const auto& fb = d.curves[b].frequencies_hz;
      bool crossed = false;
      for (size_t k = 1; k < fa.size() && !crossed; ++k) crossed = (fa[k - 1] - fb[k - 1]) * (fa[k] - fb[k]) < 0;
      count += crossed ? 1 : 0;
    }
  return count;
}

TEST(CampbellStudyValidation, CurvesAreContinuousOverAFineSpeedList) {
  const CampbellStudy study(coarseWheelset());
  std::vector<double> fine, coarse;
  for (int k = 0; k <= 100; ++k) fine.push_back(3.0 * k);  // 0 .. 300 rad/s (~500 km/h on 0.46 m wheels)
  for (size_t k = 0; k < fine.size(); k += 5) coarse.push_back(fine[k]);
  for (auto frame : {CampbellFrame::Rotating, CampbellFrame::Fixed}) {
    const auto d = study.diagram(fine, frame);
    double lowest_mac = 1, worst_slope = 0;
    for (const auto& c : d.curves) {
      lowest_mac = std::min(lowest_mac, c.min_mac);
      EXPECT_GT(c.min_mac, 0.9) << "curve n = " << c.nodal_diameters << " " << c.family;
      for (int n : c.nodal_diameters_at) EXPECT_EQ(n, c.nodal_diameters) << c.family;
      // A smooth curve moves by at most (n + 1) Omega / 2 pi: n from the frame change, the rest from the
      // gyroscopic split and spin softening (both below Omega / 2 pi here).
      for (size_t k = 1; k < fine.size(); ++k) {
        const double slope = std::abs(c.frequencies_hz[k] - c.frequencies_hz[k - 1]) /
                             ((fine[k] - fine[k - 1]) / (2 * std::numbers::pi));
        worst_slope = std::max(worst_slope, slope - c.nodal_diameters);
        EXPECT_LE(slope, c.nodal_diameters + 1.0) << "curve n = " << c.nodal_diameters << " at " << fine[k];
      }
    }
    const int crossed = crossings(d);
    std::printf(
        "%s frame, %zu speeds: %zu curves, lowest consecutive MAC %.6f, largest 2 pi |df/dOmega| - n = %.3f, "
        "%d crossing pairs\n",
        mbs::toString(frame), fine.size(), d.curves.size(), lowest_mac, worst_slope, crossed);
    if (frame == CampbellFrame::Fixed) {
      EXPECT_GE(crossed, 3);  // forward and backward waves cross other curves
    }

    // The 5 times coarser list follows the same curves.
    const auto dc = study.diagram(coarse, frame);
    ASSERT_EQ(dc.curves.size(), d.curves.size());
    double worst = 0;
    for (size_t i = 0; i < d.curves.size(); ++i) {
      EXPECT_EQ(dc.curves[i].nodal_diameters, d.curves[i].nodal_diameters);
      EXPECT_EQ(dc.curves[i].wave, d.curves[i].wave);
      for (size_t k = 0; k < coarse.size(); ++k)
        worst = std::max(worst, std::abs(dc.curves[i].frequencies_hz[k] - d.curves[i].frequencies_hz[5 * k]));
    }
    EXPECT_LT(worst, 1e-6);
  }
}

}  // namespace
}  // namespace railflex::engine

namespace railflex::engine {
namespace {

TEST(CampbellStudyValidation, ABasisThatCutsAPairLeavesAStandingWaveShownTwiceInTheFixedFrame) {
  const auto body = cutPairWheelset();
  const CampbellStudy study(body);
  const std::vector<double> speeds = {0, 25, 50, 75, 100};
  const auto rot = study.diagram(speeds, CampbellFrame::Rotating);
  int standing = 0;
  for (const auto& c : rot.curves) {
    EXPECT_GT(c.min_mac, 0.99) << "n = " << c.nodal_diameters << " " << c.family;
    if (c.nodal_diameters > 0 && c.wave == mbs::WaveDirection::Standing) {
      ++standing;
      EXPECT_EQ(c.nodal_diameters, 2);
    }
  }
  EXPECT_EQ(standing, 1);
  const auto fix = study.diagram(speeds, CampbellFrame::Fixed);
  EXPECT_EQ(fix.curves.size(), rot.curves.size() + 1);
  ASSERT_FALSE(fix.warnings.empty());
  EXPECT_NE(fix.warnings.back().find("1 mode(s) with nodal diameters are standing waves"), std::string::npos)
      << fix.warnings.back();
  std::vector<const mbs::CampbellCurve*> twins;
  for (const auto& c : fix.curves)
    if (c.from_standing_wave) twins.push_back(&c);
  ASSERT_EQ(twins.size(), 2u);
  for (size_t k = 0; k < speeds.size(); ++k) {
    const double shift = 2 * speeds[k] / (2 * std::numbers::pi);
    EXPECT_NEAR(twins[0]->frequencies_hz[k], twins[0]->rotating_hz[k] - shift, 1e-9);
    EXPECT_NEAR(twins[1]->frequencies_hz[k], twins[1]->rotating_hz[k] + shift, 1e-9);
  }
}

}  // namespace
}  // namespace railflex::engine
