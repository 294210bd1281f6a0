// Study of the static correction (docs/fe.md "Static correction"), FE level (no engine): the coarse
// wheelset of the engine tests (examples/elastic-wheelset-geometry.json, 15 deg sections) at rest under
// gravity, two 2 t axle boxes on its journals and vertical wheel loads at the taping line (at a section
// or between two, spread by the profile pose's transpose or put at the point by the face's shape
// functions), optionally a 20 kN lateral force on the left flange; the reduced model's static solution
// w = Omega^-2 H^T f against the full FE static solution of the same mesh and loads (lumped mass, free
// body, inertia relief) and against the full model with the reduction's rigid journal ties. Measures: the
// journal drop below the tread (mean radial displacement of the contact section's profile nodes minus the
// journal nodes' mean vertical displacement), the loaded wheel's axial tread shift relative to its journal,
// von Mises at the axle mid-section bottom.
// Load sets (per wheel): R6 = n = 0 axial and tangential, n = 1 radial and axial (cos, sin): the "tread"
// set; R8 = R6 + n = 1 roll; R10 = R8 + n = 1 tangential; R12 = R10 + n = 0 radial and roll; "H<n>" adds
// the radial harmonics 2..n ("A": axial ones too); "+IR" the six inertia-relief loads M r, "+G" gravity,
// "+F" the vertical point load itself (its exact response: the ties' limit). RAILFLEX_STUDY_SETS and
// RAILFLEX_STUDY_TOTALS (mode counts, fixed-interface modes = total - 6 - loads) choose, defaults below;
// RAILFLEX_STUDY_KEEP=k keeps the lowest k modes of each set (as a scenario's max_modes does).
// Asserts only that the tread set at 35 modes gives the axle stress within 3 %.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/CholmodSupport>
#include <Eigen/Dense>

#include "core/fe/assembly.h"
#include "core/fe/craig_bampton.h"
#include "core/fe/model_input.h"
#include "core/fe/wheelset_geometry.h"
#include "test_support.h"

using namespace railflex;
using namespace railflex::fe;

