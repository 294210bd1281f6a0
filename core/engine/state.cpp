#include "core/engine/state.h"

#include "core/engine/model.h"

namespace railflex::engine {

State initialState(const Model& model) {
  State s;
  s.t = model.startTime();
  s.x = model.system().initialState();
  if (model.system().hasElasticTrack()) {
    // The elastic track's state lives with the run (factorized once here); channels at t = 0 already see it.
    s.workspace = std::make_shared<mbs::SystemWorkspace>(model.system().makeWorkspace());
    s.workspace->elastic_run = model.system().makeElasticTrackRun();
  }
  return s;
}

}  // namespace railflex::engine
