// Validation of the Campbell diagram (core/mbs/campbell.h, docs/methods/campbell.md) on small free bodies
// of revolution meshed with fe::revolve and reduced by the plain free eigen-solution (revolved_test_bodies.h):
// * the linearization of ElasticBodyModel::evaluate about w = 0 at a constant pitch rate gives exactly the
//   Campbell matrices (M, G, K - Omega^2 K_c + Omega^2 K_geo): the diagram uses the simulation's terms;
// * a thin ring's in-plane n-diameter pairs split in the rotating frame by +-2n/(n^2+1) Omega (G.H. Bryan,
//   "On the beats in the vibrations of a revolving cylinder or bell", Proc. Cambridge Phil. Soc. 7 (1890)
//   101-111; Huang & Soedel, J. Sound Vib. 115 (1987) 253-274), the forward wave lower, so that in the
//   non-rotating frame the pair splits by +-n (n^2-1)/(n^2+1) Omega (the pattern precesses at
//   (n^2-1)/(n^2+1) Omega, Bryan's gyroscope effect);
// * a thin annular plate's out-of-plane (axial) n-diameter pairs do not split in the rotating frame to first
//   order (Coriolis forces act in the plane; only the rotary inertia of the thickness couples them) and split
//   by +-n Omega in the non-rotating frame (Lamb & Southwell, "The vibrations of a spinning disk", Proc. Roy.
//   Soc. A 99 (1921) 272-280); its n = 0 modes shift only to second order in Omega.
// Speeds are small against the frequencies (first-order regime); tolerances as stated at each check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/mbs/campbell.h"
#include "revolved_test_bodies.h"