namespace {

struct Case {
  Mesh mesh;
  IsotropicMaterial material;
  SystemMatrices sys;
  Eigen::MatrixXd R, MR, RMR;
  Eigen::VectorXd lumped;
  int mid = -1;                                      // axle mid-section bottom node
  std::map<int, std::vector<std::vector<int>>> rim;  // surface -> section -> node per profile node
  std::vector<int> surfaces;                         // surface index of the left (+y) and right wheel
};

const Case& coarse() {
  static const Case study = [] {
    Case c;
    const auto input = railflex::testing::sourceDir() / "examples" / "elastic-wheelset-geometry.json";
    c.mesh = loadMesh(input, "wheelset");
    c.material = readWheelsetFile(input).material;
    AssemblyOptions o;
    o.mass = MassType::Lumped;
    c.sys = assemble(c.mesh, c.material, o);
    c.lumped = lumpedNodalMasses(c.mesh, c.material.rho);
    c.R = rigidBodyModes(c.mesh);
    c.MR = c.sys.M * c.R;
    c.RMR = c.R.transpose() * c.MR;
    double best = 1e9;
    for (int k = 0; k < c.mesh.nodeCount(); ++k) {
      const double d = (c.mesh.nodes[k] - Eigen::Vector3d(0, 0, -0.085)).norm();
      if (d < best) best = d, c.mid = k;
    }
    const auto& rs = c.mesh.revolved;
    int off = 0;
    for (size_t s = 0; s < rs.profile_sizes.size(); ++s) {
      auto& sec = c.rim[static_cast<int>(s)];
      sec.assign(rs.section_count, std::vector<int>(rs.profile_sizes[s], -1));
      for (int i = 0; i < rs.profile_sizes[s]; ++i)
        for (int k = 0; k < c.mesh.nodeCount(); ++k)
          if (rs.plane_node[k] == rs.profile_nodes_2d[off + i] && rs.section[k] >= 0) sec[rs.section[k]][i] = k;
      off += rs.profile_sizes[s];
    }
    const bool first_left = c.mesh.nodes[c.rim[0][0][0]].y() > 0;
    c.surfaces = first_left ? std::vector<int>{0, 1} : std::vector<int>{1, 0};
    return c;
  }();
  return study;
}

double yOf(const Case& c, int k) {
  return c.mesh.nodes[k].y();
}
double rOf(const Case& c, int k) {
  return std::hypot(c.mesh.nodes[k].x(), c.mesh.nodes[k].z());
}

// A force (axial Fy along +y, "up" = -e_r at the section, i.e. towards the axle from the rail) on wheel
// `side` (0 left, 1 right) at the rim angle a (between sections), distributed either by the pose
// transpose (pose = true) or at the point of the profile at profile-node parameter `s_profile` (index +
// fraction) by the face's bilinear shape functions.
void addRimForce(const Case& c, Eigen::VectorXd& f, int side, double a, double Fy, double Fup, bool pose,
                 double s_profile) {
  const auto& rs = c.mesh.revolved;
  const int surface = c.surfaces[side];
  const auto& sec = c.rim.at(surface);
  const double x = a / rs.d_alpha;
  const int j0 = static_cast<int>(std::floor(x)) % rs.section_count, j1 = (j0 + 1) % rs.section_count;
  const double t = x - std::floor(x);
  const int n = static_cast<int>(sec[0].size());
  for (auto [j, share] : {std::pair{j0, 1 - t}, std::pair{j1, t}}) {
    const double aj = j * rs.d_alpha;
    const Eigen::Vector3d e_y(0, 1, 0), e_r(std::sin(aj), 0, std::cos(aj));
    Eigen::VectorXd fy = Eigen::VectorXd::Zero(n), fr = Eigen::VectorXd::Zero(n);
    if (pose) {
      double yc = 0, rc = 0;
      for (int i = 0; i < n; ++i) yc += yOf(c, sec[j][i]) / n, rc += rOf(c, sec[j][i]) / n;
      // Point of application: profile parameter s_profile.
      const int i0 = static_cast<int>(std::floor(s_profile));
      const double u = s_profile - i0;
      const int i1 = std::min(i0 + 1, n - 1);
      const double py = (1 - u) * yOf(c, sec[j][i0]) + u * yOf(c, sec[j][i1]);
      const double pr = (1 - u) * rOf(c, sec[j][i0]) + u * rOf(c, sec[j][i1]);
      Eigen::MatrixXd D = Eigen::MatrixXd::Zero(2 * n, 3);
      for (int i = 0; i < n; ++i) {
        D.row(2 * i) << 1, 0, -(rOf(c, sec[j][i]) - rc);
        D.row(2 * i + 1) << 0, 1, yOf(c, sec[j][i]) - yc;
      }
      // Generalized force: (F_y, F_r, moment conjugate to dphi) of the force at (py, pr), F_r = -Fup.
      const double Fr = -Fup;
      const Eigen::Vector3d g(Fy, Fr, -(pr - rc) * Fy + (py - yc) * Fr);
      const Eigen::VectorXd nodal = D * (D.transpose() * D).ldlt().solve(g);
      for (int i = 0; i < n; ++i) fy[i] = nodal[2 * i], fr[i] = nodal[2 * i + 1];
    } else {
      const int i0 = static_cast<int>(std::floor(s_profile));
      const double u = s_profile - i0;
      fy[i0] += (1 - u) * Fy, fr[i0] -= (1 - u) * Fup;
      if (u > 0) fy[i0 + 1] += u * Fy, fr[i0 + 1] -= u * Fup;
    }
    for (int i = 0; i < n; ++i) f.segment<3>(3 * sec[j][i]) += share * (fy[i] * e_y + fr[i] * e_r);
  }
}

struct Measures {
  double drop[2] = {0, 0};  // journal drop below the tread at the contact, per side
  double lateral = 0;       // loaded (left) wheel's tread axial shift relative to the left journal
  double vm = 0;            // von Mises at the axle mid-section bottom
};

Measures measure(const Case& c, const Eigen::VectorXd& u, double a) {
  Measures out;
  const auto& rs = c.mesh.revolved;
  const double x = a / rs.d_alpha;
  const int j0 = static_cast<int>(std::floor(x)) % rs.section_count, j1 = (j0 + 1) % rs.section_count;
  const double t = x - std::floor(x);
  for (int side = 0; side < 2; ++side) {
    const auto& sec = c.rim.at(c.surfaces[side]);
    double dz = 0, dy = 0;
    for (auto [j, share] : {std::pair{j0, 1 - t}, std::pair{j1, t}}) {
      const double aj = j * rs.d_alpha;
      const Eigen::Vector3d e_r(std::sin(aj), 0, std::cos(aj));
      for (int k : sec[j])
        dz -= share * u.segment<3>(3 * k).dot(e_r) / sec[j].size(), dy += share * u[3 * k + 1] / sec[j].size();
    }
    const auto& set = *findNodeSet(c.mesh, side == 0 ? "journal_left" : "journal_right");
    double uz = 0, uy = 0;
    for (int k : set) uz += u[3 * k + 2] / set.size(), uy += u[3 * k + 1] / set.size();
    out.drop[side] = dz - uz;
    if (side == 0) out.lateral = dy - uy;
  }
  out.vm = vonMises(nodalStress(c.mesh, c.material, HexFormulation::Incompatible, u).row(c.mid));
  return out;
}

Eigen::VectorXd balanced(const Case& c, const Eigen::VectorXd& f) {
  return f - c.MR * c.RMR.ldlt().solve(c.R.transpose() * f);
}

Eigen::VectorXd fullStatic(const Case& c, const Eigen::VectorXd& f_bal) {
  static const auto llt = [&] {
    auto p = std::make_unique<Eigen::CholmodSupernodalLLT<SparseMatrix>>();
    p->compute(SparseMatrix(c.sys.K + std::pow(2 * std::numbers::pi, 2) * c.sys.M));
    return p;
  }();
  Eigen::VectorXd u = llt->solve(f_bal);
  u -= c.R * c.RMR.ldlt().solve(c.MR.transpose() * u);
  return u;
}

// The full model with the same rigid journal ties as the reduction (u = T q).
Eigen::VectorXd tiedStatic(const Case& c, const Eigen::VectorXd& f_bal) {
  static const auto tied = [&] {
    struct Tied {
      SparseMatrix T;
      std::unique_ptr<Eigen::CholmodSupernodalLLT<SparseMatrix>> llt;
    } t;
    const int N = c.mesh.nodeCount();
    std::vector<int> set_of(N, -1);
    std::vector<Eigen::Vector3d> centre;
    int s = 0;
    for (const char* name : {"journal_left", "journal_right"}) {
      const auto& nodes = *findNodeSet(c.mesh, name);
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (int k : nodes) set_of[k] = s, x += c.mesh.nodes[k] / nodes.size();
      centre.push_back(x);
      ++s;
    }
    std::vector<int> interior(N, -1);
    int ni = 0;
    for (int k = 0; k < N; ++k)
      if (set_of[k] < 0) interior[k] = ni++;
    std::vector<Eigen::Triplet<double>> tr;
    for (int k = 0; k < N; ++k) {
      if (set_of[k] < 0) {
        for (int d = 0; d < 3; ++d) tr.emplace_back(3 * k + d, 3 * interior[k] + d, 1.0);
        continue;
      }
      const int c0 = 3 * ni + 6 * set_of[k];
      const Eigen::Vector3d r = c.mesh.nodes[k] - centre[set_of[k]];
      Eigen::Matrix3d S;
      S << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;  // -skew(r)
      for (int d = 0; d < 3; ++d) {
        tr.emplace_back(3 * k + d, c0 + d, 1.0);
        for (int e = 0; e < 3; ++e)
          if (S(d, e) != 0) tr.emplace_back(3 * k + d, c0 + 3 + e, S(d, e));
      }
    }
    t.T = SparseMatrix(3 * N, 3 * ni + 12);
    t.T.setFromTriplets(tr.begin(), tr.end());
    const SparseMatrix Tt = t.T.transpose();
    const SparseMatrix A = Tt * SparseMatrix(c.sys.K + std::pow(2 * std::numbers::pi, 2) * c.sys.M) * t.T;
    t.llt = std::make_unique<Eigen::CholmodSupernodalLLT<SparseMatrix>>();
    t.llt->compute(A);
    return t;
  }();
  Eigen::VectorXd u = tied.T * tied.llt->solve(SparseMatrix(tied.T.transpose()) * f_bal);
  u -= c.R * c.RMR.ldlt().solve(c.MR.transpose() * u);
  return u;
}

Eigen::VectorXd modalStatic(const CraigBamptonResult& cb, const Eigen::VectorXd& f_bal) {
  const Eigen::VectorXd w =
      (cb.H.transpose() * f_bal).cwiseQuotient((2 * std::numbers::pi * cb.frequencies_hz).array().square().matrix());
  return cb.H * w;
}

// Gravity, two 2 t axle boxes on the journals, the wheel loads (and a flange force on the left wheel).
Eigen::VectorXd loads(const Case& c, double a, bool pose, double flange) {
  const double g = 9.81, box = 2000;
  const int n = c.mesh.nodeCount();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
  double total = 0;
  for (int k = 0; k < n; ++k) f[3 * k + 2] -= c.lumped[k] * g, total += c.lumped[k];
  for (const char* name : {"journal_left", "journal_right"}) {
    const auto& set = *findNodeSet(c.mesh, name);
    double m = 0;
    for (int k : set) m += c.lumped[k];
    for (int k : set) f[3 * k + 2] -= box * g * c.lumped[k] / m;
  }
  const double wheel = 0.5 * (total + 2 * box) * g;
  // Taping line: the profile node at profile y = 0 (index 4 of the coarse profile).
  for (int side = 0; side < 2; ++side) addRimForce(c, f, side, a, 0, wheel, pose, 4.0);
  // Flange: the rail pushes the left flange towards the track centre (-y), at the flank between
  // profile nodes 7 (40 mm, 8 mm) and 8 (50 mm, 22 mm), a quarter of the way up.
  if (flange != 0) addRimForce(c, f, 0, a, -flange, 0, pose, 7.25);
  return f;
}

std::vector<RimHarmonicLoad> set(std::string name, const Case& c) {
  using D = RimLoadDirection;
  std::vector<RimHarmonicLoad> s;
  name = name.substr(0, name.find('+'));
  const auto hpos = name.find('H');  // "...H<n>": radial and roll harmonics 2..n as well
  const int hmax = hpos == std::string::npos ? 1 : std::stoi(name.substr(hpos + 1));
  const bool with_axial = name.find('A') != std::string::npos;  // and axial ones
  if (hpos != std::string::npos) name = name.substr(0, name.find_first_of("HA"));
  for (int surface = 0; surface < 2; ++surface) {
    auto add = [&](D d, int h, bool sine) { s.push_back({surface, d, h, sine}); };
    for (int n = 2; n <= hmax; ++n)
      for (bool sine : {false, true}) {
        if (2 * n == c.mesh.revolved.section_count && sine) continue;
        add(D::Radial, n, sine);
        if (with_axial) add(D::Axial, n, sine);
      }
    if (name == "none" || name.empty()) continue;
    add(D::Axial, 0, false);
    add(D::Tangential, 0, false);
    for (bool sine : {false, true}) add(D::Radial, 1, sine), add(D::Axial, 1, sine);
    if (name == "R6") continue;
    for (bool sine : {false, true}) add(D::Roll, 1, sine);
    if (name == "R8") continue;
    for (bool sine : {false, true}) add(D::Tangential, 1, sine);
    if (name == "R10") continue;
    add(D::Radial, 0, false);
    add(D::Roll, 0, false);
  }
  return s;
}

}  // namespace

