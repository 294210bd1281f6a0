#include "core/wheelrail/modal_rotation.h"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace railflex::wheelrail {

ModalRotation::ModalRotation(const Eigen::MatrixXd& X_p) {
  const Eigen::Index nm = X_p.rows();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(X_p, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::MatrixXd R = svd.matrixU() * svd.matrixV().transpose();
  defect_ = nm > 0 ? (X_p - R).cwiseAbs().maxCoeff() : 0.0;
  const Eigen::RealSchur<Eigen::MatrixXd> schur(R);
  Q_ = schur.matrixU();
  const Eigen::MatrixXd& T = schur.matrixT();  // block diagonal for the normal matrix R
  for (Eigen::Index i = 0; i < nm;) {
    Block b;
    b.first = static_cast<int>(i);
    if (i + 1 < nm && std::abs(T(i + 1, i)) > 1e-12) {
      b.size = 2;
      b.angle = std::atan2(T(i + 1, i), T(i, i));
      i += 2;
    } else {
      b.angle = T(i, i) < 0 ? -1.0 : 1.0;
      i += 1;
    }
    blocks_.push_back(b);
  }
}

void ModalRotation::turn(double sections, Eigen::Ref<Eigen::VectorXd> w, Eigen::VectorXd& scratch) const {
  auto s = scratch.head(Q_.rows());
  s.noalias() = Q_.transpose() * w;
  for (const Block& b : blocks_) {
    if (b.size == 1) {
      if (b.angle < 0) s[b.first] *= std::cos(std::numbers::pi * sections);
      continue;
    }
    const double c = std::cos(sections * b.angle), sn = std::sin(sections * b.angle);
    const double x = s[b.first], y = s[b.first + 1];
    s[b.first] = c * x - sn * y;
    s[b.first + 1] = sn * x + c * y;
  }
  w.noalias() = Q_ * s;
}

}  // namespace railflex::wheelrail
