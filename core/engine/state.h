#pragma once
// The state of a run: everything that changes in time, separate from the immutable Model. Move-only, so
// that it is never copied by accident; snapshot() gives the copy a display needs (t, x and the solver
// statistics), which shares nothing with the running integrator.
#include <memory>

#include <Eigen/Core>

#include "core/base/monitor.h"
#include "core/solver/solver_stats.h"
#include "core/wheelrail/rail_vehicle_system.h"

namespace railflex::solver {
class Integrator;
}

namespace railflex::engine {

// Watches the integrator's progress over windows of steps (simulation.cpp): a run whose step size has
// collapsed stops instead of running for days.
struct StallWatch {
  long steps = 0;   // integrator steps at the start of the window
  double t = 0;     // simulated time there [s]
  int strikes = 0;  // windows in a row that projected too many steps
};

struct StateSnapshot {
  double t = 0;
  Eigen::VectorXd x;
  solver::SolverStats stats;
};

struct State {
  State();
  State(State&&) noexcept;
  State& operator=(State&&) noexcept;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State();

  double t = 0;
  Eigen::VectorXd x;          // system state (positions and velocities, track states)
  solver::SolverStats stats;  // cumulative integrator statistics
  // The track model's own state (the elastic track's FE state), advanced by the periodic update; null when
  // the track model has none.
  std::unique_ptr<wheelrail::TrackRunState> track;
  // Integrator history (multistep memory); advance() creates it on first use.
  std::unique_ptr<solver::Integrator> integrator;
  // Scratch of the integrator's evaluations (recomputable; allocated once with the integrator).
  std::unique_ptr<wheelrail::RailVehicleWorkspace> workspace;
  StallWatch stall;

  StateSnapshot snapshot() const { return {t, x, stats}; }
};

struct EquilibriumReport;

// The state the scenario writes at the start time (wheelsets resting under their own weight, bodies where
// they are placed, joints at their initial values).
State givenState(const class Model& model);
// The state a run starts from: with simulation.initial_state "equilibrium" the steady rolling equilibrium
// (core/engine/equilibrium.h: throws NumericalError when there is none, reports its progress to `monitor`,
// returns the given state when the monitor asks to stop, `report` says which), else the given state.
State initialState(const class Model& model, Monitor& monitor, EquilibriumReport* report = nullptr);
State initialState(const class Model& model);

}  // namespace railflex::engine
