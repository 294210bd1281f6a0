#include "core/engine/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/solver/integrator.h"
#include "core/solver/park_integrator.h"
#include "core/solver/sparsity_detection.h"

namespace railflex::engine {

namespace {

// The step-size collapse check: every kStallWindow steps, the rate of the window projects the steps still
// needed to the end time; two windows in a row that project more than kStallSteps stop the run. A
// legitimate stiff run takes 10^4-10^5 steps per simulated second, so a run that needs 5e7 more steps has
// met an absurd input (a spin of 1e18 rad/s, a body 1e12 m away) or an unresolvable stiffness.
constexpr long kStallWindow = 20000;
constexpr double kStallSteps = 5e7;

void watchProgress(const Model& model, const solver::Integrator& integrator, StallWatch& watch) {
  const auto stats = integrator.stats();
  if (stats.steps - watch.steps < kStallWindow) return;
  const double t = integrator.time();
  const double advanced = t - watch.t;
  const double steps = static_cast<double>(stats.steps - watch.steps);
  const double projected = advanced > 0 ? steps * (model.endTime() - t) / advanced : HUGE_VAL;
  watch.strikes = projected > kStallSteps ? watch.strikes + 1 : 0;
  watch.steps = stats.steps;
  watch.t = t;
  if (watch.strikes >= 2)
    throw NumericalError(t, "integrator",
                         fmt::format("the step size has collapsed: the last {:.0f} steps advanced the run by {:.3g} s "
                                     "(last step {:.3g} s), so it would need about {:.2g} more steps to reach {} s. "
                                     "Look for an absurd value in the scenario (an initial velocity or spin, a "
                                     "position or attachment far away, a stiffness) or a much too small max_step",
                                     steps, advanced, stats.last_step, projected, model.endTime()));
}

// A track model with a periodic update (the elastic track, docs/track.md 9.5): the vehicle integrator is
// Park's method at the update's fixed step, in lockstep with it; its end time is the last whole step at or
// after the model's end time.
std::unique_ptr<solver::Integrator> makeLockstepIntegrator(const Model& model, const State& state,
                                                           solver::RhsFunction rhs) {
  const auto& sim = model.scenario().simulation;
  const double h = model.system().updatePeriod();
  const double steps = std::ceil((model.endTime() - model.startTime()) / h - 1e-9);
  solver::IntegratorSettings settings{"park", sim.rtol, sim.atol, h, model.startTime() + steps * h};
  solver::ParkOptions options;
  options.fixed_step = true;
  return solver::makeParkIntegrator(model.system().stateSize(), std::move(rhs), settings, state.t, state.x, options);
}

// The Euler wheelsets' remap before a step (core/wheelrail/euler_remap.h): every state and rate the
// integrator keeps goes to the frame turned back by the rotation of the step it is about to take.
void remapEulerWheelsets(const wheelrail::RailVehicleSystem& system, solver::Integrator& integrator,
                         wheelrail::RailVehicleWorkspace& ws, Eigen::VectorXd& x) {
  const auto& remap = system.eulerRemap();
  integrator.interpolate(integrator.time(), x);
  remap.plan(x, integrator.nextStep(), ws.remap);
  auto map = [&remap, &ws](Eigen::Ref<Eigen::VectorXd> v, bool rate) { remap.apply(v, rate, ws.remap); };
  if (!integrator.remapHistory(map))
    throw SystemError("the Euler approach needs an integrator whose history it can turn (park)");
}

}  // namespace

AdvanceStatus advance(const Model& model, State& state, double until, Monitor& monitor) {
  until = std::min(until, model.endTime());
  const wheelrail::RailVehicleSystem* system = &model.system();
  const bool periodic = system->updatePeriod() > 0;
  if (periodic && !state.track) state.track = system->makeTrackRunState();
  if (!state.integrator) {
    const auto& sim = model.scenario().simulation;
    solver::IntegratorSettings settings{sim.integrator, sim.rtol,        sim.atol,
                                        sim.max_step,   model.endTime(), sim.initial_state == "equilibrium"};
    if (!state.workspace) state.workspace = std::make_unique<wheelrail::RailVehicleWorkspace>(system->makeWorkspace());
    wheelrail::RailVehicleWorkspace* ws = state.workspace.get();
    const wheelrail::TrackRunState* run = state.track.get();
    auto rhs = [system, ws, run](double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> xdot) { system->derivative(t, x, xdot, *ws, run); };
    // The sparse IDA factors the Newton matrix on the Jacobian's pattern, probed at the start (a vehicle:
    // n + 1 evaluations per probe state, milliseconds); the dense methods take df/dx as dense.
    solver::OdeProblem problem{system->stateSize(), rhs, {}};
    if (sim.integrator == "ida_klu") {
      const double t0 = state.t;
      const Eigen::VectorXd x0 = state.x;
      problem.jacobian_pattern = [rhs, t0, x0, n = problem.n] { return solver::detectSparsity(n, rhs, t0, x0); };
    }
    state.integrator = periodic ? makeLockstepIntegrator(model, state, rhs)
                                : solver::makeIntegrator(problem, settings, state.t, state.x);
  }
  auto& integrator = *state.integrator;
  Eigen::VectorXd x;
  // The integrator may already be past `until` (it steps freely; output is interpolated).
  while (integrator.time() < until) {
    monitor.waitWhilePaused();
    if (monitor.stopRequested()) {
      state.stats = integrator.stats();
      return AdvanceStatus::Stopped;
    }
    if (!system->eulerRemap().empty()) remapEulerWheelsets(*system, integrator, *state.workspace, x);
    if (periodic) {
      const double t = integrator.time();
      integrator.interpolate(t, x);
      system->periodicUpdate(t, x, *state.track, *state.workspace);
    }
    integrator.step();
    watchProgress(model, integrator, state.stall);
  }
  integrator.interpolate(until, state.x);
  state.t = until;
  state.stats = integrator.stats();
  return AdvanceStatus::Reached;
}

}  // namespace railflex::engine
