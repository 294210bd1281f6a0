// Interfaces of elastic bodies (core/mbs/elastic_interface.h): the least-squares rigid motion of a node
// set is exact for a mode that moves the set rigidly, and ignores a self-equilibrated deformation.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/mbs/elastic_interface.h"

using namespace railflex;
using namespace railflex::mbs;
using Eigen::Vector3d;

namespace {
Eigen::Matrix3d skew(const Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}
}  // namespace

TEST(ElasticInterface, RigidMotionOfTheSetIsRecoveredExactly) {
  ElasticBodyData d;
  d.rho_body = {{0.1, 1.0, 0.0}, {-0.1, 1.0, 0.05}, {0.0, 1.1, -0.1}, {0.02, 0.9, 0.1}, {0.0, 0.0, 0.0}};
  d.node_mass = Eigen::VectorXd::LinSpaced(5, 1.0, 3.0);
  const Vector3d t(1e-3, -2e-3, 5e-4), theta(2e-3, -1e-3, 3e-3);
  d.H.setZero(15, 2);
  std::vector<int> set = {0, 1, 2, 3};
  double m = 0;
  Vector3d c = Vector3d::Zero();
  for (int k : set) m += d.node_mass[k], c += d.node_mass[k] * d.rho_body[k];
  c /= m;
  for (int k : set) {
    d.H.block<3, 1>(3 * k, 0) = t + theta.cross(d.rho_body[k] - c);                  // mode 0: rigid motion of the set
    d.H.block<3, 1>(3 * k, 1) = skew(d.rho_body[k] - c) * Vector3d(0.3, 0.1, -0.2);  // mode 1: rigid too
  }
  d.H.block<3, 1>(12, 0) = Vector3d(1, 1, 1);  // a node outside the set does not matter
  const auto f = fitInterface(d, set, "journal");
  EXPECT_EQ(f.name, "journal");
  EXPECT_LT((f.point_body - c).norm(), 1e-15);
  EXPECT_LT((f.H_t.col(0) - t).norm(), 1e-15);
  EXPECT_LT((f.H_r.col(0) - theta).norm(), 1e-14);
  EXPECT_LT(f.H_t.col(1).norm(), 1e-15);
  EXPECT_LT((f.H_r.col(1) + Vector3d(0.3, 0.1, -0.2)).norm(), 1e-14);
  EXPECT_EQ(nearestNode(d, Vector3d(0.0, 1.09, -0.09)), 2);
}

TEST(ElasticInterface, EmptyOrInvalidSetsAreInputErrors) {
  ElasticBodyData d;
  d.rho_body = {{0, 0, 0}};
  d.node_mass = Eigen::VectorXd::Ones(1);
  d.H.setZero(3, 1);
  EXPECT_THROW(fitInterface(d, std::vector<int>{}, "empty"), InputError);
  EXPECT_THROW(fitInterface(d, std::vector<int>{3}, "bad"), InputError);
  // One node: translation only (a point has no rotation).
  d.H << 1, 2, 3;
  const auto f = fitInterface(d, std::vector<int>{0}, "point");
  EXPECT_EQ(f.H_t.col(0), Vector3d(1, 2, 3));
  EXPECT_EQ(f.H_r.col(0), Vector3d::Zero());
}
