#include "core/fe/craig_bampton.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <unordered_map>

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

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The in-plane nodal loads (axial, radial, tangential per profile node) of a unit generalized rim load:
// the pose fit's transpose D (D^T D)^-1 e for axial, radial and roll (D: the pose's displacement of each
// node, d_y = dy - (r - r_c) dphi, d_r = dr + (y - y_c) dphi), the mean for the tangential direction.
Eigen::MatrixXd rimPattern(const std::vector<double>& y, const std::vector<double>& r, RimLoadDirection direction) {
  const int n = static_cast<int>(y.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, 3);  // columns: axial, radial, tangential
  if (direction == RimLoadDirection::Tangential) {
    out.col(2).setConstant(1.0 / n);
    return out;
  }
  double yc = 0, rc = 0;
  for (int i = 0; i < n; ++i) yc += y[i] / n, rc += r[i] / n;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    D.row(2 * i) << 1, 0, -(r[i] - rc);
    D.row(2 * i + 1) << 0, 1, y[i] - yc;
  }
  const Eigen::Vector3d g = Eigen::Vector3d::Unit(direction == RimLoadDirection::Axial    ? 0
                                                  : direction == RimLoadDirection::Radial ? 1
                                                                                          : 2);
  const Eigen::VectorXd nodal = D * (D.transpose() * D).ldlt().solve(g);
  for (int i = 0; i < n; ++i) out.row(i) << nodal[2 * i], nodal[2 * i + 1], 0;
  return out;
}

}  // namespace

const char* toString(StaticCorrection correction) {
  return correction == StaticCorrection::Tread ? "tread" : "none";
}

StaticCorrection parseStaticCorrection(const std::string& text, const std::string& field) {
  if (text == "none") return StaticCorrection::None;
  if (text == "tread") return StaticCorrection::Tread;
  throw InputError("", field, fmt::format("expected \"none\" or \"tread\", got \"{}\"", text));
}

Eigen::MatrixXd rimHarmonicLoads(const Mesh& mesh, const std::vector<RimHarmonicLoad>& loads) {
  const auto& rs = mesh.revolved;
  if (rs.section.size() != mesh.nodes.size() || rs.section_count < 3 || rs.profile_sizes.empty())
    throw InputError("", "revolved",
                     "rim loads (static correction) need a revolved wheelset mesh with its running surfaces");
  const int sections = rs.section_count;
  std::unordered_map<long, int> node_of;  // plane node * sections + section -> 3D node
  for (int k = 0; k < mesh.nodeCount(); ++k)
    if (rs.section[k] >= 0) node_of[static_cast<long>(rs.plane_node[k]) * sections + rs.section[k]] = k;
  auto node = [&](int plane, int j) {
    const auto it = node_of.find(static_cast<long>(plane) * sections + j);
    if (it == node_of.end())
      throw InputError("", "revolved/profile_nodes_2d",
                       fmt::format("plane node {} has no node at section {}", plane, j));
    return it->second;
  };
  std::vector<int> offset{0};
  for (int size : rs.profile_sizes) offset.push_back(offset.back() + size);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(mesh.dofCount(), static_cast<Eigen::Index>(loads.size()));
  for (size_t c = 0; c < loads.size(); ++c) {
    const auto& load = loads[c];
    if (load.surface < 0 || load.surface >= static_cast<int>(rs.profile_sizes.size()) || load.harmonic < 0 ||
        2 * load.harmonic > sections || rs.profile_sizes[load.surface] < 2)
      throw InputError(
          "", "rim load",
          fmt::format("no running surface {} (with 2 nodes or more) or harmonic {}", load.surface, load.harmonic));
    std::vector<int> plane(rs.profile_nodes_2d.begin() + offset[load.surface],
                           rs.profile_nodes_2d.begin() + offset[load.surface + 1]);
    std::vector<double> y, r;
    for (int p : plane) {
      const Eigen::Vector3d& x = mesh.nodes[node(p, 0)];
      y.push_back(x.y());
      r.push_back(std::hypot(x.x(), x.z()));
    }
    const Eigen::MatrixXd pattern = rimPattern(y, r, load.direction);
    for (int j = 0; j < sections; ++j) {
      const double a = j * rs.d_alpha;
      const double weight = load.sine ? std::sin(load.harmonic * a) : std::cos(load.harmonic * a);
      const Eigen::Vector3d e_y(0, 1, 0), e_r(std::sin(a), 0, std::cos(a)), e_t(std::cos(a), 0, -std::sin(a));
      for (size_t i = 0; i < plane.size(); ++i) {
        const int k = node(plane[i], j);
        F.block<3, 1>(3 * k, static_cast<Eigen::Index>(c)) +=
            weight * (pattern(i, 0) * e_y + pattern(i, 1) * e_r + pattern(i, 2) * e_t);
      }
    }
  }
  return F;
}