TEST(FeStaticCorrectionStudy, CoarseWheelsetStaticLoads) {
  const auto& c = coarse();
  std::printf("coarse wheelset: %d nodes, %d DOFs, profile nodes %d + %d\n", c.mesh.nodeCount(), c.mesh.dofCount(),
              c.mesh.revolved.profile_sizes[0], c.mesh.revolved.profile_sizes[1]);
  const double d_alpha = c.mesh.revolved.d_alpha;
  struct LoadCase {
    const char* name;
    double a;
    bool pose;
    double flange;
  };
  const std::vector<LoadCase> cases = {
      {"vertical, pose, on section", std::numbers::pi, true, 0},
      {"vertical, pose, mid-section", std::numbers::pi + 0.5 * d_alpha, true, 0},
      {"vertical, point, mid-section", std::numbers::pi + 0.5 * d_alpha, false, 0},
      {"flange 20 kN, point, mid-section", std::numbers::pi + 0.5 * d_alpha, false, 20e3},
      {"flange 20 kN, pose, mid-section", std::numbers::pi + 0.5 * d_alpha, true, 20e3},
  };
  std::vector<Eigen::VectorXd> f_bal, u_full;
  std::vector<Measures> ref;
  for (const auto& lc : cases) {
    f_bal.push_back(balanced(c, loads(c, lc.a, lc.pose, lc.flange)));
    u_full.push_back(fullStatic(c, f_bal.back()));
    ref.push_back(measure(c, u_full.back(), lc.a));
    std::printf("full FE, %s: drop %.4e / %.4e m, lateral %.4e m, von Mises %.3f MPa\n", lc.name, ref.back().drop[0],
                ref.back().drop[1], ref.back().lateral, ref.back().vm / 1e6);
    const auto tm = measure(c, tiedStatic(c, f_bal.back()), lc.a);
    std::printf(
        "   tied journals:                     drop %+6.2f / %+6.2f %%, lateral %+6.2f %%, von Mises %+6.2f %%\n",
        100 * (tm.drop[0] / ref.back().drop[0] - 1), 100 * (tm.drop[1] / ref.back().drop[1] - 1),
        100 * (tm.lateral / ref.back().lateral - 1), 100 * (tm.vm / ref.back().vm - 1));
  }
  const char* env = std::getenv("RAILFLEX_STUDY_SETS");
  std::vector<std::string> sets = {"none", "R6", "R8", "R10", "R12"};
  if (env) {
    sets.clear();
    std::string s = env;
    for (size_t p = 0; p < s.size();) {
      const size_t q = s.find(',', p);
      sets.push_back(s.substr(p, q == std::string::npos ? q : q - p));
      p = q == std::string::npos ? s.size() : q + 1;
    }
  }
  for (const auto& name : sets) {
    std::vector<int> totals = {18, 35};
    if (const char* t = std::getenv("RAILFLEX_STUDY_TOTALS")) {
      totals.clear();
      for (std::string x = t; !x.empty();) {
        totals.push_back(std::stoi(x));
        x = x.find(',') == std::string::npos ? "" : x.substr(x.find(',') + 1);
      }
    }
    for (int total : totals) {
      const auto loads_set = set(name, c);
      CraigBamptonOptions o;
      o.interface_sets = {"journal_left", "journal_right"};
      o.compute_stress = false;
      std::vector<Eigen::VectorXd> cols;
      if (!loads_set.empty()) {
        const Eigen::MatrixXd F = rimHarmonicLoads(c.mesh, loads_set);
        for (int i = 0; i < F.cols(); ++i) cols.push_back(F.col(i));
      }
      if (name.find("+IR") != std::string::npos)  // inertia relief: rigid accelerations' loads M r
        for (int i = 0; i < 6; ++i) cols.push_back(c.MR.col(i));
      if (name.find("+G") != std::string::npos) cols.push_back(c.MR.col(2));  // gravity
      if (name.find("+F") != std::string::npos) {                             // the vertical case's exact tread loads
        Eigen::VectorXd f = Eigen::VectorXd::Zero(c.mesh.dofCount());
        for (int side = 0; side < 2; ++side)
          addRimForce(c, f, side, std::numbers::pi + 0.5 * d_alpha, 0, 1, false, 4.0);
        cols.push_back(f);
      }
      if (!cols.empty()) {
        o.correction_loads.resize(c.mesh.dofCount(), static_cast<Eigen::Index>(cols.size()));
        for (size_t i = 0; i < cols.size(); ++i) o.correction_loads.col(static_cast<Eigen::Index>(i)) = cols[i];
      }
      const int m = total - 6 - static_cast<int>(cols.size());
      if (m < 0) continue;
      o.fixed_interface_modes = m;
      const auto t0 = std::chrono::steady_clock::now();
      auto cb = craigBampton(c.mesh, c.sys, c.material, HexFormulation::Incompatible, o);
      if (const char* keep = std::getenv("RAILFLEX_STUDY_KEEP")) {  // keep the lowest modes only
        const int k = std::min<int>(std::atoi(keep), static_cast<int>(cb.H.cols()));
        cb.H = cb.H.leftCols(k).eval();
        cb.frequencies_hz = cb.frequencies_hz.head(k).eval();
      }
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf(
          "set %s, %d fixed-interface + %d/%d correction -> %d modes (%.0f-%.0f Hz), |HtMH-I| %.1e, rigid %.1e, "
          "%.2f s (eigen %.2f, static %.3f, correction %.3f)\n",
          name.c_str(), m, cb.correction_vectors, cb.correction_loads, static_cast<int>(cb.H.cols()),
          cb.frequencies_hz.minCoeff(), cb.frequencies_hz.maxCoeff(), cb.orthonormality_error, cb.rigid_coupling, sec,
          cb.seconds.eigen, cb.seconds.static_solutions, cb.seconds.correction);
      std::string hz;
      for (int i = 0; i < cb.frequencies_hz.size(); ++i) hz += fmt::format(" {:.0f}", cb.frequencies_hz[i]);
      std::printf("   Hz:%s\n", hz.c_str());
      for (size_t i = 0; i < cases.size(); ++i) {
        const auto mm = measure(c, modalStatic(cb, f_bal[i]), cases[i].a);
        std::printf("   %-34s drop %+6.2f / %+6.2f %%, lateral %+6.2f %%, von Mises %+6.2f %%\n", cases[i].name,
                    100 * (mm.drop[0] / ref[i].drop[0] - 1), 100 * (mm.drop[1] / ref[i].drop[1] - 1),
                    100 * (mm.lateral / ref[i].lateral - 1), 100 * (mm.vm / ref[i].vm - 1));
        if (name == "R6" && total == 35 && !std::getenv("RAILFLEX_STUDY_KEEP")) {
          EXPECT_NEAR(mm.vm / ref[i].vm, 1.0, 0.03) << cases[i].name;
        }
      }
    }
  }
}
