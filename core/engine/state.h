#pragma once
// The state of a run: everything that changes in time. Separate from the immutable Model.
#include <memory>

#include <Eigen/Core>

#include "core/mbs/system.h"
#include "core/solver/solver_stats.h"

namespace railflex::solver {
class Integrator;
}

namespace railflex::engine {

struct State {
  double t = 0;
  Eigen::VectorXd x;          // system state (positions and velocities)
  solver::SolverStats stats;  // cumulative integrator statistics
  // Integrator history (multistep memory). Not copied by value: a snapshot for display copies
  // t and x only; advance() creates it on first use.
  std::shared_ptr<solver::Integrator> integrator;
  // Scratch of the force evaluations, allocated once with the integrator; with the elastic track it also
  // holds the track's state (workspace->elastic_run), created by initialState.
  std::shared_ptr<mbs::SystemWorkspace> workspace;
};

// Initial state of a finalized model.
State initialState(const class Model& model);

}  // namespace railflex::engine
