#pragma once
// Integrator statistics: stored in the result file and shown in progress reports.
namespace railflex::solver {

struct SolverStats {
  long steps = 0;
  long rejected_steps = 0;  // error-test failures
  long newton_iterations = 0;
  long newton_failures = 0;
  // Park, fixed step: Newton iterations accepted at the run's tolerance (stalled short of the strict one).
  long newton_floor_accepts = 0;
  // Park, fixed step: steps whose Newton iteration failed and that were covered by smaller steps instead.
  long split_steps = 0;
  long rhs_evaluations = 0;           // right-hand side / residual evaluations, including the Jacobians'
  long jacobian_rhs_evaluations = 0;  // of those, the finite-difference Jacobians'
  long jacobian_evaluations = 0;
  long factorizations = 0;
  double last_step = 0;  // [s]
  // Wall time per part [s]. rhs_seconds and solver_seconds are disjoint and add up to the time in the
  // integrator; jacobian_seconds and linear_solver_seconds are parts of solver_seconds.
  double rhs_seconds = 0;            // in right-hand side / residual evaluations (also the Jacobians')
  double solver_seconds = 0;         // in the integrator outside the right-hand side
  double jacobian_seconds = 0;       // forming Jacobians and Newton matrices, outside the right-hand side
  double linear_solver_seconds = 0;  // factorizations and linear solves
};

}  // namespace railflex::solver
