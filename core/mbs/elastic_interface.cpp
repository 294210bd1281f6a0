#include "core/mbs/elastic_interface.h"

#include <fmt/format.h>
#include <limits>

#include <Eigen/Eigenvalues>

#include "core/base/error.h"

namespace railflex::mbs {

using Eigen::Matrix3d;
using Eigen::Vector3d;

ElasticInterface fitInterface(const ElasticBodyData& body, std::span<const int> nodes, const std::string& name) {
  const Eigen::Index nm = body.H.cols();
  if (nodes.empty()) throw InputError("", name, "the interface node set is empty");
  double mass = 0;
  Vector3d c = Vector3d::Zero();
  for (int k : nodes) {
    if (k < 0 || k >= static_cast<int>(body.rho_body.size()))
      throw InputError("", name, fmt::format("interface node {} does not exist", k));
    mass += body.node_mass[k];
    c += body.node_mass[k] * body.rho_body[static_cast<size_t>(k)];
  }
  c /= mass;
  ElasticInterface f;
  f.name = name;
  f.point_body = c;
  f.H_t.setZero(3, nm);
  f.H_r.setZero(3, nm);
  Matrix3d J = Matrix3d::Zero();
  Eigen::Matrix<double, 3, Eigen::Dynamic> moment = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nm);
  for (int k : nodes) {
    const double m = body.node_mass[k];
    const Vector3d d = body.rho_body[static_cast<size_t>(k)] - c;
    const auto Hk = body.H.middleRows(3 * static_cast<Eigen::Index>(k), 3);
    f.H_t += (m / mass) * Hk;
    J += m * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
    for (Eigen::Index i = 0; i < nm; ++i) moment.col(i) += m * d.cross(Vector3d(Hk.col(i)));
  }
  // Rotation only about the directions the set spans (a line of nodes does not fix its own axis).
  Eigen::SelfAdjointEigenSolver<Matrix3d> es(J);
  const double largest = es.eigenvalues().maxCoeff();
  if (largest <= 0) return f;
  for (int a = 0; a < 3; ++a) {
    const double lambda = es.eigenvalues()[a];
    if (lambda < 1e-6 * largest) continue;
    const Vector3d e = es.eigenvectors().col(a);
    f.H_r += e * (e.transpose() * moment) / lambda;
  }
  return f;
}

int nearestNode(const ElasticBodyData& body, const Vector3d& p) {
  int best = 0;
  double d2 = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < body.rho_body.size(); ++k)
    if (const double d = (body.rho_body[k] - p).squaredNorm(); d < d2) d2 = d, best = static_cast<int>(k);
  return best;
}

}  // namespace railflex::mbs
