// Unit tests of the Campbell diagram (core/mbs/campbell.h) and the nodal-diameter analysis
// (core/mbs/modal_harmonics.h) on a small free ring (revolved_test_bodies.h): bad input, a mesh without
// section structure (labels -1 and the reason), the Fourier analysis (Parseval, travelling waves, helicity
// sign), speeds in any order, a basis that cuts an n-diameter pair, and speeds past a divergence.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/base/error.h"
#include "core/mbs/campbell.h"
#include "revolved_test_bodies.h"

namespace railflex::mbs {
namespace {

const testing::RevolvedBody& ring() {
  static const auto body = testing::thinRing(0.5, 0.01, 0.02, 10.0, 10);
  return body;
}

std::string locationOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.issues().empty() ? std::string("?") : e.issues().front().location;
  }
  return "no error";
}

TEST(Campbell, BadSpeedsAreInputErrors) {
  const ElasticBodyModel model(ring().data);
  const auto h = modalHarmonics(ring().data, ring().sections);
  auto run = [&](std::vector<double> speeds) {
    return locationOf([&] {
      CampbellOptions o;
      o.speeds = std::move(speeds);
      campbellDiagram(model, &h, o);
    });
  };
  EXPECT_EQ(run({}), "/speeds");
  EXPECT_EQ(run({0.0, -1.0}), "/speeds/1");
  EXPECT_EQ(run({std::numeric_limits<double>::quiet_NaN()}), "/speeds/0");
  EXPECT_EQ(run({10.0, std::numeric_limits<double>::infinity()}), "/speeds/1");
  EXPECT_EQ(run({0.0, 10.0}), "no error");
}

TEST(Campbell, WithoutSectionsTheLabelsAreMinusOneAndTheFixedFrameIsRefused) {
  const ElasticBodyModel model(ring().data);
  const auto none = modalHarmonics(ring().data, CircumferentialSections{});
  EXPECT_FALSE(none.available);
  EXPECT_NE(none.note.find("not revolved"), std::string::npos) << none.note;
  CampbellOptions o;
  o.speeds = {0.0, 20.0};
  const auto d = campbellDiagram(model, &none, o);
  EXPECT_FALSE(d.labelled);
  EXPECT_FALSE(d.label_note.empty());
  ASSERT_EQ(d.curves.size(), static_cast<size_t>(model.modes()));
  for (const auto& c : d.curves) {
    EXPECT_EQ(c.nodal_diameters, -1);
    EXPECT_EQ(c.family, "unknown");
  }
  o.frame = CampbellFrame::Fixed;
  EXPECT_EQ(locationOf([&] { campbellDiagram(model, &none, o); }), "/frame");
  EXPECT_EQ(locationOf([&] { campbellDiagram(model, nullptr, o); }), "/frame");

  // A section structure that does not close the turn: one ring loses a node.
  auto broken = ring().sections;
  const auto it = std::find(broken.section.begin(), broken.section.end(), 3);
  broken.section[static_cast<size_t>(it - broken.section.begin())] = -1;
  const auto open = modalHarmonics(ring().data, broken);
  EXPECT_FALSE(open.available);
  EXPECT_NE(open.note.find("full turn"), std::string::npos) << open.note;
}

