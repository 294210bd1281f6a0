#include "core/engine/model.h"

#include <cmath>

#include <fmt/format.h>

#include "core/base/json_file.h"
#include "core/engine/resource_check.h"
#include "core/engine/vehicle_builder.h"

namespace railflex::engine {

int findChannel(const std::vector<Channel>& channels, const std::string& path) {
  for (size_t i = 0; i < channels.size(); ++i)
    if (channels[i].path == path) return static_cast<int>(i);
  return -1;
}

std::shared_ptr<const Model> Model::load(const std::filesystem::path& file) {
  const auto document = railflex::readJsonFile(file);
  const auto issues = checkScenarioDocument(document, file.string());
  if (!issues.empty()) throw InputError(issues);
  return finalize(model::scenarioFromJson(document, file.string()));
}

std::shared_ptr<const Model> Model::finalize(const model::Scenario& scenario) {
  auto m = std::shared_ptr<Model>(new Model());
  m->scenario_ = scenario;
  m->document_ = model::toJson(scenario);

  IssueList issues(scenario.file.string());
  checkRunMemory(scenario, availableMemory(), issues);  // before the track section is built
  issues.throwIfAny();
  m->system_ = buildSystem(scenario, issues);
  issues.throwIfAny();
  m->channels_ = ChannelTable::build(*m->system_);
  return m;
}

std::string Model::stateEntryName(int i) const {
  static constexpr const char* kMotionNames[mbs::kJointMotions] = {"tx", "ty", "tz", "rz", "rx", "ry"};
  const auto& tree = system_->tree();
  const int n = tree.coordinateCount();
  if (i >= 0 && i < 2 * n) {
    const int k = i % n;
    const char* rate = i < n ? "" : " rate";
    for (int b = 0; b < tree.bodyCount(); ++b)
      for (int m = 0; m < mbs::kJointMotions; ++m)
        if (tree.coordinateIndex(b, static_cast<mbs::JointMotion>(m)) == k)
          return fmt::format("{} {}{}", tree.bodies()[b].name, kMotionNames[m], rate);
    for (size_t e = 0; e < tree.elasticBodies().size(); ++e) {
      const int offset = tree.modalOffset(static_cast<int>(e));
      if (k >= offset && k < offset + tree.elasticBodies()[e].model->modes())
        return fmt::format("{} modal coordinate w{}{}", tree.bodies()[tree.elasticBodies()[e].body].name,
                           k - offset + 1, rate);
    }
  }
  for (const auto& slot : system_->forceElements())
    if (i >= slot.state_offset && i < slot.state_offset + slot.element->stateSize())
      return fmt::format("{} state {}", slot.element->name(), i - slot.state_offset + 1);
  if (i >= system_->trackStateOffset() && i < system_->turnStateOffset())
    return fmt::format("track state {}", i - system_->trackStateOffset() + 1);
  for (size_t w = 0; w < system_->wheelsets().size(); ++w)
    if (system_->turnState(w) == i)
      return fmt::format("{} Euler turn", tree.bodies()[system_->wheelsets()[w].body].name);
  if (i == system_->speedControlState()) return "speed control integral of the speed error";
  return fmt::format("state entry {}", i);
}

void Model::checkFinite(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& channel_values) const {
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw NumericalError(t, stateEntryName(static_cast<int>(i)),
                           fmt::format("became {} (the results up to the previous sample are kept)", x[i]));
  for (Eigen::Index i = 0; i < channel_values.size(); ++i)
    if (!std::isfinite(channel_values[i]))
      throw NumericalError(
          t, channels()[static_cast<size_t>(i)].path,
          fmt::format("became {} (the results up to the previous sample are kept)", channel_values[i]));
}

ChannelWorkspace Model::makeChannelWorkspace() const {
  return {system_->makeWorkspace(), Eigen::VectorXd::Zero(system_->stateSize())};
}

void Model::evaluateChannels(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out,
                             const wheelrail::TrackRunState* run) const {
  ChannelWorkspace ws = makeChannelWorkspace();
  evaluateChannels(t, x, out, run, ws);
}

void Model::evaluateChannels(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out,
                             const wheelrail::TrackRunState* run, ChannelWorkspace& channel_ws) const {
  // A sample depends on (t, x) and the run state only, not on the samples before it.
  auto& ws = channel_ws.system;
  ws.clearCaches();
  system_->derivative(t, x, channel_ws.xdot, ws, run);
  channels_.evaluate({*system_, ws, channel_ws.xdot}, out);
}

}  // namespace railflex::engine
