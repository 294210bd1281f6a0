#include "core/engine/state.h"

#include "core/engine/equilibrium.h"
#include "core/engine/model.h"
#include "core/solver/integrator.h"

namespace railflex::engine {

State::State() = default;
State::State(State&&) noexcept = default;
State& State::operator=(State&&) noexcept = default;
State::~State() = default;

State givenState(const Model& model) {
  State s;
  s.t = model.startTime();
  s.x = model.system().initialState();
  // A track model with its own state (the elastic track, factorized once here): channels at t = 0 see it.
  s.track = model.system().makeTrackRunState();
  return s;
}

State initialState(const Model& model, Monitor& monitor, EquilibriumReport* report) {
  State s = givenState(model);
  if (model.scenario().simulation.initial_state == "equilibrium") {
    auto r = solveEquilibrium(model, s, monitor);
    if (report) *report = std::move(r);
  }
  return s;
}

State initialState(const Model& model) {
  Monitor none;
  return initialState(model, none);
}

}  // namespace railflex::engine
