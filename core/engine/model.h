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
#include "core/mbs/system.h"
#include "core/model/scenario.h"

namespace railflex::engine {

class Model {
 public:
  // Validates cross-references and compiles the scenario; throws InputError.
  static std::shared_ptr<const Model> finalize(const model::Scenario& scenario);
  // Reads, checks (every problem of the file at once) and finalizes a scenario file.
  static std::shared_ptr<const Model> load(const std::filesystem::path& file);

  const model::Scenario& scenario() const { return scenario_; }
  const nlohmann::json& scenarioDocument() const { return document_; }
  const mbs::System& system() const { return *system_; }
  const std::vector<Channel>& channels() const { return channels_; }

  double startTime() const { return 0.0; }
  double endTime() const { return scenario_.simulation.end_time; }
  double outputInterval() const { return 1.0 / scenario_.simulation.output_rate; }

  // Values of every channel (in channels() order) at state x; `out` must have channels().size().
  void evaluateChannels(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out) const;
  // The same with the run's elastic track state (the rails as the run has them; without it the elastic
  // track is at its initial static deflection).
  void evaluateChannels(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out,
                        const std::shared_ptr<mbs::ElasticTrackRun>& elastic_run) const;

 private:
  Model() = default;
  model::Scenario scenario_;
  nlohmann::json document_;
  std::shared_ptr<const mbs::System> system_;
  std::vector<Channel> channels_;
};

}  // namespace railflex::engine
