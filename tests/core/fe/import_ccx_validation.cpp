// The CalculiX matrix importer on CalculiX's real output for a mesh it has not seen before: a revolved
// shaft (hex8 + C3D6 wedges on the axis, L = 1 m, D = 0.1 m, 20 x 3 cells, 15 deg) is written as a deck,
// `ccx` (Debian calculix-ccx 2.20) writes its assembled matrices with *FREQUENCY, SOLVER=MATRIXSTORAGE
// (clamped at one end, so the constrained DOFs are absent from the equations) and solves the same deck
// with *FREQUENCY. References: CalculiX's own frequencies (the eigen-solution of the imported K, M must
// reproduce them to the 7 printed digits); RailFlex's own hex8/wedge6 model of the mesh, whose
// frequencies must agree within the 0.5 %. The element matrices agree to round-off for the
// bricks (tests/data/fe fixtures, import_matrices_test.cpp); CalculiX's C3D6 wedges integrate with one
// point in the triangle (K differs by 0.18 %, M by 11 % in Frobenius norm, all of it on the wedge ring
// around the axis; the total mass is the same; M equals the one-point rule to 2e-13, hex8i_mass_long.cpp,
// and RailFlex's exact rule is the right one, element_test.cpp), so the matrices are compared by their
// mass only.
#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "ccx_runner.h"
#include "core/fe/import/calculix.h"
#include "core/fe/import/import_model.h"
#include "core/fe/mesh_export.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"
#include "import_fixtures.h"

namespace railflex::fe {
namespace {

TEST(FeImportCcxValidation, MatrixStorageOfAClampedShaftReproducesCcx) {
  if (!test::ccxAvailable()) GTEST_SKIP() << "ccx (calculix-ccx) not installed";
  const auto mesh = revolve(rectanglePlaneMesh(0, 1.0, 0, 0.05, 20, 3), RevolveOptions{15.0 * std::numbers::pi / 180});
  ASSERT_GT(mesh.countOf(ElementType::Wedge6), 0);
  const auto dir = test::freshTempDir("ccx_matrices");
  InpOptions o;
  o.formulation = HexFormulation::Standard;  // C3D8
  o.with_material = true;
  o.material = test::barMaterial();
  o.clamp_set = "end0";
  const auto deck = inpText(mesh, o);
  test::writeText(dir / "m.inp", deck + "*STEP\n*FREQUENCY, SOLVER=MATRIXSTORAGE\n*END STEP\n");
  test::writeText(dir / "f.inp", deck + "*STEP\n*FREQUENCY\n12\n*END STEP\n");
  ASSERT_EQ(test::runCcx(dir, "m"), 0) << "ccx failed, see " << (dir / "m.log");
  ASSERT_EQ(test::runCcx(dir, "f"), 0) << "ccx failed, see " << (dir / "f.log");

  io::ImportRequest req;
  req.mesh = dir / "m.inp";
  req.stiffness = dir / "m.sti";
  req.mass = dir / "m.mas";
  const auto m = io::importModel(req);
  ASSERT_EQ(m.mesh.nodeCount(), mesh.nodeCount());
  std::vector<bool> clamped(mesh.dofCount(), false);
  for (int k : mesh.node_sets.at("end0"))
    for (int d = 0; d < 3; ++d) clamped[3 * k + d] = true;
  EXPECT_EQ(m.fixed, clamped);  // the equations ccx left out are exactly the clamped DOFs

  // The same mass of the free part (translation along the axle, y; ccx leaves out the clamped DOFs).
  const auto own = test::barSystem(m.mesh);
  Eigen::VectorXd ty = Eigen::VectorXd::Zero(mesh.dofCount());
  for (int k = 0; k < mesh.nodeCount(); ++k) ty[3 * k + 1] = clamped[3 * k + 1] ? 0 : 1;
  EXPECT_NEAR(ty.dot(m.M * ty) / ty.dot(own.M * ty), 1.0, 1e-9);

  EigenOptions eo;
  eo.modes = 12;
  const auto r = solveEigenConstrained({m.K, m.M}, m.fixed, eo);
  const auto ccx = io::readCalculixDatFrequencies(dir / "f.dat");
  ASSERT_EQ(ccx.size(), 12u);
  EXPECT_EQ(r.rigid_modes, 0);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(r.frequencies_hz[i] / ccx[i], 1.0, 2e-6) << "mode " << i + 1;
  const auto ours = solveEigenConstrained(own, clamped, eo);
  double worst = 0;
  for (int i = 0; i < 12; ++i) worst = std::max(worst, std::abs(ours.frequencies_hz[i] / r.frequencies_hz[i] - 1));
  std::cout << "imported ccx K, M vs RailFlex hex8 + wedge6: largest frequency difference " << 100 * worst
            << " % over 12 modes\n";
  EXPECT_LT(worst, 0.005);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railflex::fe
