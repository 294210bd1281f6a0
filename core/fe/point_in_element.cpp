#include "core/fe/point_in_element.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace railflex::fe {

namespace {

// Clamps xi into the element's natural domain; returns how far it moved.
double clampToElement(ElementType type, Eigen::Vector3d& xi) {
  const Eigen::Vector3d before = xi;
  xi[2] = std::clamp(xi[2], -1.0, 1.0);
  if (type == ElementType::Hex8) {
    xi[0] = std::clamp(xi[0], -1.0, 1.0);
    xi[1] = std::clamp(xi[1], -1.0, 1.0);
  } else {
    xi[0] = std::max(xi[0], 0.0);
    xi[1] = std::max(xi[1], 0.0);
    const double sum = xi[0] + xi[1];
    if (sum > 1) xi.head<2>() /= sum;
  }
  return (xi - before).norm();
}

}  // namespace

PointInElement locatePointInElement(ElementType type, const ElementCoords& X, const Eigen::Vector3d& x) {
  PointInElement p;
  p.xi = type == ElementType::Hex8 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(1.0 / 3, 1.0 / 3, 0);
  ShapeDerivatives dN;
  const double size = (X.colwise().maxCoeff() - X.colwise().minCoeff()).norm();
  for (p.iterations = 1; p.iterations <= 20; ++p.iterations) {
    shapeFunctions(type, p.xi, p.N, dN);
    const Eigen::Vector3d residual = x - (p.N * X).transpose();
    const Eigen::Matrix3d J = dN * X;  // J(i, d) = d x_d / d xi_i
    const Eigen::Vector3d step = J.transpose().partialPivLu().solve(residual);
    p.xi += step;
    if (!step.allFinite()) break;
    if (step.norm() < 1e-12 || residual.norm() < 1e-13 * size) {
      p.converged = true;
      break;
    }
  }
  if (!p.xi.allFinite()) p.xi.setZero();
  p.outside = clampToElement(type, p.xi);
  shapeFunctions(type, p.xi, p.N, dN);
  return p;
}

}  // namespace railflex::fe