TEST(Campbell, FourierAnalysisOfTheRingModes) {
  const auto& b = ring();
  const auto h = modalHarmonics(b.data, b.sections);
  ASSERT_TRUE(h.available) << h.note;
  EXPECT_EQ(h.section_count, 36);
  EXPECT_NEAR(h.ring_mass_fraction, 1.0, 1e-12);  // a ring has no node on the axis
  const int nm = static_cast<int>(b.data.H.cols());
  for (int i = 0; i < nm; ++i) {
    const Eigen::VectorXcd w = Eigen::VectorXcd::Unit(nm, i);
    // Parseval: the orders' energies add up to the mode's mass-weighted norm, 1 for mass-normalized modes.
    double total = 0;
    for (const auto& order : h.orders)
      for (size_t q = 0; q < order.modes.size(); ++q)
        if (order.modes[q] == i) {
          const double e = order.X_total(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(q)).real();
          total += (order.n == 0 || 2 * order.n == h.section_count) ? e : 2 * e;
        }
    EXPECT_NEAR(total, 1.0, 1e-10) << "mode " << i;
    const auto s = shapeHarmonics(h, w);
    EXPECT_GT(s.purity, 0.9999) << "mode " << i;  // the free modes of a body of revolution are pure
    EXPECT_NEAR(s.forward, 0.5, 1e-9);            // a real mode is a standing wave
    EXPECT_NEAR(s.axial + s.radial + s.circumferential, 1.0, 1e-12);
  }
  // The lowest pair (in-plane, n = 2): cos + i sin is one travelling wave, cos - i sin the other, and the
  // helicity form tells them apart with the sign of forward minus backward energy, times n.
  const auto s0 = shapeHarmonics(h, Eigen::VectorXcd::Unit(nm, 0));
  ASSERT_EQ(s0.nodal_diameters, 2);
  EXPECT_EQ(modeFamily(s0), "radial");
  const Eigen::MatrixXcd J = helicityForm(h);
  EXPECT_LT((J - J.adjoint()).norm(), 1e-12 * J.norm());
  const Eigen::Matrix2cd pair = J.topLeftCorner(2, 2);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd> es(pair);
  EXPECT_NEAR(es.eigenvalues()[0], -2.0, 1e-6);  // backward: -n
  EXPECT_NEAR(es.eigenvalues()[1], 2.0, 1e-6);   // forward: +n
  Eigen::VectorXcd fw = Eigen::VectorXcd::Zero(nm);
  fw.head(2) = es.eigenvectors().col(1);
  const auto sf = shapeHarmonics(h, fw);
  EXPECT_EQ(sf.nodal_diameters, 2);
  EXPECT_NEAR(sf.forward, 1.0, 1e-6);
}

TEST(Campbell, ModeFamilies) {
  ShapeHarmonics s;
  EXPECT_EQ(modeFamily(s), "unknown");
  s.nodal_diameters = 0;
  s.circumferential = 0.9, s.radial = 0.05, s.axial = 0.05;
  EXPECT_EQ(modeFamily(s), "torsional");
  s.circumferential = 0.1, s.radial = 0.2, s.axial = 0.7;
  EXPECT_EQ(modeFamily(s), "axial");
  s.circumferential = 0.1, s.radial = 0.7, s.axial = 0.2;
  EXPECT_EQ(modeFamily(s), "radial");
  s.nodal_diameters = 1;
  EXPECT_EQ(modeFamily(s), "bending");
  s.nodal_diameters = 3;
  EXPECT_EQ(modeFamily(s), "radial");
  s.axial = 0.8, s.radial = 0.1, s.circumferential = 0.1;
  EXPECT_EQ(modeFamily(s), "axial");
}

TEST(Campbell, SpeedsInAnyOrderKeepTheirPlace) {
  const ElasticBodyModel model(ring().data);
  const auto h = modalHarmonics(ring().data, ring().sections);
  for (auto frame : {CampbellFrame::Rotating, CampbellFrame::Fixed}) {
    CampbellOptions sorted, shuffled;
    sorted.speeds = {0.0, 5.0, 10.0};
    shuffled.speeds = {10.0, 0.0, 5.0};
    sorted.frame = shuffled.frame = frame;
    const auto a = campbellDiagram(model, &h, sorted);
    const auto b = campbellDiagram(model, &h, shuffled);
    ASSERT_EQ(a.curves.size(), b.curves.size());
    EXPECT_EQ(b.speeds, shuffled.speeds);
    for (size_t i = 0; i < a.curves.size(); ++i) {
      EXPECT_NEAR(b.curves[i].frequencies_hz[0], a.curves[i].frequencies_hz[2], 1e-9);
      EXPECT_NEAR(b.curves[i].frequencies_hz[1], a.curves[i].frequencies_hz[0], 1e-9);
      EXPECT_NEAR(b.curves[i].frequencies_hz[2], a.curves[i].frequencies_hz[1], 1e-9);
    }
  }
}

