#include "core/engine/model.h"

#include "core/base/json_file.h"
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
  m->system_ = buildSystem(scenario, issues);
  issues.throwIfAny();
  m->channels_ = ChannelTable::build(*m->system_);
  return m;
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
  channels_.evaluate({*system_, ws}, out);
}

}  // namespace railflex::engine
