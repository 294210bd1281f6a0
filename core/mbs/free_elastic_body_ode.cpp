#include "core/mbs/free_elastic_body_ode.h"

namespace railflex::mbs {

FreeElasticBodyOde::FreeElasticBodyOde(const ElasticBodyModel& model, Eigen::Vector3d gravity)
    : model_(model), ws_(model), n_(model.dofs()), M_(n_, n_), Q_(n_), llt_(n_) {
  loads_.gravity_track = gravity;
}

void FreeElasticBodyOde::rhs(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
  model_.evaluate(x.head(n_), x.tail(n_), loads_, ws_, M_, Q_);
  xdot.head(n_) = x.tail(n_);
  if (frozen_) {
    xdot.tail(n_).setZero();
    const Eigen::Matrix<double, 6, 6> Mrr = M_.topLeftCorner<6, 6>();
    xdot.segment<6>(n_) = Mrr.llt().solve(Q_.head<6>());
    return;
  }
  llt_.compute(M_);
  xdot.tail(n_) = llt_.solve(Q_);
}

const Eigen::MatrixXd& FreeElasticBodyOde::massMatrix(const Eigen::Ref<const Eigen::VectorXd>& x) {
  model_.evaluate(x.head(n_), x.tail(n_), loads_, ws_, M_, Q_);
  return M_;
}

}  // namespace railflex::mbs