TEST(Campbell, ABasisWithoutAPairsPartnerGivesAStandingWaveAndTwoFixedCurves) {
  // Drop the second shape of the lowest pair (in-plane n = 2): the first one is left without its partner.
  auto data = ring().data;
  const int nm = static_cast<int>(data.H.cols());
  std::vector<int> keep = {0};
  for (int i = 2; i < nm; ++i) keep.push_back(i);
  Eigen::MatrixXd H(data.H.rows(), static_cast<Eigen::Index>(keep.size()));
  Eigen::VectorXd omega(H.cols()), zeta(H.cols());
  for (size_t q = 0; q < keep.size(); ++q) {
    H.col(static_cast<Eigen::Index>(q)) = data.H.col(keep[q]);
    omega[static_cast<Eigen::Index>(q)] = data.omega[keep[q]];
    zeta[static_cast<Eigen::Index>(q)] = data.damping_ratio[keep[q]];
  }
  data.H = H;
  data.omega = omega;
  data.damping_ratio = zeta;
  const ElasticBodyModel model(data);
  const auto h = modalHarmonics(data, ring().sections);
  CampbellOptions o;
  o.speeds = {0.0, 5.0};
  const auto rot = campbellDiagram(model, &h, o);
  ASSERT_EQ(rot.curves.front().nodal_diameters, 2);
  EXPECT_EQ(rot.curves.front().wave, WaveDirection::Standing);
  o.frame = CampbellFrame::Fixed;
  const auto fix = campbellDiagram(model, &h, o);
  EXPECT_EQ(fix.curves.size(), rot.curves.size() + 1);
  int from_standing = 0;
  for (const auto& c : fix.curves) from_standing += c.from_standing_wave ? 1 : 0;
  EXPECT_EQ(from_standing, 2);
  ASSERT_FALSE(fix.warnings.empty());
  EXPECT_NE(fix.warnings.back().find("standing"), std::string::npos);
  // The two curves are |f_r -+ n Omega / 2 pi| of the one rotating-frame frequency.
  const auto& c = fix.curves.front();
  ASSERT_TRUE(c.from_standing_wave);
  EXPECT_NEAR(c.frequencies_hz[1], c.rotating_hz[1] - 2 * 5.0 / (2 * std::numbers::pi), 1e-9);
}

TEST(Campbell, PastADivergenceTheSolverFallsBackAndFlagsIt) {
  const ElasticBodyModel model(ring().data);
  const auto h = modalHarmonics(ring().data, ring().sections);
  const double omega1 = ring().data.omega.minCoeff();
  CampbellOptions o;
  o.speeds = {0.0, 0.5 * omega1, 2.0 * omega1};  // no geometric stiffening: the in-plane modes soften
  const auto d = campbellDiagram(model, &h, o);
  ASSERT_EQ(d.curves.size(), static_cast<size_t>(model.modes()));
  bool diverges = false;
  for (const auto& c : d.curves) {
    EXPECT_EQ(c.growth_rate[0], 0.0);
    EXPECT_EQ(c.growth_rate[1], 0.0);
    diverges = diverges || c.growth_rate[2] > 0;
    for (double f : c.frequencies_hz) EXPECT_TRUE(std::isfinite(f));
  }
  EXPECT_TRUE(diverges);
  ASSERT_FALSE(d.warnings.empty());
  EXPECT_NE(d.warnings.front().find("not positive definite"), std::string::npos) << d.warnings.front();
}

}  // namespace
}  // namespace railflex::mbs
