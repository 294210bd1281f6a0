// Validation of the solid elements and the eigen-solution on a solid round steel shaft (revolved mesh:
// hex8i + wedges on the axis) against beam theory: Timoshenko bending, elementary torsion and axial
// frequencies, free-free and clamped-free. References: see timoshenko_reference.h.
#include <gtest/gtest.h>

#include <numbers>

#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"
#include "mode_classes.h"
#include "timoshenko_reference.h"

namespace railflex::fe {
namespace {

using test::BeamSupport;
using test::ModeClass;

constexpr double kLength = 1.0, kRadius = 0.05;  // slenderness L / D = 10

struct ShaftResult {
  Mesh mesh;
  EigenResult eig;
  std::vector<ModeClass> classes;
};

ShaftResult solveShaft(BeamSupport support, HexFormulation formulation, int modes) {
  ShaftResult r;
  r.mesh = revolve(rectanglePlaneMesh(0, kLength, 0, kRadius, 40, 4), RevolveOptions{10.0 * std::numbers::pi / 180});
  const IsotropicMaterial mat{2.1e11, 0.3, 7850};
  const auto sys = assemble(r.mesh, mat, {formulation, MassType::Consistent});
  std::vector<bool> fixed(r.mesh.dofCount(), false);
  if (support == BeamSupport::ClampedFree)
    for (int k : r.mesh.node_sets.at("end0"))
      for (int d = 0; d < 3; ++d) fixed[3 * k + d] = true;
  EigenOptions o;
  o.modes = modes;
  r.eig = solveEigenConstrained(sys, fixed, o);
  const auto lumped = lumpedNodalMasses(r.mesh, mat.rho);
  for (int i = 0; i < r.eig.modes.cols(); ++i)
    r.classes.push_back(test::classify(r.mesh, lumped, r.eig.modes.col(i), r.eig.frequencies_hz[i]));
  return r;
}

// The 36-gon section of the mesh: area and second moment about a diameter, so that the reference
// describes the shaft the mesh actually models (a circle would add a 0.5 % geometry error).
test::BeamSection polygonSection() {
  const int n = 36;
  const double a = 2 * std::numbers::pi / n;
  const double A = 0.5 * n * kRadius * kRadius * std::sin(a);
  // Regular n-gon with circumradius R: I = n R^4 sin(a) (2 + cos(a)) / 48 ... averaged over axes.
  const double I = n * std::pow(kRadius, 4) * std::sin(a) * (2 + std::cos(a)) / 24.0;
  const double nu = 0.3, E = 2.1e11;
  return {E, E / (2 * (1 + nu)), 7850, A, I, 6 * (1 + nu) / (7 + 6 * nu), kLength};
}

TEST(FeShaftValidation, PolygonSectionPropertiesApproachTheCircle) {
  const auto s = polygonSection();
  EXPECT_NEAR(s.A / (std::numbers::pi * kRadius * kRadius), 1.0, 0.006);
  EXPECT_NEAR(s.I / (std::numbers::pi * std::pow(kRadius, 4) / 4), 1.0, 0.011);
}

void checkShaft(BeamSupport support, double bending_tol, double torsion_tol, double axial_tol) {
  const auto r = solveShaft(support, HexFormulation::Incompatible, support == BeamSupport::FreeFree ? 16 : 10);
  const auto s = polygonSection();
  const auto bending = test::timoshenkoBendingHz(s, support, 2);
  const double torsion = test::rodHz(s.G, s.rho, kLength, support, 1);
  const double axial = test::rodHz(s.E, s.rho, kLength, support, 1);
  EXPECT_EQ(r.eig.rigid_modes, support == BeamSupport::FreeFree ? 6 : 0);
  const auto& f = r.eig.frequencies_hz;
  const double b1 = test::nthOfClass(r.classes, f, ModeClass::Bending, 0);
  const double b1b = test::nthOfClass(r.classes, f, ModeClass::Bending, 1);
  const double b2 = test::nthOfClass(r.classes, f, ModeClass::Bending, 2);
  const double t1 = test::nthOfClass(r.classes, f, ModeClass::Torsion, 0);
  const double a1 = test::nthOfClass(r.classes, f, ModeClass::Axial, 0);
  std::printf("bending 1: FE %.2f / %.2f Hz, Timoshenko %.2f Hz (%+.3f %%)\n", b1, b1b, bending[0],
              100 * (b1 / bending[0] - 1));
  std::printf("bending 2: FE %.2f Hz, Timoshenko %.2f Hz (%+.3f %%)\n", b2, bending[1], 100 * (b2 / bending[1] - 1));
  std::printf("torsion 1: FE %.2f Hz, theory %.2f Hz (%+.3f %%)\n", t1, torsion, 100 * (t1 / torsion - 1));
  std::printf("axial 1:   FE %.2f Hz, theory %.2f Hz (%+.3f %%)\n", a1, axial, 100 * (a1 / axial - 1));
  EXPECT_NEAR(b1 / bending[0], 1.0, bending_tol);
  EXPECT_NEAR(b1b / bending[0], 1.0, bending_tol);  // the degenerate pair
  EXPECT_NEAR(b2 / bending[1], 1.0, bending_tol);
  EXPECT_NEAR(t1 / torsion, 1.0, torsion_tol);
  EXPECT_NEAR(a1 / axial, 1.0, axial_tol);
}

// Measured (40 x 4 plane cells, 10 deg; hex8i mass with the incompatible modes, see docs/fe.md): free-free
// bending +0.23 % / +0.46 %, torsion +0.03 %, axial -0.04 % (trilinear-only mass: +0.29 % / +0.66 %,
// +0.03 %, -0.02 %).
TEST(FeShaftValidation, FreeFreeShaftMatchesTimoshenkoAndRodTheory) {
  checkShaft(BeamSupport::FreeFree, 0.01, 0.002, 0.005);
}

// Measured: bending +0.72 % / +0.80 %, torsion +0.01 %, axial +0.32 % (trilinear-only mass: +0.71 % /
// +0.87 %, +0.01 %, +0.33 %). The solid clamp also holds the
// Poisson contraction of the end face, which beam theory lets free: the FE model is slightly stiffer.
TEST(FeShaftValidation, ClampedFreeShaftMatchesTimoshenkoAndRodTheory) {
  checkShaft(BeamSupport::ClampedFree, 0.01, 0.002, 0.005);
}

}  // namespace
}  // namespace railflex::fe
