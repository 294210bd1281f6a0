#include "core/solver/sparsity_detection.h"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex::solver {

SparsityPattern detectSparsity(int n, const RhsFunction& rhs, double t, const Eigen::VectorXd& x, int extra_probes) {
  if (x.size() != n) throw SystemError(fmt::format("detectSparsity: state of size {} for {} states", x.size(), n));
  std::vector<char> hit(static_cast<size_t>(n) * n, 0);
  std::mt19937 rng(12345);  // fixed: the same pattern every run
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd probe = x, f0(n), f(n);
  for (int p = 0; p <= extra_probes; ++p) {
    if (p > 0)
      for (int j = 0; j < n; ++j) probe[j] = x[j] + 1e-3 * std::max(std::abs(x[j]), 1e-3) * unit(rng);
    rhs(t, probe, f0);
    for (int j = 0; j < n; ++j) {
      const double xj = probe[j];
      probe[j] = xj + 1e-6 * std::max(std::abs(xj), 1e-3);
      rhs(t, probe, f);
      probe[j] = xj;
      for (int i = 0; i < n; ++i)
        if (f[i] != f0[i]) hit[static_cast<size_t>(j) * n + i] = 1;
    }
  }
  std::vector<std::pair<int, int>> entries;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (hit[static_cast<size_t>(j) * n + i]) entries.emplace_back(i, j);
  return SparsityPattern::fromEntries(n, entries);
}

}  // namespace railflex::solver
