// Unit tests of core/solver/sparsity.cpp and fd_jacobian.h: the Curtis-Powell-Reid colouring (A.R.
// Curtis, M.J.D. Powell, J.K. Reid, J. Inst. Maths Applics 13 (1974) 117-119) must put no two columns
// that share a row in one group, and the grouped finite-difference Jacobian must equal the plain
// column-by-column one.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "core/base/error.h"
#include "core/solver/fd_jacobian.h"
#include "core/solver/sparsity.h"

using namespace railflex;
using namespace railflex::solver;

namespace {

SparsityPattern tridiagonal(int n) {
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - 1); j <= std::min(n - 1, i + 1); ++j) e.emplace_back(i, j);
  return SparsityPattern::fromEntries(n, e);
}

SparsityPattern randomPattern(int n, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution hit(density);
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (hit(rng)) e.emplace_back(i, j);
  return SparsityPattern::fromEntries(n, e);
}

// Lower bound of any valid colouring: the columns of one row need distinct groups.
int largestRow(const SparsityPattern& p) {
  std::vector<int> count(p.size(), 0);
  int most = 0;
  for (int r : p.rows()) most = std::max(most, ++count[r]);
  return most;
}

// A discretized nonlinear reaction-diffusion chain: f_i depends on x_{i-1}, x_i, x_{i+1} only.
void chain(const Eigen::VectorXd& x, Eigen::VectorXd& f) {
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i) {
    const double left = i > 0 ? x[i - 1] : 0.0, right = i + 1 < n ? x[i + 1] : 0.0;
    f[i] = left - 2 * x[i] + right + std::sin(x[i]) * right + 0.1 * x[i] * x[i] * x[i];
  }
}

Eigen::MatrixXd chainJacobian(const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const double right = i + 1 < n ? x[i + 1] : 0.0;
    if (i > 0) J(i, i - 1) = 1;
    J(i, i) = -2 + std::cos(x[i]) * right + 0.3 * x[i] * x[i];
    if (i + 1 < n) J(i, i + 1) = 1 + std::sin(x[i]);
  }
  return J;
}

}  // namespace

TEST(Sparsity, FromEntriesSortsAndMergesDuplicates) {
  const auto p = SparsityPattern::fromEntries(3, {{2, 0}, {0, 0}, {2, 0}, {1, 2}});
  EXPECT_EQ(p.nonZeros(), 3);
  EXPECT_EQ(p.columnStart(), (std::vector<int>{0, 2, 2, 3}));
  EXPECT_EQ(p.rows(), (std::vector<int>{0, 2, 1}));
  EXPECT_TRUE(p.contains(2, 0));
  EXPECT_FALSE(p.contains(1, 0));
  const auto d = p.withDiagonal();
  EXPECT_EQ(d.nonZeros(), 5);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(d.contains(i, i));
}

TEST(Sparsity, EntryOutsideTheMatrixIsAnError) {
  try {
    SparsityPattern::fromEntries(4, {{0, 0}, {4, 1}});
    FAIL() << "expected SystemError";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find("(4, 1)"), std::string::npos) << e.what();
  }
}

TEST(Sparsity, DenseNeedsOneGroupPerColumn) {
  const auto p = SparsityPattern::dense(7);
  const auto c = colourColumns(p);
  EXPECT_EQ(c.groups, 7);
  EXPECT_TRUE(isValidColouring(p, c));
}

TEST(Sparsity, TridiagonalNeedsThreeGroups) {
  const auto p = tridiagonal(50);
  const auto c = colourColumns(p);
  EXPECT_EQ(c.groups, 3);  // columns j, j+3, j+6, ... share no row
  EXPECT_TRUE(isValidColouring(p, c));
}

TEST(Sparsity, RandomPatternsAreColouredValidly) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const int n = 10 + 7 * static_cast<int>(seed);
    const auto p = randomPattern(n, 0.08, seed).withDiagonal();
    const auto c = colourColumns(p);
    EXPECT_TRUE(isValidColouring(p, c)) << "seed " << seed;
    EXPECT_GE(c.groups, largestRow(p)) << "seed " << seed;
    EXPECT_LT(c.groups, n) << "seed " << seed;  // sparse enough that grouping pays
  }
}

