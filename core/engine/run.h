#pragma once
// A complete run: integrate to the end time, sample the channels at the output rate, record them in
// the HDF5 result file as the run goes, report each sample to the monitor.
#include <filesystem>
#include <span>
#include <string>

#include <Eigen/Core>

#include "core/base/monitor.h"
#include "core/engine/equilibrium.h"
#include "core/engine/model.h"

namespace railflex::engine {

enum class RunStatus { Completed, Cancelled, Failed };
const char* toString(RunStatus status);

// Receives every output sample (values in Model::channels() order), on the engine thread.
class RunObserver : public Monitor {
 public:
  virtual void onSample(double t, std::span<const double> values) { (void)t, (void)values; }
  // Elastic track: each deformation sample (docs/results.md), on the engine thread before the channel sample
  // it precedes: the track DOFs q (track::ElasticTrack numbering) with the section starting at route s = origin.
  virtual void onTrackDeformation(double t, double origin, const Eigen::VectorXd& q) { (void)t, (void)origin, (void)q; }
};

struct RunOutcome {
  RunStatus status = RunStatus::Completed;
  std::filesystem::path result_file;
  std::string message;  // failure reason, empty otherwise
  long samples = 0;
  double wall_seconds = 0;
  EquilibriumReport equilibrium;  // simulation.initial_state "equilibrium": the static solve before the first step
};

// Runs the model, writing `result_file` (created or replaced): first the initial state (the static
// equilibrium, when the scenario asks for it: its progress goes to the observer, a stop request during it
// cancels the run), then the integration. A NumericalError during either is caught: the file keeps what was
// computed, says "failed" and the outcome carries the message.
// Throws SystemError when the result file cannot be created (before anything is computed).
RunOutcome runModel(const Model& model, const std::filesystem::path& result_file, RunObserver& observer);

}  // namespace railflex::engine
