#pragma once
// Time integrators of first-order systems x' = f(t, x). The engine drives them one internal step at
// a time (so it can poll pause / stop between steps) and samples the output by interpolation, so the
// output rate is independent of the step.
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/solver/solver_stats.h"
#include "core/solver/sparsity.h"

namespace railflex::solver {

using RhsFunction =
    std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot)>;

// The problem x' = f(t, x) with n states. `jacobian_pattern`, when set, returns the structural
// sparsity of df/dx (called once, when the integrator is created); without it df/dx is taken as dense.
// The Park and IDA integrators form their finite-difference Jacobians on it with column grouping
// (core/solver/fd_jacobian.h), and "ida_klu" factors the sparse Newton matrix.
struct OdeProblem {
  int n = 0;
  RhsFunction rhs;
  std::function<SparsityPattern()> jacobian_pattern;
};

struct IntegratorSettings {
  std::string method = "cvode_bdf";
  double rtol = 1e-6;
  double atol = 1e-9;
  double max_step = 0.01;
  double end_time = 1.0;  // never step beyond it
  // The start is at rest (a static equilibrium, core/engine/equilibrium.h): CVODE then takes a first step of
  // at most 1 us and detects its stability limit (docs/integrators.md, "A start at rest"); the others ignore it.
  bool quiet_start = false;
};

// A change of the state's coordinates between two steps (the Euler approach of an elastic wheelset,
// core/wheelrail/euler_remap.h), applied in place to a state (`rate` false) or a rate vector (`rate` true).
// It must be affine on states with its linear part on rates, so that the history stays a trajectory of the
// same equations in the new coordinates.
using StateMap = std::function<void(Eigen::Ref<Eigen::VectorXd> v, bool rate)>;

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Takes one internal step (not beyond the end time); returns the time reached.
  // Throws NumericalError when the step cannot be taken.
  virtual double step() = 0;
  // State at time t inside the last step (t in [previous step time, time()]).
  virtual void interpolate(double t, Eigen::VectorXd& x) const = 0;
  virtual double time() const = 0;
  virtual SolverStats stats() const = 0;
  // The length of the step the next step() tries first [s].
  virtual double nextStep() const = 0;
  // Applies `map` to every state and rate the integrator keeps (its history), so that it goes on in the new
  // coordinates. False when the method keeps a history it does not expose (the SUNDIALS integrators).
  virtual bool remapHistory(const StateMap& /*map*/) { return false; }
};

// Creates the integrator `settings.method` ("cvode_bdf", "park", "ida_dense", "ida_klu") for the
// problem starting at (t0, x0). Throws InputError for an unknown method.
std::unique_ptr<Integrator> makeIntegrator(const OdeProblem& problem, const IntegratorSettings& settings, double t0,
                                           const Eigen::VectorXd& x0);
// Same, with a dense Jacobian pattern.
std::unique_ptr<Integrator> makeIntegrator(int n, RhsFunction rhs, const IntegratorSettings& settings, double t0,
                                           const Eigen::VectorXd& x0);

// Floor of the finite-difference increment's scale (FdJacobian min_scale): atol / rtol, the size below
// which a component is noise to the error control, but at least 1e-6.
double fdIncrementScale(const IntegratorSettings& settings);

// The problem's Jacobian pattern (dense when it has none), checked against its size.
SparsityPattern jacobianPattern(const OdeProblem& problem);

}  // namespace railflex::solver