std::vector<RimHarmonicLoad> staticCorrectionSet(const Mesh& mesh, StaticCorrection correction) {
  std::vector<RimHarmonicLoad> set;
  if (correction == StaticCorrection::None) return set;
  // Per running surface the six loads whose resultants span the wheel's six (docs/fe.md "Static
  // correction"): n = 0 axial (F_y) and tangential (torque M_y); n = 1 radial (F_z, F_x) and axial (the
  // bending moments M_x, M_z).
  using D = RimLoadDirection;
  for (int s = 0; s < static_cast<int>(mesh.revolved.profile_sizes.size()); ++s) {
    set.push_back({s, D::Axial, 0, false});
    set.push_back({s, D::Tangential, 0, false});
    for (bool sine : {false, true})
      for (D d : {D::Radial, D::Axial}) set.push_back({s, d, 1, sine});
  }
  return set;
}

Eigen::MatrixXd rigidBodyModes(const Mesh& mesh) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(mesh.dofCount(), 6);
  for (int k = 0; k < mesh.nodeCount(); ++k) {
    R.block<3, 3>(3 * k, 0).setIdentity();
    R.block<3, 3>(3 * k, 3) = -skew(mesh.nodes[k]);  // u = theta x x
  }
  return R;
}

InterfaceTies interfaceTies(const Mesh& mesh, const std::vector<std::string>& interface_sets) {
  if (interface_sets.empty()) throw InputError("", "--interface", "expected at least one interface node set");
  const int N = mesh.nodeCount();
  std::vector<int> set_of(N, -1);
  InterfaceTies out;
  for (size_t s = 0; s < interface_sets.size(); ++s) {
    const auto& name = interface_sets[s];
    const auto* set = findNodeSet(mesh, name);
    if (!set || set->empty()) {
      std::string known;
      for (const auto& [n, v] : mesh.node_sets) known += (known.empty() ? "" : ", ") + n;
      throw InputError("", "interface set " + name, "no such (non-empty) node set; known: " + known);
    }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k : *set) {
      if (set_of[k] >= 0)
        throw InputError("", "interface set " + name,
                         fmt::format("node {} also belongs to interface set {}", k + 1, interface_sets[set_of[k]]));
      set_of[k] = static_cast<int>(s);
      c += mesh.nodes[k];
    }
    out.points.push_back(c / static_cast<double>(set->size()));
  }
  const int nb = 6 * static_cast<int>(interface_sets.size());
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
    const Eigen::Matrix3d S = -skew(mesh.nodes[k] - out.points[set_of[k]]);
    for (int d = 0; d < 3; ++d) {
      t.emplace_back(3 * k + d, c0 + d, 1.0);
      for (int e = 0; e < 3; ++e)
        if (S(d, e) != 0) t.emplace_back(3 * k + d, c0 + 3 + e, S(d, e));
    }
  }
  out.T = SparseMatrix(mesh.dofCount(), nq);
  out.T.setFromTriplets(t.begin(), t.end());
  return out;
}

CraigBamptonResult craigBampton(const Mesh& mesh, const IsotropicMaterial& material, const AssemblyOptions& assembly,
                                const CraigBamptonOptions& options) {
  return craigBampton(mesh, assemble(mesh, material, assembly), material, assembly.formulation, options);
}

