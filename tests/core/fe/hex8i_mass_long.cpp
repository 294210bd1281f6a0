// Study (not in the default run): where RailFlex's hex8i and CalculiX's C3D8I frequencies part. Three
// RailFlex models of the same mesh against ccx: consistent mass of the trilinear field only, the
// condensed incompatible-mode mass (the default), and the incompatible modes kept as global DOFs with
// their own mass (the model CalculiX solves, Guido Dhondt, CalculiX CrunchiX manual 2.20, C3D8I).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <numbers>

#include "ccx_runner.h"
#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/import/calculix.h"
#include "core/fe/import/import_model.h"
#include "core/fe/mesh_export.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"

namespace railflex::fe {
namespace {

constexpr int kModes = 16;

// K and M with the 9 incompatible amplitudes of every hex as extra DOFs after the nodal ones.
SystemMatrices assembleWithBubbleDofs(const Mesh& mesh, const IsotropicMaterial& mat) {
  std::vector<Eigen::Triplet<double>> tk, tm;
  int next = mesh.dofCount();
  ElementMatrix Ke, Me;
  for (const auto& el : mesh.elements) {
    const auto X = elementCoords(mesh, el);
    const int n = nodeCount(el.type);
    std::vector<int> dof;
    for (int a = 0; a < 3 * n; ++a) dof.push_back(3 * el.nodes[a / 3] + a % 3);
    Eigen::MatrixXd K, M;
    if (el.type == ElementType::Hex8) {
      const auto b = hex8iBlocks(X, mat);
      K.resize(33, 33);
      M.resize(33, 33);
      K << b.Kuu, b.Kua, b.Kua.transpose(), b.Kaa;
      M << b.Muu, b.Mua, b.Mua.transpose(), b.Maa;
      for (int i = 0; i < 9; ++i) dof.push_back(next++);
    } else {
      elementStiffness(el.type, X, mat, HexFormulation::Incompatible, Ke);
      elementMass(el.type, X, mat.rho, MassType::Consistent, Me);
      K = Ke;
      M = Me;
    }
    for (size_t a = 0; a < dof.size(); ++a)
      for (size_t c = 0; c < dof.size(); ++c) {
        tk.emplace_back(dof[a], dof[c], K(a, c));
        tm.emplace_back(dof[a], dof[c], M(a, c));
      }
  }
  SystemMatrices s;
  s.K.resize(next, next);
  s.M.resize(next, next);
  s.K.setFromTriplets(tk.begin(), tk.end());
  s.M.setFromTriplets(tm.begin(), tm.end());
  return s;
}

Eigen::VectorXd solve(const SystemMatrices& sys, const Mesh& mesh, const std::string& clamp) {
  std::vector<bool> fixed(sys.K.rows(), false);
  if (!clamp.empty())
    for (int k : mesh.node_sets.at(clamp))
      for (int d = 0; d < 3; ++d) fixed[3 * k + d] = true;
  EigenOptions eo;
  eo.modes = kModes + 4;
  return solveEigenConstrained(sys, fixed, eo).frequencies_hz;
}

void study(const Mesh& mesh, const std::string& clamp, const std::string& name) {
  if (!test::ccxAvailable()) GTEST_SKIP() << "ccx not installed";
  const IsotropicMaterial mat{2.1e11, 0.3, 7850};
  const auto dir = test::freshTempDir("ccx_hex8i_study");
  InpOptions o;
  o.formulation = HexFormulation::Incompatible;
  o.material = mat;
  o.frequency_modes = kModes;
  o.clamp_set = clamp;
  writeInp(dir / "s.inp", mesh, o);
  ASSERT_EQ(test::runCcx(dir, "s"), 0);
  const auto ccx = io::readCalculixDatFrequencies(dir / "s.dat");
  std::filesystem::remove_all(dir);
  ElementOptions omitted{HexFormulation::Incompatible, MassType::Consistent, IncompatibleModeMass::Omitted};
  const auto f_old = solve(assemble(mesh, mat, omitted), mesh, clamp);
  const auto f_new = solve(assemble(mesh, mat, {}), mesh, clamp);
  const auto f_dof = solve(assembleWithBubbleDofs(mesh, mat), mesh, clamp);
  std::printf("%s %s: mode, ccx [Hz], rel. diff %% of: trilinear mass, condensed mass, bubble DOFs\n", name.c_str(),
              clamp.empty() ? "free" : "clamped");
  double w[3] = {0, 0, 0};
  for (int i = clamp.empty() ? 6 : 0; i < kModes; ++i) {
    const double d[3] = {100 * (f_old[i] / ccx[i] - 1), 100 * (f_new[i] / ccx[i] - 1), 100 * (f_dof[i] / ccx[i] - 1)};
    for (int k = 0; k < 3; ++k) w[k] = std::max(w[k], std::abs(d[k]));
    std::printf("  %2d %10.2f %+8.3f %+8.3f %+8.3f\n", i + 1, ccx[i], d[0], d[1], d[2]);
  }
  std::printf("  worst %+8.3f %+8.3f %+8.3f\n", w[0], w[1], w[2]);
}

// Convergence of the condensation gap (condensed mass against CalculiX) with the mesh.
TEST(FeHex8iMassStudy, GapShrinksWithTheMesh) {
  struct Case {
    int axial, radial;
    double deg;
  };
  for (const Case c : {Case{16, 3, 15}, Case{24, 3, 15}, Case{32, 4, 15}, Case{40, 4, 15}, Case{40, 4, 10}})
    for (const std::string clamp : {"", "end0"}) {
      const auto t0 = std::chrono::steady_clock::now();
      study(revolve(rectanglePlaneMesh(0, 1.0, 0, 0.05, c.axial, c.radial),
                    RevolveOptions{c.deg * std::numbers::pi / 180}),
            clamp, fmt::format("L 1.0 R 0.05 {}x{} {}deg", c.axial, c.radial, c.deg));
      std::printf("  (%.1f s)\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
}

Mesh calculixShaft() {
  return revolve(rectanglePlaneMesh(0, 0.8, 0, 0.06, 16, 3), RevolveOptions{15.0 * std::numbers::pi / 180});
}
Mesh timoshenkoShaft() {
  return revolve(rectanglePlaneMesh(0, 1.0, 0, 0.05, 40, 4), RevolveOptions{10.0 * std::numbers::pi / 180});
}

TEST(FeHex8iMassStudy, CalculixShaft) {
  study(calculixShaft(), "", "16x3 15deg");
  study(calculixShaft(), "end0", "16x3 15deg");
}
TEST(FeHex8iMassStudy, TimoshenkoShaft) {
  study(timoshenkoShaft(), "", "40x4 10deg");
  study(timoshenkoShaft(), "end0", "40x4 10deg");
}

}  // namespace
}  // namespace railflex::fe

namespace railflex::fe {
namespace {

// Which integration the C3D6 mass of ccx uses: the mass matrix ccx writes (SOLVER=MATRIXSTORAGE, C3D8 +
// C3D6 shaft) against RailFlex's exact wedge mass, and against the same mass with CalculiX's one-point
// triangle rule (e_c3d.f, mint3d = 2), built from ours for these right prisms (constant Jacobian): the
// triangle factor (1 + delta_ij) / 12 replaced by 1 / 9.
TEST(FeHex8iMassStudy, CalculixWedgeMassIsOnePointInTheTriangle) {
  if (!test::ccxAvailable()) GTEST_SKIP() << "ccx not installed";
  const auto mesh = revolve(rectanglePlaneMesh(0, 1.0, 0, 0.05, 20, 3), RevolveOptions{15.0 * std::numbers::pi / 180});
  const auto dir = test::freshTempDir("ccx_wedge_mass");
  InpOptions o;
  o.formulation = HexFormulation::Standard;
  o.with_material = true;
  o.material = {2.1e11, 0.3, 7850};
  { std::ofstream(dir / "m.inp") << inpText(mesh, o) + "*STEP\n*FREQUENCY, SOLVER=MATRIXSTORAGE\n*END STEP\n"; }
  ASSERT_EQ(test::runCcx(dir, "m"), 0);
  io::ImportRequest req;
  req.mesh = dir / "m.inp";
  req.stiffness = dir / "m.sti";
  req.mass = dir / "m.mas";
  const auto m = io::importModel(req);
  std::filesystem::remove_all(dir);
  ElementOptions eo{HexFormulation::Standard, MassType::Consistent, IncompatibleModeMass::Omitted};
  const auto own = assemble(mesh, o.material, eo);
  std::vector<Eigen::Triplet<double>> t;
  ElementMatrix Me;
  for (const auto& el : mesh.elements) {
    elementMass(el.type, elementCoords(mesh, el), o.material.rho, MassType::Consistent, Me);
    const int n = nodeCount(el.type);
    for (int a = 0; a < 3 * n; ++a)
      for (int b = 0; b < 3 * n; ++b) {
        double v = Me(a, b);
        if (el.type == ElementType::Wedge6) {
          const int i = (a / 3) % 3, j = (b / 3) % 3;
          v *= (1.0 / 9) / ((i == j ? 2.0 : 1.0) / 12);
        }
        t.emplace_back(3 * el.nodes[a / 3] + a % 3, 3 * el.nodes[b / 3] + b % 3, v);
      }
  }
  SparseMatrix one_point(mesh.dofCount(), mesh.dofCount());
  one_point.setFromTriplets(t.begin(), t.end());
  const double exact = (Eigen::MatrixXd(m.M) - Eigen::MatrixXd(own.M)).norm() / own.M.norm();
  const double onept = (Eigen::MatrixXd(m.M) - Eigen::MatrixXd(one_point)).norm() / own.M.norm();
  std::printf(
      "ccx .mas vs RailFlex mass, relative Frobenius difference: exact wedge mass %.3g, one-point "
      "triangle rule %.3g\n",
      exact, onept);
  EXPECT_LT(onept, 1e-5);
}

}  // namespace
}  // namespace railflex::fe

namespace railflex::fe {
namespace {

// Assembly time of a wheelset-size mesh (40 x 8 cells revolved in 2 deg steps: 59,081 nodes) with the
// three hex8i mass variants; printed, not asserted.
TEST(FeHex8iMassStudy, AssemblyTime) {
  const auto mesh = revolve(rectanglePlaneMesh(0, 1.0, 0, 0.1, 40, 8), RevolveOptions{2.0 * std::numbers::pi / 180});
  const IsotropicMaterial mat{2.1e11, 0.3, 7850};
  for (const auto& [name, o] :
       {std::pair{"lumped",
                  ElementOptions{HexFormulation::Incompatible, MassType::Lumped, IncompatibleModeMass::Condensed}},
        std::pair{"consistent, trilinear",
                  ElementOptions{HexFormulation::Incompatible, MassType::Consistent, IncompatibleModeMass::Omitted}},
        std::pair{"consistent, condensed", ElementOptions{}}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto s = assemble(mesh, mat, o);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("assembly of %d nodes / %d elements, %s mass: %.2f s (nnz K %ld)\n", mesh.nodeCount(),
                mesh.elementCount(), name, sec, static_cast<long>(s.K.nonZeros()));
  }
}

}  // namespace
}  // namespace railflex::fe
