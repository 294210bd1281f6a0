#pragma once
// The finalized model: the immutable, compiled form of a scenario that the engine integrates.
// Built once by finalize(); shared read-only by the engine thread, the GUI and the recorder.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/engine/channel.h"
#include "core/engine/channel_table.h"
#include "core/model/scenario.h"
#include "core/wheelrail/rail_vehicle_system.h"

namespace railflex::engine {

// Scratch of the channel evaluation: the system evaluated at the sample (not shared with the integrator).
struct ChannelWorkspace {
  wheelrail::RailVehicleWorkspace system;
  Eigen::VectorXd xdot;
};

class Model {
 public:
  // Validates cross-references and compiles the scenario; throws InputError.
  static std::shared_ptr<const Model> finalize(const model::Scenario& scenario);
  // Reads, checks (every problem of the file at once) and finalizes a scenario file.
  static std::shared_ptr<const Model> load(const std::filesystem::path& file);

  const model::Scenario& scenario() const { return scenario_; }
  const nlohmann::json& scenarioDocument() const { return document_; }
  const wheelrail::RailVehicleSystem& system() const { return *system_; }
  const std::vector<Channel>& channels() const { return channels_.channels(); }

  double startTime() const { return 0.0; }
  double endTime() const { return scenario_.simulation.end_time; }
  double outputInterval() const { return 1.0 / scenario_.simulation.output_rate; }

  // Values of every channel (in channels() order) at state x with the track model's run state (the rails as
  // the run has them; null: none, the elastic track at its initial static deflection); `out` must have
  // channels().size(). `ws` is the scratch of the evaluation (makeChannelWorkspace), reused sample to sample.
  void evaluateChannels(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out, const wheelrail::TrackRunState* run,
                        ChannelWorkspace& ws) const;
  // The same with a workspace of its own (one-off evaluations: snapshots, tests).
  void evaluateChannels(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out,
                        const wheelrail::TrackRunState* run = nullptr) const;
  ChannelWorkspace makeChannelWorkspace() const;

  // What state entry i is ("wheelset1 rx rate", "wheelset1 modal coordinate w3", "damper1 state 1",
  // "track state 4"), for messages.
  std::string stateEntryName(int i) const;
  // Throws NumericalError at t naming the first state entry or channel that is NaN or infinite.
  void checkFinite(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& channel_values) const;

 private:
  Model() = default;
  model::Scenario scenario_;
  nlohmann::json document_;
  std::shared_ptr<const wheelrail::RailVehicleSystem> system_;
  ChannelTable channels_;
};

}  // namespace railflex::engine
