#include "core/fe/craig_bampton.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "core/base/error.h"

namespace railflex::fe {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

Eigen::MatrixXd rigidBodyModes(const Mesh& mesh) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(mesh.dofCount(), 6);
  for (int k = 0; k < mesh.nodeCount(); ++k) {
    R.block<3, 3>(3 * k, 0).setIdentity();
    R.block<3, 3>(3 * k, 3) = -skew(mesh.nodes[k]);  // u = theta x x
  }
  return R;
}

CraigBamptonResult craigBampton(const Mesh& mesh, const IsotropicMaterial& material, const AssemblyOptions& assembly,
                                const CraigBamptonOptions& options) {
  return craigBampton(mesh, assemble(mesh, material, assembly), material, assembly.formulation, options);
}

CraigBamptonResult craigBampton(const Mesh& mesh, const SystemMatrices& sys, const IsotropicMaterial& material,
                                HexFormulation formulation, const CraigBamptonOptions& options) {
  if (sys.K.rows() != mesh.dofCount() || sys.M.rows() != mesh.dofCount())
    throw InputError("", "matrices", "stiffness and mass must both be given over the mesh's 3 N DOFs");
  if (options.interface_sets.empty()) throw InputError("", "--interface", "expected at least one interface node set");
  const int N = mesh.nodeCount();
  std::vector<int> set_of(N, -1);
  CraigBamptonResult out;
  for (size_t s = 0; s < options.interface_sets.size(); ++s) {
    const auto& name = options.interface_sets[s];
    const auto* set = findNodeSet(mesh, name);
    if (!set || set->empty()) {
      std::string known;
      for (const auto& [n, v] : mesh.node_sets) known += (known.empty() ? "" : ", ") + n;
      throw InputError("", "interface set " + name, "no such (non-empty) node set; known: " + known);
    }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k : *set) {
      if (set_of[k] >= 0)
        throw InputError(
            "", "interface set " + name,
            fmt::format("node {} also belongs to interface set {}", k + 1, options.interface_sets[set_of[k]]));
      set_of[k] = static_cast<int>(s);
      c += mesh.nodes[k];
    }
    out.interface_points.push_back(c / static_cast<double>(set->size()));
  }
  const int nb = 6 * static_cast<int>(options.interface_sets.size());
  // q = [interior DOFs, interface-point DOFs]; u = T q.
  std::vector<int> interior(N, -1);
  int ni = 0;
  for (int k = 0; k < N; ++k)
    if (set_of[k] < 0) interior[k] = ni++;
  const int nq = 3 * ni + nb;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(3 * N + 9 * N);
  for (int k = 0; k < N; ++k) {
    if (set_of[k] < 0) {
      for (int d = 0; d < 3; ++d) t.emplace_back(3 * k + d, 3 * interior[k] + d, 1.0);
      continue;
    }
    const int c0 = 3 * ni + 6 * set_of[k];
    const Eigen::Matrix3d S = -skew(mesh.nodes[k] - out.interface_points[set_of[k]]);
    for (int d = 0; d < 3; ++d) {
      t.emplace_back(3 * k + d, c0 + d, 1.0);
      for (int e = 0; e < 3; ++e)
        if (S(d, e) != 0) t.emplace_back(3 * k + d, c0 + 3 + e, S(d, e));
    }
  }
  SparseMatrix T(mesh.dofCount(), nq);
  T.setFromTriplets(t.begin(), t.end());

  const SparseMatrix Kr = SparseMatrix(T.transpose()) * sys.K * T;
  const SparseMatrix Mr = SparseMatrix(T.transpose()) * sys.M * T;
  std::vector<int> keep(nq, -1);
  for (int i = 0; i < 3 * ni; ++i) keep[i] = i;
  const int nii = 3 * ni;
  const SparseMatrix Kii = restrictMatrix(Kr, keep, nii), Mii = restrictMatrix(Mr, keep, nii);
  Eigen::MatrixXd Kib = Eigen::MatrixXd::Zero(nii, nb);
  for (int c = 0; c < nb; ++c)
    for (SparseMatrix::InnerIterator it(Kr, nii + c); it; ++it)
      if (it.row() < nii) Kib(it.row(), c) = it.value();

  // Fixed-interface modes and static modes from one factorization of K_ii (shift 0).
  EigenOptions eo;
  eo.modes = std::max(1, options.fixed_interface_modes);
  eo.fmax = options.fmax;
  eo.shift_hz = 0.0;
  eo.rigid_below_hz = 0.0;
  const Eigen::MatrixXd rhs = -Kib;
  Eigen::MatrixXd Psi;
  const auto fixed = solveEigenAndSystem(Kii, Mii, eo, &rhs, &Psi);
  const int m = static_cast<int>(fixed.modes.cols());
  out.fixed_interface_hz = fixed.frequencies_hz;

  Eigen::MatrixXd Phi = Eigen::MatrixXd::Zero(nq, m + nb);
  Phi.topLeftCorner(nii, m) = fixed.modes;
  Phi.topRightCorner(nii, nb) = Psi;
  Phi.bottomRightCorner(nb, nb).setIdentity();
  const Eigen::MatrixXd Kh = Phi.transpose() * (Kr * Phi), Mh = Phi.transpose() * (Mr * Phi);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(0.5 * (Kh + Kh.transpose()),
                                                                      0.5 * (Mh + Mh.transpose()));
  if (ges.info() != Eigen::Success)
    throw NumericalError(0.0, "Craig-Bampton", "reduced generalized eigenproblem failed");
  // The basis contains the six rigid-body motions exactly (zero eigenvalues): drop them.
  constexpr int kRigid = 6;
  const int n_el = m + nb - kRigid;
  const Eigen::VectorXd lambda = ges.eigenvalues();
  const double rigid_limit = 1e-6 * std::max(1.0, lambda.cwiseAbs().maxCoeff());
  for (int i = 0; i < kRigid; ++i)
    if (std::abs(lambda[i]) > rigid_limit)
      throw NumericalError(0.0, "Craig-Bampton",
                           fmt::format("expected 6 rigid-body modes, mode {} has {:.3g} Hz", i + 1,
                                       std::sqrt(std::abs(lambda[i])) / (2 * std::numbers::pi)));
  if (std::abs(lambda[kRigid]) <= rigid_limit)
    throw NumericalError(0.0, "Craig-Bampton", "more than 6 rigid-body modes: is the mesh connected?");
  const Eigen::MatrixXd X = ges.eigenvectors().rightCols(n_el);
  out.H = T * (Phi * X);
  out.frequencies_hz = lambda.tail(n_el).cwiseSqrt() / (2 * std::numbers::pi);
  out.damping_ratio = Eigen::VectorXd::Constant(n_el, options.damping_ratio);

  const Eigen::MatrixXd MH = sys.M * out.H;
  out.orthonormality_error = (out.H.transpose() * MH - Eigen::MatrixXd::Identity(n_el, n_el)).cwiseAbs().maxCoeff();
  const Eigen::MatrixXd R = rigidBodyModes(mesh);
  const Eigen::MatrixXd RMR = R.transpose() * (sys.M * R);
  // Relative coupling: |H^T M r| / sqrt(r^T M r) for each rigid motion r (H is M-normalized).
  double coupling = 0;
  const Eigen::MatrixXd HMR = MH.transpose() * R;
  for (int j = 0; j < 6; ++j) coupling = std::max(coupling, HMR.col(j).cwiseAbs().maxCoeff() / std::sqrt(RMR(j, j)));
  out.rigid_coupling = coupling;

  if (options.compute_stress) {
    out.stress_modes.reserve(n_el);
    for (int i = 0; i < n_el; ++i) out.stress_modes.push_back(nodalStress(mesh, material, formulation, out.H.col(i)));
  }
  if (options.compare_full_model) {
    // The full model with the same rigid interface constraints, free, in the band of the reduced set.
    EigenOptions fo;
    fo.modes = n_el + kRigid;
    fo.fmax = options.compare_band_hz > 0 ? options.compare_band_hz : out.frequencies_hz.maxCoeff();
    const auto full = solveEigen(Kr, Mr, fo);
    out.full_model_hz = full.frequencies_hz.tail(full.frequencies_hz.size() - full.rigid_modes);
  }
  return out;
}

}  // namespace railflex::fe
