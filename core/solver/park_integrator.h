#pragma once
// K.C. Park's stiffly stable method (J. Appl. Mech. 42 (1975) 464-470) in first-order form,
//   x'_{n+1} = (10 x_{n+1} - 15 x_n + 6 x_{n-1} - x_{n-2}) / (6 h),
// the mean of the BDF2 and BDF3 derivative formulas: second order, A-stable and strongly damping at
// high frequencies. Implemented as a variable-step predictor-corrector (see docs/integrators.md):
// Hermite predictor, corrector by modified Newton on a finite-difference Jacobian (column-grouped on the
// problem's sparsity pattern, core/solver/fd_jacobian.h) and a dense LU, local error
// from the predictor-corrector difference (Milne's device), start-up with backward Euler and BDF2.
#include "core/solver/integrator.h"

namespace railflex::solver {

// Options of the Park integrator beyond the common settings.
struct ParkOptions {
  double initial_step = 0;  // [s]; 0: estimated from the initial state and rate
  bool fixed_step = false;  // step with max_step throughout, no error test (convergence studies)
};

std::unique_ptr<Integrator> makeParkIntegrator(int n, RhsFunction rhs, const IntegratorSettings& settings, double t0,
                                               const Eigen::VectorXd& x0);

std::unique_ptr<Integrator> makeParkIntegrator(int n, RhsFunction rhs, const IntegratorSettings& settings, double t0,
                                               const Eigen::VectorXd& x0, const ParkOptions& options);

std::unique_ptr<Integrator> makeParkIntegrator(const OdeProblem& problem, const IntegratorSettings& settings, double t0,
                                               const Eigen::VectorXd& x0, const ParkOptions& options);

}  // namespace railflex::solver
