#include "core/engine/run.h"

#include <chrono>
#include <cmath>

#include "core/base/disk_room.h"
#include "core/base/error.h"
#include "core/engine/recorder.h"
#include "core/engine/resource_check.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/wheelrail/elastic_track_run.h"

namespace railflex::engine {

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::Completed:
      return "completed";
    case RunStatus::Cancelled:
      return "cancelled";
    case RunStatus::Failed:
      return "failed";
  }
  return "failed";
}

RunOutcome runModel(const Model& model, const std::filesystem::path& result_file, RunObserver& observer) {
  RunOutcome outcome;
  outcome.result_file = result_file;
  checkResultFileRoom(model, result_file, roomInFolder(result_file.parent_path()));
  Recorder recorder(result_file, model, model.scenario().output.flush_interval);

  const auto started = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };

  State state;
  Eigen::VectorXd values(static_cast<Eigen::Index>(model.channels().size()));
  Progress progress;
  progress.start_time = model.startTime();
  progress.end_time = model.endTime();

  ChannelWorkspace channel_ws = model.makeChannelWorkspace();
  auto emit = [&] {
    if (auto* run = dynamic_cast<wheelrail::ElasticTrackRun*>(state.track.get())) {
      for (auto& samples = run->deformationSamples(); !samples.empty(); samples.pop_front()) {
        const auto& sample = samples.front();
        recorder.appendDeformation(sample);
        observer.onTrackDeformation(sample.t, sample.origin, sample.q);
      }
      recorder.recordTrackStats(run->stats());
    }
    model.evaluateChannels(state.t, state.x, values, state.track.get(), channel_ws);
    model.checkFinite(state.t, state.x, values);  // a NaN stops the run before it reaches the file
    recorder.append(state.t, values, state.stats);
    observer.onSample(state.t, std::span<const double>(values.data(), static_cast<size_t>(values.size())));
    progress.time = state.t;
    progress.wall_seconds = wall();
    progress.steps = state.stats.steps;
    progress.rejected_steps = state.stats.rejected_steps;
    observer.onProgress(progress);
  };

  // Sample times are computed from the index (not accumulated) so they are exact multiples.
  const double dt = model.outputInterval();
  const long last = static_cast<long>(std::floor((model.endTime() - model.startTime()) / dt + 1e-9));
  try {
    state = initialState(model, observer, &outcome.equilibrium);
    recorder.recordEquilibrium(outcome.equilibrium);
    const bool cancelled = outcome.equilibrium.cancelled;  // stopped during the static equilibrium
    if (cancelled) outcome.status = RunStatus::Cancelled;
    if (!cancelled) emit();
    for (long i = 1; i <= last + 1 && !cancelled; ++i) {
      const double target = i <= last ? model.startTime() + i * dt : model.endTime();
      if (target <= state.t) break;  // end time is a sample already
      if (advance(model, state, target, observer) == AdvanceStatus::Stopped) {
        outcome.status = RunStatus::Cancelled;
        break;
      }
      emit();
    }
  } catch (const NumericalError& e) {
    outcome.status = RunStatus::Failed;
    outcome.message = e.what();
  } catch (const SystemError& e) {  // the result file cannot be written (a full disk): the file says so if it can
    recorder.abandon(e.what(), state.stats, wall());
    throw;
  }
  outcome.wall_seconds = wall();
  recorder.finish(toString(outcome.status), outcome.message, state.stats, outcome.wall_seconds);
  outcome.samples = recorder.samples();
  return outcome;
}

}  // namespace railflex::engine
