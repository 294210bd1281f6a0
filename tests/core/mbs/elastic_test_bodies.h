#pragma once
// Small elastic bodies for the floating-frame tests, built from scratch: a straight beam along the
// body y axis (the axle direction of a wheelset) discretized into stations joined by 3D
// Euler-Bernoulli frame elements (Przemieniecki, "Theory of Matrix Structural Analysis", 1968, ch. 5);
// the mass of each station sits in a ring of point masses around the axis. The modes come from the
// dense generalized eigenproblem K phi = lambda M phi (mass-normalized, phi^T M phi = I).
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "core/mbs/elastic_body.h"
#include "core/mbs/free_elastic_body_ode.h"
#include "core/mbs/rigid_body.h"
#include "core/solver/integrator.h"

namespace railflex::mbs::testing {

struct RingBeamSpec {
  int stations = 6;
  double length = 2.0;       // along body y [m]
  double ring_radius = 0.1;  // [m]
  int ring_masses = 4;       // point masses per station, evenly spaced around the axis
  double ring_phase = 0.0;   // angle of the first ring mass from body x towards body z [rad]
  double station_mass = 10;  // [kg]
  double EA = 2e8;           // axial stiffness [N]
  double GJ = 1e5;           // torsional stiffness [N m^2]
  double EI = 1e5;           // bending stiffness, both planes [N m^2]
  // True: a ring mass follows the rotation of its section (d = t + theta x p), giving rotary and polar
  // inertia. False: it only translates with the section (no rotary inertia; torsion is then absent).
  bool section_rotation = true;
  bool clamp_first = false;  // true: modes clamped at station 0 (frame attached there), else free-free
  int modes = 6;
  Eigen::Vector3d origin_offset = Eigen::Vector3d::Zero();  // position of station 0 in the body frame [m]
  double damping_ratio = 0.0;
  // Geometric stiffness of the centrifugal prestress for spin about the shaft axis (body y): a ring
  // mass m at offset p of a section turned by theta moves by theta x p + 1/2 theta x (theta x p)
  // exactly; the second-order part works against its centrifugal force m Omega^2 p, which gives the
  // section stiffness Omega^2 sum m (|p|^2 I - p p^T) on the rotation DOFs (only with section_rotation).
  bool geometric_stiffening = false;
};

inline Eigen::Matrix3d skewOf(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// Element stiffness of a 3D frame element along its local x axis, DOFs (u v w thx thy thz) per node.
inline Eigen::Matrix<double, 12, 12> frameElementStiffness(double L, double EA, double GJ, double EI) {
  Eigen::Matrix<double, 12, 12> k = Eigen::Matrix<double, 12, 12>::Zero();
  auto add = [&](const int(&idx)[4], const Eigen::Matrix4d& b) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) k(idx[i], idx[j]) += b(i, j);
  };
  k(0, 0) = k(6, 6) = EA / L;
  k(0, 6) = k(6, 0) = -EA / L;
  k(3, 3) = k(9, 9) = GJ / L;
  k(3, 9) = k(9, 3) = -GJ / L;
  Eigen::Matrix4d b;
  b << 12, 6 * L, -12, 6 * L, 6 * L, 4 * L * L, -6 * L, 2 * L * L, -12, -6 * L, 12, -6 * L, 6 * L, 2 * L * L, -6 * L,
      4 * L * L;
  b *= EI / (L * L * L);
  add({1, 5, 7, 11}, b);  // bending in the local x-y plane (v, theta_z)
  Eigen::Matrix4d s = Eigen::Vector4d(1, -1, 1, -1).asDiagonal();
  add({2, 4, 8, 10}, s * b * s);  // bending in the local x-z plane (w, theta_y)
  return k;
}

