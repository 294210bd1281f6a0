#pragma once
// Finite-difference Jacobian on a sparsity pattern with column grouping (Curtis, Powell, Reid, "On the
// estimation of sparse Jacobian matrices", J. Inst. Maths Applics 13 (1974) 117-119): the columns of
// one group share no row, so one evaluation of the function with all of them perturbed gives all of
// their entries. Cost per Jacobian: one evaluation per group instead of one per column.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/solver/sparsity.h"

namespace railflex::solver {

class FdJacobian {
 public:
  FdJacobian() = default;
  // `min_scale`: floor of the increment's scale, so that components near zero get a usable increment
  // (increment of column j: sqrt(eps) * max(|x_j|, min_scale)).
  FdJacobian(SparsityPattern pattern, double min_scale);

  const SparsityPattern& pattern() const { return pattern_; }
  int groups() const { return colouring_.groups; }
  int size() const { return pattern_.size(); }
  // dg_i / dx_j in the order of pattern().rows().
  const std::vector<double>& values() const { return values_; }

  // Evaluates the Jacobian of g at x with g0 = g(x) given. `perturbed(x_p, dx, g_p)` must set
  // g_p = g(x_p), where x_p = x + dx and dx is non-zero in the columns of one group only; it returns
  // false when g_p is not usable (e.g. not finite), which aborts the evaluation. Allocates nothing.
  template <class Perturbed>
  bool evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& g0, Perturbed&& perturbed);

  // Scatters values() into a dense matrix (zeros elsewhere).
  void toDense(Eigen::MatrixXd& J) const;

 private:
  SparsityPattern pattern_;
  ColumnColouring colouring_;
  std::vector<int> group_start_, group_columns_;  // columns of group g: group_columns_[group_start_[g] ..)
  std::vector<double> values_;
  double min_scale_ = 1e-6;
  Eigen::VectorXd x_p_, dx_, g_p_;
};

template <class Perturbed>
bool FdJacobian::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& g0, Perturbed&& perturbed) {
  const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
  const auto& start = pattern_.columnStart();
  const auto& rows = pattern_.rows();
  x_p_ = x;
  dx_.setZero();
  for (int g = 0; g < colouring_.groups; ++g) {
    const int* first = group_columns_.data() + group_start_[g];
    const int* last = group_columns_.data() + group_start_[g + 1];
    for (const int* j = first; j != last; ++j) {
      const double xj = x[*j];
      x_p_[*j] = xj + srur * std::max(std::abs(xj), min_scale_);
      dx_[*j] = x_p_[*j] - xj;  // the increment actually represented
    }
    const bool ok =
        perturbed(static_cast<const Eigen::VectorXd&>(x_p_), static_cast<const Eigen::VectorXd&>(dx_), g_p_);
    for (const int* j = first; j != last; ++j) {
      for (int k = start[*j]; k < start[*j + 1]; ++k) values_[k] = (g_p_[rows[k]] - g0[rows[k]]) / dx_[*j];
      x_p_[*j] = x[*j];
      dx_[*j] = 0.0;
    }
    if (!ok) return false;
  }
  return true;
}

}  // namespace railflex::solver
