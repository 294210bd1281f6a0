// The inverse isoparametric map of core/fe/point_in_element.*: a point made from known natural coordinates
// of a distorted hex8 or wedge6 is found again by the Newton iteration (to round-off, the map is exact),
// the shape functions there sum to 1 and reproduce the point, and a point outside is clamped to the element.
#include <gtest/gtest.h>

#include "core/fe/point_in_element.h"

using namespace railflex;

namespace {

fe::ElementCoords distortedHex() {
  fe::ElementCoords X(8, 3);
  X << 0, 0, 0, 1.1, 0.05, -0.02, 1.2, 0.9, 0.1, -0.05, 1.0, 0.0,  //
      0.02, 0.1, 0.8, 1.0, 0.0, 1.1, 1.15, 1.05, 0.95, 0.1, 0.9, 1.0;
  return X;
}

fe::ElementCoords distortedWedge() {
  fe::ElementCoords X(6, 3);
  X << 0, 0, 0, 1.0, 0.1, 0.05, 0.1, 0.9, -0.05,  //
      0.05, 0.0, 1.0, 1.1, 0.05, 1.2, 0.0, 1.0, 0.9;
  return X;
}

Eigen::Vector3d pointAt(fe::ElementType type, const fe::ElementCoords& X, const Eigen::Vector3d& xi) {
  fe::ShapeValues N;
  fe::ShapeDerivatives dN;
  fe::shapeFunctions(type, xi, N, dN);
  return (N * X).transpose();
}

}  // namespace

TEST(PointInElement, FindsTheNaturalCoordinatesOfAPointOfADistortedHex8) {
  const auto X = distortedHex();
  for (const Eigen::Vector3d& xi :
       {Eigen::Vector3d(0.3, -0.7, 0.2), Eigen::Vector3d(1, 0.5, -1), Eigen::Vector3d(-0.99, 0.99, 0.0)}) {
    const Eigen::Vector3d x = pointAt(fe::ElementType::Hex8, X, xi);
    const auto p = fe::locatePointInElement(fe::ElementType::Hex8, X, x);
    EXPECT_TRUE(p.converged);
    EXPECT_LE(p.iterations, 8);
    EXPECT_LT((p.xi - xi).norm(), 1e-10);
    EXPECT_NEAR(p.N.sum(), 1.0, 1e-14);
    EXPECT_LT(((p.N * X).transpose() - x).norm(), 1e-10);
    EXPECT_LT(p.outside, 1e-10);
  }
}

TEST(PointInElement, FindsTheNaturalCoordinatesOfAPointOfADistortedWedge6) {
  const auto X = distortedWedge();
  const Eigen::Vector3d xi(0.2, 0.5, -0.4);
  const auto p = fe::locatePointInElement(fe::ElementType::Wedge6, X, pointAt(fe::ElementType::Wedge6, X, xi));
  EXPECT_TRUE(p.converged);
  EXPECT_LT((p.xi - xi).norm(), 1e-10);
  EXPECT_NEAR(p.N.sum(), 1.0, 1e-14);
}

// A point a little outside a face (as a contact point on a faceted curved surface is) lands on the face:
// zeta clamped to -1, the nodes of the opposite face get nothing.
TEST(PointInElement, APointOutsideIsClampedOntoTheElement) {
  const auto X = distortedHex();
  const Eigen::Vector3d on_face = pointAt(fe::ElementType::Hex8, X, Eigen::Vector3d(0.2, 0.1, -1));
  const auto p = fe::locatePointInElement(fe::ElementType::Hex8, X, on_face - Eigen::Vector3d(0, 0, 0.01));
  EXPECT_TRUE(p.converged);
  EXPECT_DOUBLE_EQ(p.xi.z(), -1.0);
  EXPECT_GT(p.outside, 0);
  for (int a = 4; a < 8; ++a) EXPECT_EQ(p.N[a], 0.0);
  EXPECT_NEAR(p.N.sum(), 1.0, 1e-14);
}