TEST(Sparsity, InvalidColouringIsDetected) {
  const auto p = tridiagonal(5);
  ColumnColouring bad{{0, 1, 0, 1, 0}, 2};  // columns 0 and 2 share row 1
  EXPECT_FALSE(isValidColouring(p, bad));
}

// A multibody-like first-order pattern [0 I; A B] with block-diagonal coupling A, B of 3 bodies of
// 2 coordinates: velocity columns hit their position row and their body's acceleration rows.
TEST(Sparsity, FirstOrderMultibodyPatternIsGrouped) {
  const int dof = 6, n = 2 * dof;
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < dof; ++i) e.emplace_back(i, dof + i);
  for (int body = 0; body < 3; ++body)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        e.emplace_back(dof + 2 * body + a, 2 * body + b);
        e.emplace_back(dof + 2 * body + a, dof + 2 * body + b);
      }
  const auto p = SparsityPattern::fromEntries(n, e);
  const auto c = colourColumns(p);
  EXPECT_TRUE(isValidColouring(p, c));
  EXPECT_EQ(c.groups, 4);  // 2 position + 2 velocity columns per body, bodies independent
}

TEST(FdJacobian, GroupedEqualsPlainAndAnalytic) {
  const int n = 40;
  Eigen::VectorXd x(n), f0(n);
  for (int i = 0; i < n; ++i) x[i] = 0.3 * std::sin(0.7 * i) + (i % 3 == 0 ? 0.0 : 1.5);
  chain(x, f0);
  int grouped_calls = 0, plain_calls = 0;
  // Scale 1 (the size of x): increments ~1.5e-8, so that components at 0 are not differenced at roundoff level.
  FdJacobian grouped(tridiagonal(n), 1.0), plain(SparsityPattern::dense(n), 1.0);
  ASSERT_TRUE(grouped.evaluate(x, f0, [&](const Eigen::VectorXd& xp, const Eigen::VectorXd&, Eigen::VectorXd& f) {
    ++grouped_calls;
    chain(xp, f);
    return true;
  }));
  ASSERT_TRUE(plain.evaluate(x, f0, [&](const Eigen::VectorXd& xp, const Eigen::VectorXd&, Eigen::VectorXd& f) {
    ++plain_calls;
    chain(xp, f);
    return true;
  }));
  EXPECT_EQ(grouped_calls, 3);
  EXPECT_EQ(plain_calls, n);
  Eigen::MatrixXd Jg, Jp;
  grouped.toDense(Jg);
  plain.toDense(Jp);
  // f_i only reads its own band, so the grouped perturbation gives bitwise the same differences.
  EXPECT_EQ((Jg - Jp).cwiseAbs().maxCoeff(), 0.0);
  // Forward differences: error ~ sqrt(eps) |f''| ~ 1e-8 here.
  EXPECT_LT((Jg - chainJacobian(x)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(FdJacobian, IncrementVectorHasTheGroupsColumnsOnly) {
  const int n = 9;
  FdJacobian fd(tridiagonal(n), 1e-6);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0), f0(n);
  chain(x, f0);
  ASSERT_TRUE(fd.evaluate(x, f0, [&](const Eigen::VectorXd& xp, const Eigen::VectorXd& dx, Eigen::VectorXd& f) {
    for (int j = 0; j < n; ++j) EXPECT_EQ(xp[j] - x[j], dx[j]) << j;
    EXPECT_EQ((dx.array() != 0).count(), 3);  // columns g, g + 3, g + 6
    chain(xp, f);
    return true;
  }));
}

TEST(FdJacobian, UnusableEvaluationAbortsIt) {
  FdJacobian fd(SparsityPattern::dense(3), 1e-6);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(3), f0 = Eigen::VectorXd::Zero(3);
  int calls = 0;
  EXPECT_FALSE(fd.evaluate(x, f0, [&](const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& f) {
    f.setConstant(NAN);
    return ++calls > 5;
  }));
  EXPECT_EQ(calls, 1);
}
