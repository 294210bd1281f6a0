#include "core/solver/integrator.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/solver/cvode_integrator.h"
#include "core/solver/ida_integrator.h"
#include "core/solver/park_integrator.h"

namespace railflex::solver {

std::unique_ptr<Integrator> makeIntegrator(const OdeProblem& problem, const IntegratorSettings& settings, double t0,
                                           const Eigen::VectorXd& x0) {
  const std::string& m = settings.method;
  if (m == "cvode_bdf") return makeCvodeIntegrator(problem.n, problem.rhs, settings, t0, x0);
  if (m == "park") return makeParkIntegrator(problem, settings, t0, x0, ParkOptions{});
  if (m == "ida_dense" || m == "ida_klu") {
    IdaOptions options;
    options.linear_solver = m == "ida_klu" ? IdaLinearSolver::kKlu : IdaLinearSolver::kDense;
    return makeIdaIntegrator(problem, settings, t0, x0, options);
  }
  throw InputError("", "/simulation/integrator",
                   "unknown integrator \"" + m + "\" (expected cvode_bdf, park, ida_dense or ida_klu)");
}

std::unique_ptr<Integrator> makeIntegrator(int n, RhsFunction rhs, const IntegratorSettings& settings, double t0,
                                           const Eigen::VectorXd& x0) {
  return makeIntegrator(OdeProblem{n, std::move(rhs), {}}, settings, t0, x0);
}

double fdIncrementScale(const IntegratorSettings& settings) {
  return std::max(1e-6, settings.atol / settings.rtol);
}

SparsityPattern jacobianPattern(const OdeProblem& problem) {
  if (!problem.jacobian_pattern) return SparsityPattern::dense(problem.n);
  SparsityPattern p = problem.jacobian_pattern();
  if (p.size() != problem.n) {
    throw SystemError(
        fmt::format("Jacobian sparsity pattern of size {} for a problem of {} states", p.size(), problem.n));
  }
  return p;
}

}  // namespace railflex::solver