CraigBamptonResult craigBampton(const Mesh& mesh, const SystemMatrices& sys, const IsotropicMaterial& material,
                                HexFormulation formulation, const CraigBamptonOptions& options) {
  if (sys.K.rows() != mesh.dofCount() || sys.M.rows() != mesh.dofCount())
    throw InputError("", "matrices", "stiffness and mass must both be given over the mesh's 3 N DOFs");
  CraigBamptonResult out;
  const InterfaceTies ties = interfaceTies(mesh, options.interface_sets);
  out.interface_points = ties.points;
  const SparseMatrix& T = ties.T;
  const int nb = 6 * static_cast<int>(options.interface_sets.size());
  const int nq = static_cast<int>(T.cols());
  const int ni = (nq - nb) / 3;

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

  // Loads of the static correction, over the mesh DOFs, then over the interior DOFs of q (a load on an
  // interface node goes to its interface point, which the constraint modes carry).
  auto t_step = std::chrono::steady_clock::now();
  Eigen::MatrixXd F;
  if (options.static_correction != StaticCorrection::None)
    F = rimHarmonicLoads(mesh, staticCorrectionSet(mesh, options.static_correction));
  if (options.correction_loads.size() > 0) {
    if (options.correction_loads.rows() != mesh.dofCount())
      throw InputError("", "correction loads", "expected one row per mesh DOF");
    Eigen::MatrixXd G(mesh.dofCount(), F.cols() + options.correction_loads.cols());
    if (F.cols() > 0) G.leftCols(F.cols()) = F;
    G.rightCols(options.correction_loads.cols()) = options.correction_loads;
    F = std::move(G);
  }
  const int nc = static_cast<int>(F.cols());
  out.correction_loads = nc;
  Eigen::MatrixXd rhs(nii, nb + nc);
  rhs.leftCols(nb) = -Kib;
  if (nc > 0) rhs.rightCols(nc) = (SparseMatrix(T.transpose()) * F).topRows(nii);
  out.seconds.correction += secondsSince(t_step);

  // Fixed-interface modes, static modes and the correction's static responses (interfaces held) from
  // one factorization of K_ii (shift 0).
  t_step = std::chrono::steady_clock::now();
  EigenOptions eo;
  eo.modes = std::max(0, options.fixed_interface_modes);  // 0: constraint modes (and correction) only
  eo.fmax = options.fmax;
  eo.shift_hz = 0.0;
  eo.rigid_below_hz = 0.0;
  Eigen::MatrixXd solutions;
  const auto fixed = solveEigenAndSystem(Kii, Mii, eo, &rhs, &solutions);
  out.seconds.static_solutions = fixed.solve_seconds;
  out.seconds.eigen = secondsSince(t_step) - fixed.solve_seconds;
  const int m = static_cast<int>(fixed.modes.cols());
  out.fixed_interface_hz = fixed.frequencies_hz;

  Eigen::MatrixXd Phi0 = Eigen::MatrixXd::Zero(nq, m + nb);
  Phi0.topLeftCorner(nii, m) = fixed.modes;
  Phi0.topRightCorner(nii, nb) = solutions.leftCols(nb);
  Phi0.bottomRightCorner(nb, nb).setIdentity();

  // Static correction: each response M-orthogonalized against the set and the correction vectors kept
  // before it (classical Gram-Schmidt, twice); kept, M-normalized, when what remains is not negligible.
  t_step = std::chrono::steady_clock::now();
  Eigen::MatrixXd C(nq, nc), MC(nq, nc);  // kept vectors and M times them
  int nk = 0;
  if (nc > 0) {
    const Eigen::MatrixXd MPhi0 = Mr * Phi0;
    const Eigen::MatrixXd Mh0 = Phi0.transpose() * MPhi0;
    const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (Mh0 + Mh0.transpose()));
    for (int c = 0; c < nc; ++c) {
      Eigen::VectorXd v = Eigen::VectorXd::Zero(nq);
      v.head(nii) = solutions.col(nb + c);
      Eigen::VectorXd Mv = Mr * v;
      const double norm0 = std::sqrt(std::max(0.0, v.dot(Mv)));
      if (!(norm0 > 0)) continue;  // a load on the interfaces only: nothing inside
      for (int pass = 0; pass < 2; ++pass) {
        v -= Phi0 * llt.solve(MPhi0.transpose() * v) + C.leftCols(nk) * (MC.leftCols(nk).transpose() * v);
        Mv = Mr * v;
      }
      const double norm = std::sqrt(std::max(0.0, v.dot(Mv)));
      if (norm <= options.correction_tolerance * norm0) continue;
      C.col(nk) = v / norm;
      MC.col(nk) = Mv / norm;
      ++nk;
    }
  }
  out.correction_vectors = nk;
  Eigen::MatrixXd Phi(nq, m + nb + nk);
  Phi.leftCols(m + nb) = Phi0;
  Phi.rightCols(nk) = C.leftCols(nk);
  out.seconds.correction += secondsSince(t_step);
  const Eigen::MatrixXd Kh = Phi.transpose() * (Kr * Phi), Mh = Phi.transpose() * (Mr * Phi);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(0.5 * (Kh + Kh.transpose()),
                                                                      0.5 * (Mh + Mh.transpose()));
  if (ges.info() != Eigen::Success)
    throw NumericalError(0.0, "Craig-Bampton", "reduced generalized eigenproblem failed");
  // The basis contains the six rigid-body motions exactly (zero eigenvalues): drop them.
  constexpr int kRigid = 6;
  const int n_el = m + nb + nk - kRigid;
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
    t_step = std::chrono::steady_clock::now();
    out.stress_modes.reserve(n_el);
    for (int i = 0; i < n_el; ++i) out.stress_modes.push_back(nodalStress(mesh, material, formulation, out.H.col(i)));
    out.seconds.stress = secondsSince(t_step);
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
