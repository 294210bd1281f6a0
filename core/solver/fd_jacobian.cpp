#include "core/solver/fd_jacobian.h"

namespace railflex::solver {

FdJacobian::FdJacobian(SparsityPattern pattern, double min_scale)
    : pattern_(std::move(pattern)), colouring_(colourColumns(pattern_)), min_scale_(min_scale) {
  const int n = pattern_.size();
  group_start_.assign(colouring_.groups + 1, 0);
  for (int c : colouring_.colour) ++group_start_[c + 1];
  for (int g = 0; g < colouring_.groups; ++g) group_start_[g + 1] += group_start_[g];
  group_columns_.resize(n);
  std::vector<int> fill(group_start_.begin(), group_start_.end() - 1);
  for (int j = 0; j < n; ++j) group_columns_[fill[colouring_.colour[j]]++] = j;
  values_.assign(pattern_.rows().size(), 0.0);
  x_p_.setZero(n);
  dx_.setZero(n);
  g_p_.setZero(n);
}

void FdJacobian::toDense(Eigen::MatrixXd& J) const {
  const int n = pattern_.size();
  J.setZero(n, n);
  for (int j = 0; j < n; ++j)
    for (int k = pattern_.columnStart()[j]; k < pattern_.columnStart()[j + 1]; ++k)
      J(pattern_.rows()[k], j) = values_[k];
}

}  // namespace railflex::solver
