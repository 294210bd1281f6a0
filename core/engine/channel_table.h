#pragma once
// The output channels of a model as one table, built at finalize: each group of rows {path, unit,
// description} comes with the evaluator that fills it from one evaluation of the system (docs/results.md
// lists the channels). Evaluating writes into the caller's vector; nothing is allocated per sample.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/engine/channel.h"
#include "core/wheelrail/rail_vehicle_system.h"

namespace railflex::engine {

// What the evaluators read: the system, its workspace evaluated at the sample and the state's rates there.
struct ChannelSample {
  const wheelrail::RailVehicleSystem& system;
  const wheelrail::RailVehicleWorkspace& ws;
  const Eigen::VectorXd& xdot;
};

class ChannelTable {
 public:
  // Writes one value per channel of its group, in the group's order.
  using Evaluator = std::function<void(const ChannelSample& sample, std::span<double> out)>;

  // The table of every channel of `system`.
  static ChannelTable build(const wheelrail::RailVehicleSystem& system);

  void add(std::vector<Channel> group, Evaluator evaluator);
  const std::vector<Channel>& channels() const { return channels_; }
  // `out` must have channels().size() entries.
  void evaluate(const ChannelSample& sample, Eigen::VectorXd& out) const;

 private:
  struct Group {
    size_t first = 0, count = 0;
    Evaluator evaluate;
  };
  std::vector<Channel> channels_;
  std::vector<Group> groups_;
};

}  // namespace railflex::engine