struct RingBeam {
  ElasticBodyData data;
  Eigen::VectorXd all_omega;  // every elastic eigenfrequency of the FE model [rad/s]
  // The FE model on station DOFs (ux uy uz thx thy thz per station, body axes).
  Eigen::MatrixXd K, M;
  Eigen::MatrixXd K_geometric_spin;  // station-level geometric stiffness per unit spin^2
  Eigen::MatrixXd Phi;               // station DOFs x retained modes
};

inline RingBeam makeRingBeam(const RingBeamSpec& spec) {
  using Eigen::MatrixXd;
  using Eigen::Vector3d;
  const int ns = spec.stations;
  const int ndof = 6 * ns;  // station DOFs (ux uy uz thx thy thz), body axes
  const double Le = spec.length / (ns - 1);
  // Local element axes: x_l = body y, y_l = body z, z_l = body x (v_local = T v_body).
  Eigen::Matrix3d T;
  T << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  Eigen::Matrix<double, 12, 12> Tt = Eigen::Matrix<double, 12, 12>::Zero();
  for (int b = 0; b < 4; ++b) Tt.block<3, 3>(3 * b, 3 * b) = T;
  const Eigen::Matrix<double, 12, 12> ke = Tt.transpose() * frameElementStiffness(Le, spec.EA, spec.GJ, spec.EI) * Tt;
  MatrixXd K = MatrixXd::Zero(ndof, ndof), M = MatrixXd::Zero(ndof, ndof);
  for (int e = 0; e + 1 < ns; ++e) K.block<12, 12>(6 * e, 6 * e) += ke;

  const double c = spec.section_rotation ? 1.0 : 0.0;
  const double mj = spec.station_mass / spec.ring_masses;
  std::vector<Eigen::Matrix<double, 3, 6>> L_ring;
  std::vector<Vector3d> p_ring;
  for (int j = 0; j < spec.ring_masses; ++j) {
    const double phi = spec.ring_phase + 2 * std::numbers::pi * j / spec.ring_masses;
    const Vector3d p(spec.ring_radius * std::cos(phi), 0, spec.ring_radius * std::sin(phi));
    Eigen::Matrix<double, 3, 6> L;
    L << Eigen::Matrix3d::Identity(), -c * skewOf(p);
    L_ring.push_back(L);
    p_ring.push_back(p);
  }
  for (int i = 0; i < ns; ++i)
    for (const auto& L : L_ring) M.block<6, 6>(6 * i, 6 * i) += mj * L.transpose() * L;

  // Retained DOFs: drop the clamped station; without section rotation drop the (massless) torsion.
  std::vector<int> kept_t, kept_r;  // translational / rotational DOFs kept
  for (int i = spec.clamp_first ? 1 : 0; i < ns; ++i)
    for (int d = 0; d < 6; ++d) {
      if (d < 3)
        kept_t.push_back(6 * i + d);
      else if (spec.section_rotation || d != 4)
        kept_r.push_back(6 * i + d);
    }
  auto sub = [](const MatrixXd& A, const std::vector<int>& r, const std::vector<int>& cidx) {
    MatrixXd S(r.size(), cidx.size());
    for (size_t i = 0; i < r.size(); ++i)
      for (size_t j = 0; j < cidx.size(); ++j) S(i, j) = A(r[i], cidx[j]);
    return S;
  };
  MatrixXd Phi_full;  // ndof x nmodes
  Eigen::VectorXd lambda;
  if (spec.section_rotation) {
    std::vector<int> kept = kept_t;
    kept.insert(kept.end(), kept_r.begin(), kept_r.end());
    Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> ges(sub(K, kept, kept), sub(M, kept, kept));
    lambda = ges.eigenvalues();
    Phi_full = MatrixXd::Zero(ndof, lambda.size());
    for (size_t i = 0; i < kept.size(); ++i) Phi_full.row(kept[i]) = ges.eigenvectors().row(static_cast<int>(i));
  } else {
    // Massless rotations: static condensation K_tt - K_tr K_rr^-1 K_rt is exact.
    const MatrixXd Ktt = sub(K, kept_t, kept_t), Ktr = sub(K, kept_t, kept_r), Krr = sub(K, kept_r, kept_r);
    const MatrixXd Kc = Ktt - Ktr * Krr.llt().solve(Ktr.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> ges(Kc, sub(M, kept_t, kept_t));
    lambda = ges.eigenvalues();
    Phi_full = MatrixXd::Zero(ndof, lambda.size());
    for (size_t i = 0; i < kept_t.size(); ++i) Phi_full.row(kept_t[i]) = ges.eigenvectors().row(static_cast<int>(i));
  }
  // Elastic modes only (free-free: the rigid-body modes have lambda ~ 0).
  std::vector<int> elastic;
  for (int i = 0; i < lambda.size(); ++i)
    if (lambda[i] > 1e-6 * lambda.maxCoeff()) elastic.push_back(i);

  RingBeam out;
  out.K = K;
  out.M = M;
  out.K_geometric_spin = MatrixXd::Zero(ndof, ndof);
  for (int i = 0; i < ns && spec.section_rotation; ++i)
    for (const Vector3d& p : p_ring)
      out.K_geometric_spin.block<3, 3>(6 * i + 3, 6 * i + 3) +=
          mj * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
  out.all_omega.resize(static_cast<int>(elastic.size()));
  for (size_t i = 0; i < elastic.size(); ++i) out.all_omega[static_cast<int>(i)] = std::sqrt(lambda[elastic[i]]);
  const int nm = std::min<int>(spec.modes, static_cast<int>(elastic.size()));
  ElasticBodyData& d = out.data;
  const int nodes = ns * spec.ring_masses;
  d.node_mass = Eigen::VectorXd::Constant(nodes, mj);
  d.H.setZero(3 * nodes, nm);
  d.omega.resize(nm);
  d.damping_ratio = Eigen::VectorXd::Constant(nm, spec.damping_ratio);
  for (int m = 0; m < nm; ++m) d.omega[m] = out.all_omega[m];
  for (int i = 0; i < ns; ++i)
    for (int j = 0; j < spec.ring_masses; ++j) {
      const int k = i * spec.ring_masses + j;
      d.rho_body.push_back(spec.origin_offset + Vector3d(0, i * Le, 0) + p_ring[j]);
      for (int m = 0; m < nm; ++m) d.H.block<3, 1>(3 * k, m) = L_ring[j] * Phi_full.block<6, 1>(6 * i, elastic[m]);
    }
  out.Phi.resize(ndof, nm);
  for (int m = 0; m < nm; ++m) out.Phi.col(m) = Phi_full.col(elastic[m]);
  if (spec.geometric_stiffening) d.K_geometric_spin = out.Phi.transpose() * out.K_geometric_spin * out.Phi;
  return out;
}

// The free body's first-order form (core/mbs/free_elastic_body_ode.h) with its right-hand side for an integrator.
class ElasticBodyOde : public railflex::mbs::FreeElasticBodyOde {
 public:
  using railflex::mbs::FreeElasticBodyOde::FreeElasticBodyOde;
  solver::RhsFunction function() {
    return [this](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) { rhs(x, xd); };
  }
};

// Brute-force node sums (independent of the invariants) for checks.
struct BodyMomenta {
  double kinetic_energy = 0;
  Eigen::Vector3d linear_track = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_track = Eigen::Vector3d::Zero();  // about the track origin
};

inline BodyMomenta momentaByNodes(const ElasticBodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  BodyMomenta b;
  for (int k = 0; k < model.nodes(); ++k) {
    const NodeKinematics nk = nodeKinematics(model, q, qd, k);
    const double m = model.data().node_mass[k];
    b.kinetic_energy += 0.5 * m * nk.velocity_track.squaredNorm();
    b.linear_track += m * nk.velocity_track;
    b.angular_track += m * nk.position_track.cross(nk.velocity_track);
  }
  return b;
}

}  // namespace railflex::mbs::testing
