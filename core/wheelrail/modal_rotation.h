#pragma once
// The turn of an elastic wheelset's modal field by any angle about the axle, from its turn by one mesh
// section X_p (euler_remap.h). On a set of modes closed under the section turn, X_p is orthogonal and turns
// each pair of n-nodal-diameter shapes by n d_alpha; in its real Schur form X_p = Q B Q^T (B block diagonal:
// 2 x 2 rotations by theta_i, and +-1) the turn by s sections is Q B^s Q^T, B^s turning block i by s theta_i.
// Unlike the paper's interpolation (1 - eps) I + eps X_p this loses no amplitude: it commutes with the modal
// equations, so an error-controlled integrator does not see it. X_p is first replaced by its nearest
// orthogonal matrix (polar factor): a shape cut from its pair has no partner to turn into and stays put
// (a standing wave of the mesh); a block at -1 (n d_alpha = pi) keeps the interpolation's cos(pi s).
#include <vector>

#include <Eigen/Core>

namespace railflex::wheelrail {

class ModalRotation {
 public:
  explicit ModalRotation(const Eigen::MatrixXd& X_p);

  int modes() const { return static_cast<int>(Q_.rows()); }
  // w <- the field turned by `sections` sections (any real number); `scratch` holds at least modes() entries.
  void turn(double sections, Eigen::Ref<Eigen::VectorXd> w, Eigen::VectorXd& scratch) const;
  // Largest distance of X_p from its orthogonal factor (0 on a closed set of modes).
  double closureDefect() const { return defect_; }

 private:
  struct Block {
    int first = 0, size = 1;
    double angle = 0;  // per section [rad] (2 x 2), or the value +-1 (1 x 1)
  };
  Eigen::MatrixXd Q_;
  std::vector<Block> blocks_;
  double defect_ = 0;
};

}  // namespace railflex::wheelrail