namespace railflex::mbs {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// The curves of order n and family `family`, the lowest `pairs` pairs of them (forward and backward each),
// in ascending frequency at the lowest speed.
std::vector<const CampbellCurve*> curvesOf(const CampbellDiagram& d, int n, const std::string& family) {
  std::vector<const CampbellCurve*> out;
  for (const auto& c : d.curves)
    if (c.nodal_diameters == n && c.family == family) out.push_back(&c);
  return out;
}

struct PairSplit {
  double forward_hz = 0, backward_hz = 0;  // at speed index 1
};

// The lowest forward and backward curve of order n and family at speed index `at`.
PairSplit lowestPair(const CampbellDiagram& d, int n, const std::string& family, size_t at) {
  PairSplit p;
  bool f = false, b = false;
  for (const auto* c : curvesOf(d, n, family)) {
    if (c->wave == WaveDirection::Forward && !f) {
      p.forward_hz = c->frequencies_hz[at];
      f = true;
    }
    if (c->wave == WaveDirection::Backward && !b) {
      p.backward_hz = c->frequencies_hz[at];
      b = true;
    }
  }
  EXPECT_TRUE(f && b) << "no forward/backward pair of n = " << n << " " << family;
  return p;
}

TEST(CampbellValidation, LinearizationOfTheSimulationsEquationsGivesTheCampbellMatrices) {
  auto body = testing::thinRing(0.5, 0.01, 0.02, 10.0, 10);
  const int nm = static_cast<int>(body.data.H.cols());
  // A synthetic geometric stiffness, so that the K_geo term is checked too.
  Eigen::MatrixXd R = Eigen::MatrixXd::Random(nm, nm);
  body.data.K_geometric_spin = 0.3 * (R + R.transpose());
  body.data.damping_ratio = Eigen::VectorXd::Constant(nm, 0.02);
  const ElasticBodyModel model(body.data);
  const CampbellMatrices m = campbellMatrices(model);
  ElasticBodyWorkspace ws(model);
  const int n = model.dofs();
  Eigen::MatrixXd Mq(n, n);
  Eigen::VectorXd Q0(n), Q(n);
  for (double spin : {40.0, 173.0}) {
    // Constant pitch rate at an arbitrary attitude and position: omega = spin e_y, no angular acceleration.
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd = Eigen::VectorXd::Zero(n);
    q.segment<3>(0) << 0.3, -0.2, 0.45;
    q.segment<3>(3) << 0.2, -0.15, 0.7;  // yaw roll pitch
    qd[5] = spin;
    model.evaluate(q, qd, ElasticBodyLoads{}, ws, Mq, Q0);
    Eigen::MatrixXd dQ_dw(nm, nm), dQ_dwd(nm, nm);
    for (int i = 0; i < nm; ++i) {
      Eigen::VectorXd qi = q, qdi = qd;
      qi[6 + i] = 1e-3;  // Q is linear in w and wdot at fixed rates: one-sided differences are exact
      model.evaluate(qi, qd, ElasticBodyLoads{}, ws, Mq, Q);
      dQ_dw.col(i) = (Q.tail(nm) - Q0.tail(nm)) / 1e-3;
      qdi[6 + i] = 1e-3;
      model.evaluate(q, qdi, ElasticBodyLoads{}, ws, Mq, Q);
      dQ_dwd.col(i) = (Q.tail(nm) - Q0.tail(nm)) / 1e-3;
    }
    model.evaluate(q, qd, ElasticBodyLoads{}, ws, Mq, Q0);
    const Eigen::MatrixXd K = m.stiffness(spin);
    const Eigen::MatrixXd G = spin * m.G1 + Eigen::MatrixXd(model.modalDamping().asDiagonal());
    const double k_err = (-dQ_dw - K).norm() / K.norm();
    const double g_err = (-dQ_dwd - G).norm() / G.norm();
    const double m_err = (Mq.bottomRightCorner(nm, nm) - m.M).norm() / m.M.norm();
    std::printf(
        "spin %.0f rad/s: |dQ/dw + K| / |K| = %.2e, |dQ/dwdot + G + C| / |G + C| = %.2e, M_ff %.1e "
        "(|Omega G1| / |C| = %.1f, |Omega^2 (K_c - K_geo)| / |K| = %.2e)\n",
        spin, k_err, g_err, m_err, (spin * m.G1).norm() / model.modalDamping().norm(),
        (spin * spin * (m.Kc - m.Kg)).norm() / K.norm());
    // Differences of Q of size |K| 1e-3 against Q ~ |K|: rounding ~1e-13 relative.
    EXPECT_LT(k_err, 1e-9);
    EXPECT_LT(g_err, 1e-9);
    EXPECT_LT(m_err, 1e-15);
    // The prescribed rigid motion has no acceleration, so the coupling M_fr q_r'' adds nothing: the modal
    // rows alone are the Campbell problem. The gyroscopic matrix is skew, K_c symmetric.
    EXPECT_LT((m.G1 + m.G1.transpose()).norm(), 1e-12 * m.G1.norm());
    EXPECT_LT((m.Kc - m.Kc.transpose()).norm(), 1e-12 * m.Kc.norm());
  }
}

TEST(CampbellValidation, ThinRingInPlanePairsSplitByBryansFactor) {
  // R = 0.5 m, h = 10 mm radial, 20 mm axial (in-plane bending the softest), 5 deg sections.
  const auto body = testing::thinRing(0.5, 0.01, 0.02, 5.0, 16);
  const ElasticBodyModel model(body.data);
  const auto h = modalHarmonics(body.data, body.sections);
  ASSERT_TRUE(h.available) << h.note;
  const double omega2 = body.data.omega.minCoeff();  // the in-plane n = 2 pair is the lowest
  const double spin = 0.01 * omega2;
  CampbellOptions o;
  o.speeds = {0.0, spin};
  const auto rot = campbellDiagram(model, &h, o);
  o.frame = CampbellFrame::Fixed;
  const auto fix = campbellDiagram(model, &h, o);
  for (int n : {2, 3}) {
    const auto r = lowestPair(rot, n, "radial", 1);
    const auto f = lowestPair(fix, n, "radial", 1);
    const double unit = spin / kTwoPi;  // Omega in Hz
    const double bryan_rot = 2.0 * n / (n * n + 1.0);
    const double bryan_fix = n * (n * n - 1.0) / (n * n + 1.0);
    const double measured_rot = (r.backward_hz - r.forward_hz) / 2 / unit;
    const double measured_fix = (f.forward_hz - f.backward_hz) / 2 / unit;
    std::printf(
        "ring n = %d in-plane (f0 %.3f Hz, Omega %.3f rad/s): rotating split %.5f Omega (Bryan %.5f, %+.3f %%), "
        "fixed split %.5f Omega (Bryan %.5f, %+.3f %%)\n",
        n, curvesOf(rot, n, "radial").front()->frequencies_hz[0], spin, measured_rot, bryan_rot,
        100 * (measured_rot / bryan_rot - 1), measured_fix, bryan_fix, 100 * (measured_fix / bryan_fix - 1));
    // Thin-ring theory (inextensional, no shear or rotary inertia) against the solid ring of h/R = 0.02:
    // O(n^2 (h/R)^2) ~ 0.2 %, plus O((Omega/omega)^2) = 1e-4 from the first-order regime: 1 % tolerance.
    EXPECT_NEAR(measured_rot / bryan_rot, 1.0, 0.01) << "n = " << n;
    EXPECT_NEAR(measured_fix / bryan_fix, 1.0, 0.01) << "n = " << n;
  }
}

TEST(CampbellValidation, AnnularPlateAxialPairsSplitByNOmegaInTheFixedFrameOnly) {
  // Free annular plate 0.1 .. 0.4 m, 10 mm thick, 7.5 deg sections.
  const auto body = testing::annularPlate(0.1, 0.4, 0.01, 6, 7.5, 14);
  const ElasticBodyModel model(body.data);
  const auto h = modalHarmonics(body.data, body.sections);
  ASSERT_TRUE(h.available) << h.note;
  const double spin = 0.01 * body.data.omega.minCoeff();
  CampbellOptions o;
  o.speeds = {0.0, spin, 2 * spin};
  const auto rot = campbellDiagram(model, &h, o);
  o.frame = CampbellFrame::Fixed;
  const auto fix = campbellDiagram(model, &h, o);
  const double unit = spin / kTwoPi;
  for (int n : {2, 3}) {
    const auto r = lowestPair(rot, n, "axial", 1);
    const auto f = lowestPair(fix, n, "axial", 1);
    const double rot_split = (r.backward_hz - r.forward_hz) / 2 / (n * unit);
    const double fix_split = (f.forward_hz - f.backward_hz) / 2 / (n * unit);
    std::printf(
        "plate n = %d axial (f0 %.3f Hz, Omega %.3f rad/s): rotating split %.2e n Omega, fixed split %.6f n "
        "Omega\n",
        n, curvesOf(rot, n, "axial").front()->frequencies_hz[0], spin, rot_split, fix_split);
    // The rotary inertia of the thickness couples the pair through Coriolis: O((t/L)^2) of n Omega.
    EXPECT_LT(std::abs(rot_split), 2e-3) << "n = " << n;
    EXPECT_NEAR(fix_split, 1.0, 2e-3) << "n = " << n;
  }
  // n = 0 (umbrella) mode: a single mode, no first-order shift: f(Omega) - f(0) ~ Omega^2.
  const auto zero = curvesOf(rot, 0, "axial");
  ASSERT_FALSE(zero.empty());
  const auto& c = *zero.front();
  const double d1 = c.frequencies_hz[1] - c.frequencies_hz[0], d2 = c.frequencies_hz[2] - c.frequencies_hz[0];
  std::printf("plate n = 0 axial (f0 %.3f Hz): shift %.3e Hz at Omega (%.2e Omega), %.3e Hz at 2 Omega (ratio %.3f)\n",
              c.frequencies_hz[0], d1, d1 / unit, d2, d2 / d1);
  EXPECT_LT(std::abs(d1), 1e-3 * unit);  // no first-order term
  EXPECT_NEAR(d2 / d1, 4.0, 0.05);       // second order
  const auto fixed_zero = curvesOf(fix, 0, "axial");
  ASSERT_FALSE(fixed_zero.empty());
  EXPECT_EQ(fixed_zero.front()->frequencies_hz, c.frequencies_hz);  // n = 0: the same in both frames
}

}  // namespace
}  // namespace railflex::mbs
