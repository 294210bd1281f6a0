// Cross-check against CalculiX 2.20 (a real, independent FE code): the same revolved shaft mesh is
// written as an .inp deck, solved by `ccx` (*FREQUENCY), and its .dat frequencies and .frd mode shapes
// are read back by the CalculiX importer. C3D8 must agree with RailFlex's hex8 (both with C3D6 wedges
// on the axis and consistent mass) within 0.5 % (the criterion), and each CalculiX mode must lie
// in the span of the RailFlex modes of the same frequency. C3D8I against hex8i likewise, on the finer
// shaft mesh of shaft_validation.cpp: CalculiX keeps the 9 incompatible-mode amplitudes of each C3D8I as
// DOFs with mass (shape8humass.f), RailFlex condenses them with their kinetic energy at element level
// (docs/fe.md, "hex8i mass"); the element stiffness is also compared entry by entry.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <numbers>
#include <sstream>

#include "ccx_runner.h"
#include "core/fe/assembly.h"
#include "core/fe/box_mesh.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/import/calculix.h"
#include "core/fe/mesh_export.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"

namespace railflex::fe {
namespace {

constexpr int kModes = 16;
constexpr double kTolerance = 0.005;  // the criterion

void crossCheck(const Mesh& mesh, HexFormulation formulation, const std::string& clamp) {
  if (!test::ccxAvailable()) GTEST_SKIP() << "ccx (calculix-ccx) not installed";
  const IsotropicMaterial mat{2.1e11, 0.3, 7850};
  const auto dir = test::freshTempDir("ccx_shaft");
  InpOptions o;
  o.formulation = formulation;
  o.material = mat;
  o.frequency_modes = kModes;
  o.clamp_set = clamp;
  writeInp(dir / "shaft.inp", mesh, o);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(test::runCcx(dir, "shaft"), 0) << "ccx failed, see " << (dir / "shaft.log");
  const double ccx_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto ccx_f = io::readCalculixDatFrequencies(dir / "shaft.dat");
  const auto imported = io::readCalculixInp(dir / "shaft.inp");
  ASSERT_EQ(imported.nodeCount(), mesh.nodeCount());
  ASSERT_EQ(imported.elementCount(), mesh.elementCount());
  const auto frd = io::readCalculixFrd(dir / "shaft.frd", imported);
  ASSERT_EQ(static_cast<int>(ccx_f.size()), kModes);
  ASSERT_EQ(frd.modes.cols(), kModes);

  const auto sys = assemble(mesh, mat, {formulation, MassType::Consistent});
  std::vector<bool> fixed(mesh.dofCount(), false);
  if (!clamp.empty())
    for (int k : mesh.node_sets.at(clamp))
      for (int d = 0; d < 3; ++d) fixed[3 * k + d] = true;
  EigenOptions eo;
  eo.modes = kModes + 4;
  const auto ours = solveEigenConstrained(sys, fixed, eo);
  const int rigid = clamp.empty() ? 6 : 0;
  EXPECT_EQ(ours.rigid_modes, rigid);
  double worst = 0;
  for (int i = rigid; i < kModes; ++i) {
    const double rel = ours.frequencies_hz[i] / ccx_f[i] - 1;
    worst = std::max(worst, std::abs(rel));
    EXPECT_NEAR(rel, 0.0, kTolerance) << "mode " << i + 1 << ": RailFlex " << ours.frequencies_hz[i] << " Hz, ccx "
                                      << ccx_f[i] << " Hz";
    // The CalculiX mode shape lies in the span of our modes within kTolerance of its frequency.
    const Eigen::VectorXd phi = frd.modes.col(i);
    const double norm2 = phi.dot(sys.M * phi);
    double captured = 0;
    for (int j = 0; j < ours.modes.cols(); ++j)
      if (std::abs(ours.frequencies_hz[j] / ccx_f[i] - 1) < kTolerance)
        captured += std::pow(ours.modes.col(j).dot(sys.M * phi), 2);
    EXPECT_NEAR(captured / norm2, 1.0, 1e-3) << "mode " << i + 1;
  }
  std::printf("%s %s: largest frequency difference to CalculiX %.4f %% over modes %d-%d (%.1f-%.1f Hz), ccx %.1f s\n",
              formulation == HexFormulation::Incompatible ? "hex8i/C3D8I" : "hex8/C3D8",
              clamp.empty() ? "free" : "clamped", 100 * worst, rigid + 1, kModes, ccx_f[rigid], ccx_f[kModes - 1],
              ccx_s);
  std::filesystem::remove_all(dir);
}

Mesh shaftMesh() {
  return revolve(rectanglePlaneMesh(0, 0.8, 0, 0.06, 16, 3), RevolveOptions{15.0 * std::numbers::pi / 180});
}

TEST(FeCalculixValidation, Hex8MatchesC3D8FreeFree) {
  crossCheck(shaftMesh(), HexFormulation::Standard, "");
}
TEST(FeCalculixValidation, Hex8MatchesC3D8Clamped) {
  crossCheck(shaftMesh(), HexFormulation::Standard, "end0");
}

// The Timoshenko shaft of shaft_validation.cpp (40 x 4 plane cells), revolved in 15 deg steps to halve
// the run time (the gap is the same as at 10 deg within 0.01 %, hex8i_mass_long.cpp). Measured: free
// 0.22 %, clamped 0.37 % over 16 modes (with the trilinear-only mass of before: 0.85 % / 1.22 %). The part left
// is the incompatible modes' own dynamics, which CalculiX's extra DOFs keep and a condensation cannot;
// on the coarser 16 x 3, 15 deg mesh above it reaches 1.4 % (bending) and 2.2 % (4th torsion mode),
// see hex8i_mass_long.cpp and docs/fe.md.
Mesh timoshenkoShaftMesh() {
  return revolve(rectanglePlaneMesh(0, 1.0, 0, 0.05, 40, 4), RevolveOptions{15.0 * std::numbers::pi / 180});
}
TEST(FeCalculixValidation, Hex8iMatchesC3D8IFreeFree) {
  crossCheck(timoshenkoShaftMesh(), HexFormulation::Incompatible, "");
}
TEST(FeCalculixValidation, Hex8iMatchesC3D8IClamped) {
  crossCheck(timoshenkoShaftMesh(), HexFormulation::Incompatible, "end0");
}

// The condensed C3D8I element stiffness of CalculiX, extracted column by column (24 static steps, each
// with one unit nodal displacement, the reactions are one column), against RailFlex's hex8i.
Eigen::MatrixXd ccxElementStiffness(const ElementCoords& X, const IsotropicMaterial& mat) {
  const auto dir = test::freshTempDir("ccx_element");
  std::string deck = "*NODE, NSET=NALL\n";
  for (int a = 0; a < 8; ++a) deck += fmt::format("{}, {:.12g}, {:.12g}, {:.12g}\n", a + 1, X(a, 0), X(a, 1), X(a, 2));
  deck += "*ELEMENT, TYPE=C3D8I, ELSET=EALL\n1, 1, 2, 3, 4, 5, 6, 7, 8\n";
  deck += fmt::format("*MATERIAL, NAME=M\n*ELASTIC\n{}, {}\n*SOLID SECTION, ELSET=EALL, MATERIAL=M\n", mat.E, mat.nu);
  for (int j = 0; j < 24; ++j) {
    deck += "*STEP\n*STATIC\n*BOUNDARY, OP=NEW\n";
    for (int i = 0; i < 24; ++i)
      deck += fmt::format("{}, {}, {}, {}\n", i / 3 + 1, i % 3 + 1, i % 3 + 1, i == j ? 1 : 0);
    deck += "*NODE PRINT, NSET=NALL\nRF\n*END STEP\n";
  }
  { std::ofstream(dir / "element.inp") << deck; }
  EXPECT_EQ(test::runCcx(dir, "element", 1), 0);
  std::ifstream dat(dir / "element.dat");
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(24, 24);
  std::string line;
  int column = -1;
  while (std::getline(dat, line)) {
    if (line.find("forces (fx,fy,fz)") != std::string::npos) {
      ++column;
      continue;
    }
    std::istringstream in(line);
    int node = 0;
    double f[3];
    if (column >= 0 && column < 24 && (in >> node >> f[0] >> f[1] >> f[2]) && node >= 1 && node <= 8)
      for (int d = 0; d < 3; ++d) K(3 * (node - 1) + d, column) = f[d];
  }
  EXPECT_EQ(column, 23);
  std::filesystem::remove_all(dir);
  return K;
}

TEST(FeCalculixValidation, Hex8iElementStiffnessEqualsC3D8I) {
  if (!test::ccxAvailable()) GTEST_SKIP() << "ccx (calculix-ccx) not installed";
  ElementCoords X(8, 3);
  // A rectangular brick 4 x 1 x 1 (aspect ratio as in the wheelset's axial direction).
  const double s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  for (int a = 0; a < 8; ++a)
    for (int d = 0; d < 3; ++d) X(a, d) = s[a][d] * (d == 0 ? 2.0 : 0.5);
  const IsotropicMaterial mat{1000.0, 0.3, 1};
  const auto C = ccxElementStiffness(X, mat);
  ElementMatrix K;
  elementStiffness(ElementType::Hex8, X, mat, HexFormulation::Incompatible, K);
  // ccx prints 7 significant digits.
  EXPECT_LT((Eigen::MatrixXd(K) - C).cwiseAbs().maxCoeff(), 1e-5 * K.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace railflex::fe
