#pragma once
// The start in equilibrium (docs/methods/equilibrium.md): with simulation.initial_state "equilibrium" the run
// starts from the vehicle's steady rolling equilibrium on its track, found before the first step. The
// equations are EquilibriumProblem's (equilibrium_problem.h: all accelerations and state rates vanish at the
// steady velocities); they are solved by Newton's method on a finite-difference Jacobian
// (core/solver/fd_jacobian.h) with a step limit and a backtracking line search, and, where Newton does not
// converge (contact kinks, a start far away), by dynamic relaxation: the motion of the unknowns with
// artificial damping integrated until it settles, then Newton again. The elastic track (its state outside
// the state vector) is set to its static deflection under the equilibrium's wheel forces, and the vehicle
// solved again, until both agree. Every track model composes: rigid (nothing to solve), massless and
// inertial (their rail displacements are unknowns), elastic (the alternation).
#include <string>
#include <vector>

#include "core/base/monitor.h"

namespace railflex::engine {

class Model;
struct State;

struct EquilibriumReport {
  bool solved = false;
  bool cancelled = false;  // the monitor asked to stop: the state is as given
  int unknowns = 0;
  int newton_iterations = 0;      // accepted Newton steps, all passes
  long evaluations = 0;           // right-hand side evaluations
  double relaxation_time = 0;     // pseudo-time of the dynamic relaxation [s]; 0: Newton alone
  int track_updates = 0;          // elastic track: static deflections under the equilibrium's wheel forces
  double residual = 0;            // largest residual over its tolerance at the end (<= 1: settled)
  double seconds = 0;             // wall time
  std::string method;             // "newton", "relaxation + newton"
  std::vector<std::string> held;  // coordinates held at their given values, with the reason

  // One line: "equilibrium: 15 unknowns, newton, 4 iterations, 68 evaluations, residual 0.02, 0.01 s".
  std::string summary() const;
};

// Settings of the solve: the defaults are a run's (tests take the fallback alone, Newton off).
struct EquilibriumOptions {
  int newton_iterations = 40;             // per Newton pass; 0: straight to the dynamic relaxation
  int relaxation_newton_iterations = 12;  // the Newton attempt after each 0.25 s of relaxation; 0: none
  double relaxation_time = 10;            // pseudo-time of the dynamic relaxation at most [s]
};

// Moves `state` (the given state of `model` at its start time, engine::givenState) to the equilibrium.
// Throws NumericalError at the start time naming the state entries that did not settle, their residuals and
// what to do, when none is found. Reports progress (phase Equilibrium) to `monitor` and polls it between
// iterations: a stop request returns with `cancelled` and the state as given.
EquilibriumReport solveEquilibrium(const Model& model, State& state, Monitor& monitor,
                                   const EquilibriumOptions& options = {});

}  // namespace railflex::engine
