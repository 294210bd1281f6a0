#pragma once
// Generalized symmetric eigenproblem K phi = omega^2 M phi by shift-invert Lanczos (Spectra's
// SymGEigsShiftSolver over a CHOLMOD supernodal factorization of K - sigma M, sigma < 0 so that the
// shifted matrix stays positive definite for a free body). Modes are mass-normalized: phi^T M phi = 1.
#include <vector>

#include <Eigen/Core>

#include "core/fe/assembly.h"

namespace railflex::fe {

struct EigenOptions {
  int modes = 10;               // number of modes wanted (incl. rigid modes of a free body) when fmax <= 0
  double fmax = 0.0;            // > 0: every mode up to this frequency [Hz] (modes is then the first guess)
  double shift_hz = 10.0;       // shift sigma = -(2 pi shift_hz)^2 [Hz]
  double rigid_below_hz = 1.0;  // modes below this frequency count as rigid-body modes [Hz]
  double tolerance = 1e-10;     // Lanczos convergence tolerance (relative, on the Ritz values)
};

struct EigenResult {
  Eigen::VectorXd eigenvalues;     // omega^2 [1/s^2], ascending
  Eigen::VectorXd frequencies_hz;  // sign(lambda) sqrt(|lambda|) / 2 pi [Hz]
  Eigen::MatrixXd modes;           // columns: mass-normalized modes over the matrix DOFs
  int rigid_modes = 0;             // modes below rigid_below_hz
  double solve_seconds = 0;        // wall time of the system solution of solveEigenAndSystem [s]
};

// Eigenpairs of (K, M) nearest the shift. K, M: full symmetric sparse matrices of equal size.
// Throws NumericalError when the factorization or the iteration fails.
EigenResult solveEigen(const SparseMatrix& K, const SparseMatrix& M, const EigenOptions& options);

// The same, and with the same factorization (K - sigma M) X = rhs (with shift_hz = 0: static solutions).
// modes = 0 with fmax <= 0: no eigenpairs, only the factorization and the system.
EigenResult solveEigenAndSystem(const SparseMatrix& K, const SparseMatrix& M, const EigenOptions& options,
                                const Eigen::MatrixXd* rhs, Eigen::MatrixXd* solution);

// Keeps the rows and columns whose entry in `new_index` is >= 0, renumbered to it.
SparseMatrix restrictMatrix(const SparseMatrix& A, const std::vector<int>& new_index, int new_size);

// Eigen-solution with the DOFs marked in `fixed` held at zero; modes are returned over all DOFs
// (zeros at the fixed ones).
EigenResult solveEigenConstrained(const SystemMatrices& system, const std::vector<bool>& fixed,
                                  const EigenOptions& options);

}  // namespace railflex::fe
