#pragma once
// One free elastic body (elastic_body.h) in first-order form x = [q, qdot], x' = [qdot, M(q)^-1 Q(q, qdot)],
// for studies of the body alone (validation tests, the peer benchmark against Exudyn). Allocation-free
// after construction; one instance per thread.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/mbs/elastic_body.h"

namespace railflex::mbs {

class FreeElasticBodyOde {
 public:
  explicit FreeElasticBodyOde(const ElasticBodyModel& model, Eigen::Vector3d gravity = Eigen::Vector3d::Zero());

  int states() const { return 2 * n_; }
  // Freeze the elastic coordinates: only the rigid-body equations are solved (w, wdot stay as given).
  void freezeElastic(bool frozen) { frozen_ = frozen; }

  void rhs(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot);
  const Eigen::MatrixXd& massMatrix(const Eigen::Ref<const Eigen::VectorXd>& x);

 private:
  const ElasticBodyModel& model_;
  ElasticBodyWorkspace ws_;
  int n_;
  Eigen::MatrixXd M_;
  Eigen::VectorXd Q_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  ElasticBodyLoads loads_;
  bool frozen_ = false;
};

}  // namespace railflex::mbs
