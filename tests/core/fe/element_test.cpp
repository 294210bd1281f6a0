// Unit tests of core/fe/element.* and assembly.*: patch test, rigid-body modes, mass totals, hex8i mass.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/fe/assembly.h"
#include "core/fe/box_mesh.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"

namespace railflex::fe {
namespace {

// A distorted single-hex patch under a linear displacement field must give the exact uniform stress
// (patch test; the incompatible modes pass it thanks to Taylor's det J0 / det J correction).
TEST(FeElement, DistortedHexPassesPatchTestInBothFormulations) {
  ElementCoords X(8, 3);
  X << 0, 0, 0, 1.1, 0.1, 0, 1.2, 0.9, 0.1, -0.1, 1.0, 0, 0.1, 0, 1.0, 1.0, 0.2, 1.2, 1.1, 1.1, 0.9, 0, 0.9, 1.1;
  IsotropicMaterial mat{2e11, 0.3, 7850};
  const double exx = 1e-3, eyy = -2e-4, gxy = 5e-4;
  ElementVector u(24);
  for (int a = 0; a < 8; ++a) {
    u[3 * a] = exx * X(a, 0) + gxy * X(a, 1);
    u[3 * a + 1] = eyy * X(a, 1);
    u[3 * a + 2] = 0;
  }
  Eigen::Matrix<double, 6, 1> strain;
  strain << exx, eyy, 0, gxy, 0, 0;
  const Eigen::Matrix<double, 6, 1> expected = mat.elasticity() * strain;
  for (auto f : {HexFormulation::Incompatible, HexFormulation::Standard}) {
    ElementStress s;
    elementNodalStress(ElementType::Hex8, X, mat, f, u, s);
    for (int a = 0; a < 8; ++a)
      for (int c = 0; c < 6; ++c) EXPECT_NEAR(s(a, c), expected[c], 1e-6 * expected.norm()) << a << " " << c;
    // Stiffness times a rigid translation is zero.
    ElementMatrix K;
    elementStiffness(ElementType::Hex8, X, mat, f, K);
    ElementVector t = ElementVector::Zero(24);
    for (int a = 0; a < 8; ++a) t[3 * a + 1] = 1.0;
    EXPECT_LT((K * t).norm(), 1e-6 * K.norm());
  }
}

TEST(FeElement, WedgePassesPatchTest) {
  ElementCoords X(6, 3);
  X << 0, 0, 0, 1, 0.1, 0, 0.1, 1, 0, 0, 0, 1, 1.1, 0.1, 1.1, 0.1, 1, 0.9;
  IsotropicMaterial mat{2e11, 0.3, 7850};
  ElementVector u(18);
  for (int a = 0; a < 6; ++a) {
    u[3 * a] = 1e-3 * X(a, 2);
    u[3 * a + 1] = 0;
    u[3 * a + 2] = 1e-3 * X(a, 0);
  }
  ElementStress s;
  elementNodalStress(ElementType::Wedge6, X, mat, HexFormulation::Incompatible, u, s);
  for (int a = 0; a < 6; ++a) EXPECT_NEAR(s(a, 5), mat.shearModulus() * 2e-3, 1e-3 * mat.shearModulus() * 2e-3);
}

TEST(FeElement, ConsistentAndLumpedMassGiveTheBodyMass) {
  const auto mesh = revolve(rectanglePlaneMesh(0, 1, 0, 0.1, 4, 3), RevolveOptions{10 * 3.14159265358979 / 180});
  checkMesh(mesh, "revolved");
  const double rho = 7850;
  // The polygonal section of 36 sides has area 36/2 r^2 sin(10 deg).
  const double volume = 18 * 0.01 * std::sin(10 * 3.14159265358979 / 180) * 1.0;
  for (auto mt : {MassType::Consistent, MassType::Lumped}) {
    const auto s = assemble(mesh, IsotropicMaterial{2e11, 0.3, rho}, {HexFormulation::Incompatible, mt});
    Eigen::VectorXd ex = Eigen::VectorXd::Zero(mesh.dofCount());
    for (int k = 0; k < mesh.nodeCount(); ++k) ex[3 * k] = 1;
    EXPECT_NEAR(ex.dot(s.M * ex), rho * volume, 1e-9 * rho * volume);
  }
  EXPECT_NEAR(lumpedNodalMasses(mesh, rho).sum(), rho * volume, 1e-9 * rho * volume);
}

ElementCoords distortedHex() {
  ElementCoords X(8, 3);
  X << 0, 0, 0, 1.1, 0.1, 0, 1.2, 0.9, 0.1, -0.1, 1.0, 0, 0.1, 0, 1.0, 1.0, 0.2, 1.2, 1.1, 1.1, 0.9, 0, 0.9, 1.1;
  return X;
}

// The incompatible modes carry no rigid motion (their amplitudes vanish for a strain-free field), so the
// hex8i mass with them keeps the exact rigid-body mass and inertia of the trilinear mass.
TEST(FeElement, Hex8iMassWithIncompatibleModesKeepsRigidBodyInertia) {
  const auto X = distortedHex();
  const IsotropicMaterial mat{2e11, 0.3, 7850};
  ElementMatrix K, M, Mc;
  elementMatrices(ElementType::Hex8, X, mat, {}, K, M);
  elementMass(ElementType::Hex8, X, mat.rho, MassType::Consistent, Mc);
  EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
  EXPECT_GT((M - Mc).norm(), 1e-3 * Mc.norm());  // the bubbles do add kinetic energy to strained fields
  Eigen::Matrix<double, 24, 6> rigid = Eigen::Matrix<double, 24, 6>::Zero();
  for (int a = 0; a < 8; ++a) {
    const Eigen::Vector3d x = X.row(a).transpose();
    for (int d = 0; d < 3; ++d) {
      rigid(3 * a + d, d) = 1;
      const Eigen::Vector3d rot = Eigen::Vector3d::Unit(d).cross(x);
      rigid.block<3, 1>(3 * a, 3 + d) = rot;
    }
  }
  const Eigen::Matrix<double, 6, 6> I = rigid.transpose() * M * rigid, Ic = rigid.transpose() * Mc * rigid;
  EXPECT_LT((I - Ic).norm(), 1e-10 * Ic.norm());
  ElementMatrix K_std;
  elementStiffness(ElementType::Hex8, X, mat, HexFormulation::Incompatible, K_std);
  EXPECT_LT((K - K_std).norm(), 1e-12 * K.norm());
  // Omitted: the trilinear mass of before.
  ElementOptions omitted;
  omitted.incompatible_mass = IncompatibleModeMass::Omitted;
  elementMatrices(ElementType::Hex8, X, mat, omitted, K, M);
  EXPECT_EQ((M - Mc).norm(), 0.0);
}

// Eigenvalues of K x = lambda M x, ascending, for a possibly singular M (CalculiX's 2x2x2 mass of the
// incompatible modes is: 11 shape functions at 8 points), through M x = mu (K + s M) x, lambda = 1/mu - s.
Eigen::VectorXd pencilEigenvalues(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  const double s = K.norm() / M.norm();
  const Eigen::VectorXd mu = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(M, K + s * M).eigenvalues();
  std::vector<double> lambda;
  for (double m : mu)
    if (m > 1e-12 * mu.maxCoeff()) lambda.push_back(1 / m - s);
  std::sort(lambda.begin(), lambda.end());
  return Eigen::Map<Eigen::VectorXd>(lambda.data(), static_cast<Eigen::Index>(lambda.size()));
}

// The condensation is a Rayleigh-Ritz reduction of the element with its incompatible modes as DOFs: each
// eigenvalue of the condensed free element lies at or above the corresponding one of the full element,
// and the lowest elastic ones (far below the modes' own frequencies in a fine mesh) nearly agree.
TEST(FeElement, CondensedHex8iBoundsTheElementWithIncompatibleDofs) {
  const auto X = distortedHex();
  const IsotropicMaterial mat{2e11, 0.3, 7850};
  const auto b = hex8iBlocks(X, mat);
  Eigen::MatrixXd K(33, 33), M(33, 33);
  K << b.Kuu, b.Kua, b.Kua.transpose(), b.Kaa;
  M << b.Muu, b.Mua, b.Mua.transpose(), b.Maa;
  const Eigen::VectorXd full = pencilEigenvalues(K, M);
  ElementMatrix Kc, Mc;
  elementMatrices(ElementType::Hex8, X, mat, {}, Kc, Mc);
  const Eigen::VectorXd cond = pencilEigenvalues(Kc, Mc);
  ASSERT_EQ(cond.size(), 24);
  ASSERT_GE(full.size(), 24);
  const double scale = cond[23];
  for (int i = 0; i < 24; ++i) EXPECT_GE(cond[i], full[i] - 1e-9 * scale) << i;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(cond[i], 0.0, 1e-7 * scale);  // rigid modes
  EXPECT_NEAR(cond[6] / full[6], 1.0, 0.2);
}

// The consistent wedge mass integrates rho u.u exactly for the element's linear fields, so a rigid rotation
// gets the prism's exact moment of inertia: triangle (0,0), (a,0), (0,b) extruded by L along z,
// I_zz = rho L (a^3 b + a b^3) / 12 (second moments of the triangle about its right-angle corner).
// CalculiX's C3D6 integrates with one point in the triangle (e_c3d.f: mint3d = 2), which gives
// rho L a b (a^2 + b^2) / 18, 2/3 of it (the wedge's own rotary inertia is lost); that is the 11 % the
// matrices differ by on the axis ring (import_ccx_validation.cpp), and it is CalculiX's, not ours.
TEST(FeElement, WedgeMassGivesThePrismsExactRotaryInertia) {
  const double a = 0.3, b = 0.2, L = 0.5, rho = 7850;
  ElementCoords X(6, 3);
  X << 0, 0, 0, a, 0, 0, 0, b, 0, 0, 0, L, a, 0, L, 0, b, L;
  ElementMatrix M;
  elementMass(ElementType::Wedge6, X, rho, MassType::Consistent, M);
  ElementVector spin(18);  // rigid rotation about z at unit rate: u = (-y, x, 0)
  for (int k = 0; k < 6; ++k) spin.segment<3>(3 * k) << -X(k, 1), X(k, 0), 0;
  const double I_exact = rho * L * (a * a * a * b + a * b * b * b) / 12;
  EXPECT_NEAR(spin.dot(M * spin), I_exact, 1e-12 * I_exact);
  EXPECT_NEAR(ElementVector::Ones(18).dot(M * ElementVector::Ones(18)) / 3, rho * L * a * b / 2, 1e-9);
}

TEST(FeEigen, FreeBodyHasSixRigidModes) {
  const auto mesh = boxMesh(1.0, 0.1, 0.12, 10, 2, 2);
  const auto s = assemble(mesh, IsotropicMaterial{}, {});
  EigenOptions o;
  o.modes = 10;
  const auto r = solveEigen(s.K, s.M, o);
  EXPECT_EQ(r.rigid_modes, 6);
  EXPECT_GT(r.frequencies_hz[6], 100.0);
  // Mass normalization and residual.
  for (int i = 0; i < r.modes.cols(); ++i) {
    EXPECT_NEAR(r.modes.col(i).dot(s.M * r.modes.col(i)), 1.0, 1e-8);
    const Eigen::VectorXd res = s.K * r.modes.col(i) - r.eigenvalues[i] * (s.M * r.modes.col(i));
    EXPECT_LT(res.norm(), 1e-6 * (s.K * r.modes.col(i)).norm() + 1e-3);
  }
}

TEST(FeMesh, RevolvedSolidShaftHasOneNodePerAxisPointAndPredecessors) {
  const auto plane = rectanglePlaneMesh(0, 1, 0, 0.1, 2, 2);
  const auto mesh = revolve(plane, RevolveOptions{3.14159265358979 / 2});
  // 3 axis nodes + 6 off-axis plane nodes x 4 sections.
  EXPECT_EQ(mesh.nodeCount(), 3 + 6 * 4);
  EXPECT_EQ(mesh.countOf(ElementType::Wedge6), 2 * 4);
  EXPECT_EQ(mesh.countOf(ElementType::Hex8), 2 * 4);
  for (int k = 0; k < mesh.nodeCount(); ++k) {
    const int p = mesh.revolved.predecessor[k];
    if (mesh.revolved.section[k] < 0) {
      EXPECT_EQ(p, k);
      continue;
    }
    // Turning p(k) by +d_alpha about +y lands on k.
    const double a = mesh.revolved.d_alpha;
    const Eigen::Vector3d q = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) * mesh.nodes[p];
    EXPECT_LT((q - mesh.nodes[k]).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace railflex::fe
