#include "core/fe/eigen_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>
#include <Eigen/CholmodSupport>

#include "core/base/error.h"

namespace railflex::fe {
namespace {

// y = (K - sigma M)^{-1} x through one CHOLMOD supernodal Cholesky factorization.
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    if (factorized_ && sigma == sigma_) return;  // one factorization serves every restart at this shift
    SparseMatrix A = K_ - sigma * M_;
    llt_.compute(A);
    if (llt_.info() != Eigen::Success)
      throw NumericalError(0.0, "eigen-solution",
                           "Cholesky factorization of K - sigma M failed (is K positive "
                           "semi-definite and the mesh connected?)");
    factorized_ = true;
    sigma_ = sigma;
  }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const { return llt_.solve(B); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = llt_.solve(x);
  }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt_;
  bool factorized_ = false;
  double sigma_ = 0.0;
};

double toHz(double lambda) {
  return std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2.0 * std::numbers::pi);
}

EigenResult solveCount(CholmodShiftInvert& op, const SparseMatrix& M, int nev, double sigma, double tolerance) {
  const int n = static_cast<int>(M.rows());
  nev = std::min(nev, n - 1);
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  Spectra::SparseSymMatProd<double> mop(M);
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      solver(op, mop, nev, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, tolerance, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw NumericalError(0.0, "eigen-solution", fmt::format("Lanczos did not converge for {} modes", nev));
  EigenResult r;
  r.eigenvalues = solver.eigenvalues();
  r.modes = solver.eigenvectors();
  return r;
}

}  // namespace

EigenResult solveEigen(const SparseMatrix& K, const SparseMatrix& M, const EigenOptions& options) {
  return solveEigenAndSystem(K, M, options, nullptr, nullptr);
}

EigenResult solveEigenAndSystem(const SparseMatrix& K, const SparseMatrix& M, const EigenOptions& options,
                                const Eigen::MatrixXd* rhs, Eigen::MatrixXd* solution) {
  if (K.rows() != M.rows() || K.rows() < 2) throw NumericalError(0.0, "eigen-solution", "matrix sizes do not fit");
  const double sigma = -std::pow(2.0 * std::numbers::pi * options.shift_hz, 2);
  CholmodShiftInvert op(K, M);
  int nev = std::max(1, options.modes);
  EigenResult r;
  if (options.modes <= 0 && options.fmax <= 0) {  // no modes: the factorization for the system only
    op.set_shift(sigma);
    r.eigenvalues.resize(0);
    r.modes.resize(K.rows(), 0);
  } else {
    for (;;) {
      // set_shift is called by the solver's constructor: one factorization per attempt.
      r = solveCount(op, M, nev, sigma, options.tolerance);
      if (options.fmax <= 0 || nev >= K.rows() - 1 || toHz(r.eigenvalues.maxCoeff()) > options.fmax) break;
      nev = std::min<int>(static_cast<int>(K.rows()) - 1, 2 * nev);
    }
  }
  double solve_seconds = 0;
  if (rhs && solution) {
    const auto t0 = std::chrono::steady_clock::now();
    *solution = op.solve(*rhs);
    solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // Ascending order.
  std::vector<int> order(r.eigenvalues.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return r.eigenvalues[a] < r.eigenvalues[b]; });
  int keep = static_cast<int>(order.size());
  if (options.fmax > 0)
    while (keep > 0 && toHz(r.eigenvalues[order[keep - 1]]) > options.fmax) --keep;
  EigenResult out;
  out.solve_seconds = solve_seconds;
  out.eigenvalues.resize(keep);
  out.frequencies_hz.resize(keep);
  out.modes.resize(K.rows(), keep);
  for (int i = 0; i < keep; ++i) {
    out.eigenvalues[i] = r.eigenvalues[order[i]];
    out.frequencies_hz[i] = toHz(out.eigenvalues[i]);
    out.modes.col(i) = r.modes.col(order[i]);
    if (std::abs(out.frequencies_hz[i]) < options.rigid_below_hz) ++out.rigid_modes;
  }
  return out;
}

SparseMatrix restrictMatrix(const SparseMatrix& A, const std::vector<int>& new_index, int new_size) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(A.nonZeros());
  for (int c = 0; c < A.outerSize(); ++c) {
    if (new_index[c] < 0) continue;
    for (SparseMatrix::InnerIterator it(A, c); it; ++it)
      if (new_index[it.row()] >= 0) t.emplace_back(new_index[it.row()], new_index[c], it.value());
  }
  SparseMatrix R(new_size, new_size);
  R.setFromTriplets(t.begin(), t.end());
  return R;
}

EigenResult solveEigenConstrained(const SystemMatrices& system, const std::vector<bool>& fixed,
                                  const EigenOptions& options) {
  std::vector<int> index(fixed.size(), -1);
  int n = 0;
  for (size_t i = 0; i < fixed.size(); ++i)
    if (!fixed[i]) index[i] = n++;
  if (n == static_cast<int>(fixed.size())) return solveEigen(system.K, system.M, options);
  auto r = solveEigen(restrictMatrix(system.K, index, n), restrictMatrix(system.M, index, n), options);
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(fixed.size()), r.modes.cols());
  for (size_t i = 0; i < fixed.size(); ++i)
    if (index[i] >= 0) full.row(i) = r.modes.row(index[i]);
  r.modes = std::move(full);
  return r;
}

}  // namespace railflex::fe
