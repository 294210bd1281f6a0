#include "core/engine/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/solver/integrator.h"
#include "core/solver/park_integrator.h"
#include "core/solver/sparsity_detection.h"

namespace railflex::engine {

namespace {

// Elastic track (docs/track.md 9.5): the vehicle integrator is Park's method at the track's fixed step, in
// lockstep with TrackNewmark; its end time is the last whole step at or after the model's end time.
std::unique_ptr<solver::Integrator> makeLockstepIntegrator(const Model& model, const State& state,
                                                           solver::RhsFunction rhs) {
  const auto& sim = model.scenario().simulation;
  const double h = state.workspace->elastic_run->step();
  const double steps = std::ceil((model.endTime() - model.startTime()) / h - 1e-9);
  solver::IntegratorSettings settings{"park", sim.rtol, sim.atol, h, model.startTime() + steps * h};
  solver::ParkOptions options;
  options.fixed_step = true;
  return solver::makeParkIntegrator(model.system().stateSize(), std::move(rhs), settings, state.t, state.x, options);
}

// Closes the open track step with the contact forces at the integrator's new time, or (before the first
// step) takes the initial forces; then opens the next step.
void stepElasticTrack(const mbs::System& system, solver::Integrator& integrator, mbs::SystemWorkspace& ws,
                      Eigen::VectorXd& x, Eigen::VectorXd& xdot, Eigen::VectorXd& forces,
                      std::vector<double>& s_contact) {
  auto& run = *ws.elastic_run;
  const double t = integrator.time();
  integrator.interpolate(t, x);
  system.derivative(t, x, xdot, ws);
  system.elasticContactForces(ws, forces);
  if (run.stepOpen())
    run.finishStep(forces);
  else
    run.setInitialForces(forces);
  system.derivative(t, x, xdot, ws);  // between steps: the rails of the finished step under the wheels
  system.elasticContactPositions(ws, run.step(), s_contact);
  run.beginStep(t, s_contact);
}

}  // namespace

AdvanceStatus advance(const Model& model, State& state, double until, Monitor& monitor) {
  until = std::min(until, model.endTime());
  const mbs::System* system = &model.system();
  const bool elastic = system->hasElasticTrack();
  if (!state.integrator) {
    const auto& sim = model.scenario().simulation;
    solver::IntegratorSettings settings{sim.integrator, sim.rtol, sim.atol, sim.max_step, model.endTime()};
    if (!state.workspace) state.workspace = std::make_shared<mbs::SystemWorkspace>(system->makeWorkspace());
    if (elastic && !state.workspace->elastic_run) state.workspace->elastic_run = system->makeElasticTrackRun();
    mbs::SystemWorkspace* ws = state.workspace.get();
    auto rhs = [system, ws](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
      system->derivative(t, x, xdot, *ws);
    };
    // The sparse IDA factors the Newton matrix on the Jacobian's pattern, probed at the start (a vehicle:
    // n + 1 evaluations per probe state, milliseconds); the dense methods take df/dx as dense.
    solver::OdeProblem problem{system->stateSize(), rhs, {}};
    if (sim.integrator == "ida_klu") {
      const double t0 = state.t;
      const Eigen::VectorXd x0 = state.x;
      problem.jacobian_pattern = [rhs, t0, x0, n = problem.n] { return solver::detectSparsity(n, rhs, t0, x0); };
    }
    state.integrator = elastic ? makeLockstepIntegrator(model, state, rhs)
                               : solver::makeIntegrator(problem, settings, state.t, state.x);
  }
  auto& integrator = *state.integrator;
  Eigen::VectorXd x, xdot, forces;
  std::vector<double> s_contact;
  if (elastic) xdot.resize(system->stateSize());
  // The integrator may already be past `until` (it steps freely; output is interpolated).
  while (integrator.time() < until) {
    monitor.waitWhilePaused();
    if (monitor.stopRequested()) {
      state.stats = integrator.stats();
      return AdvanceStatus::Stopped;
    }
    if (elastic) stepElasticTrack(*system, integrator, *state.workspace, x, xdot, forces, s_contact);
    integrator.step();
  }
  integrator.interpolate(until, state.x);
  state.t = until;
  state.stats = integrator.stats();
  return AdvanceStatus::Reached;
}

}  // namespace railflex::engine
