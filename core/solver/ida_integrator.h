#pragma once
// SUNDIALS IDA: BDF of variable order 1-5 on the residual form F(t, x, x') = 0 (Brenan, Campbell,
// Petzold 1996; Hindmarsh et al., ACM TOMS 31 (2005) 363-396). An ODE x' = f(t, x) is integrated as
// F = x' - f(t, x); general (index-1) DAEs through DaeProblem. Newton matrix dF/dx + cj dF/dx' from
// column-grouped finite differences on the sparsity pattern (core/solver/fd_jacobian.h), factored by
// SUNDIALS' dense LU ("ida_dense") or by KLU on the sparse matrix ("ida_klu").
#include <vector>

#include "core/solver/integrator.h"

namespace railflex::solver {

enum class IdaLinearSolver { kDense, kKlu };

struct IdaOptions {
  IdaLinearSolver linear_solver = IdaLinearSolver::kDense;
  int max_order = 5;        // 1..5 (IDASetMaxOrd)
  double initial_step = 0;  // [s]; 0: IDA's own estimate
  // Step with settings.max_step throughout at order <= max_order (convergence studies): IDA's error
  // test is made inert (rtol = atol = 1) and Newton iterates to 1e-9; NumericalError if IDA still
  // changes the step.
  bool fixed_step = false;
  // ODE form: df/dx is reused across steps while IDA only refactors for a changed cj; it is refreshed
  // on convergence trouble (a Newton failure, or a setup IDA asks for without a cj change) and after
  // this many steps.
  int max_jacobian_age = 50;
};

std::unique_ptr<Integrator> makeIdaIntegrator(const OdeProblem& problem, const IntegratorSettings& settings, double t0,
                                              const Eigen::VectorXd& x0, const IdaOptions& options);

// F(t, x, x') into r.
using ResidualFunction =
    std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& xdot, Eigen::Ref<Eigen::VectorXd> r)>;

// A DAE F(t, x, x') = 0 with n unknowns. `jacobian_pattern`: structure of dF/dx + dF/dx' (dense when
// unset). `differential[i]`: x_i appears differentiated (IDASetId); empty: all. The initial (x0, x'0)
// must be consistent. Every Newton-matrix setup evaluates a fresh finite-difference matrix (cj enters it).
struct DaeProblem {
  int n = 0;
  ResidualFunction residual;
  std::function<SparsityPattern()> jacobian_pattern;
  std::vector<bool> differential;
};

std::unique_ptr<Integrator> makeIdaIntegrator(const DaeProblem& problem, const IntegratorSettings& settings, double t0,
                                              const Eigen::VectorXd& x0, const Eigen::VectorXd& xdot0,
                                              const IdaOptions& options);

}  // namespace railflex::solver
