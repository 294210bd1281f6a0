#include "core/engine/model.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/engine/vehicle_builder.h"
#include "core/fe/assembly.h"
#include "core/model/json_file.h"

namespace railflex::engine {

int findChannel(const std::vector<Channel>& channels, const std::string& path) {
  for (size_t i = 0; i < channels.size(); ++i)
    if (channels[i].path == path) return static_cast<int>(i);
  return -1;
}

namespace {

struct ChannelDef {
  const char* name;
  const char* unit;
  const char* description;
};

// Body channels are relative to the track: the local track frame at the body's projected s.
constexpr ChannelDef kBodyChannels[] = {
    {"x", "m", "distance along the track (projected s)"},
    {"y", "m", "lateral displacement from the centre line in the track plane, positive left"},
    {"z", "m", "height of the centre of mass above the track plane"},
    {"yaw", "rad", "yaw angle relative to the track heading"},
    {"roll", "rad", "roll angle relative to the track plane (cant)"},
    {"pitch", "rad", "rotation angle about the axle"},
    {"vx", "m/s", "forward velocity (along the track)"},
    {"vy", "m/s", "lateral velocity (track axes)"},
    {"vz", "m/s", "vertical velocity (track axes)"},
    {"spin_rate", "rad/s", "angular velocity about the axle"},
};

constexpr ChannelDef kRailChannels[] = {
    {"y", "m", "lateral rail displacement under the contact by the track model (track axes)"},
    {"z", "m", "vertical rail displacement under the contact by the track model (track axes)"},
    {"fy", "N", "lateral force of the wheel on the rail (track axes)"},
    {"fz", "N", "vertical force of the wheel on the rail (track axes, negative pushes down)"},
};

constexpr ChannelDef kContactChannels[] = {
    {"fn", "N", "normal force"},
    {"fx", "N", "longitudinal creep force on the wheel"},
    {"fy", "N", "lateral creep force on the wheel (contact plane)"},
    {"mz", "N m", "spin creep moment on the wheel"},
    {"creepage_longitudinal", "", "longitudinal creepage"},
    {"creepage_lateral", "", "lateral creepage"},
    {"spin", "1/m", "spin creepage"},
    {"rolling_radius", "m", "rolling radius"},
    {"approach", "m", "normal approach (penetration)"},
    {"a", "m", "contact ellipse semi-axis, rolling direction"},
    {"b", "m", "contact ellipse semi-axis, lateral"},
    {"p_max", "Pa", "maximum contact pressure"},
    {"y", "m", "lateral position of the contact point in the track frame"},
};
constexpr int kBodyChannelCount = sizeof(kBodyChannels) / sizeof(kBodyChannels[0]);
constexpr int kContactChannelCount = sizeof(kContactChannels) / sizeof(kContactChannels[0]);
constexpr int kRailChannelCount = sizeof(kRailChannels) / sizeof(kRailChannels[0]);
constexpr const char* kSideNames[] = {"left", "right"};

constexpr ChannelDef kPoseChannels[] = {
    {"dy", "m", "elastic lateral shift of the wheel profile at the contact section"},
    {"dz", "m", "elastic vertical shift of the wheel profile at the contact section"},
    {"droll", "rad", "elastic roll of the wheel profile at the contact section"},
};
constexpr const char* kAxisNames[] = {"ux", "uy", "uz"};

// Channels of an elastic wheelset (docs/results.md): modal coordinates, the profile pose per wheel, the
// elastic displacement of each interface (journals) and control node, von Mises stress where available.
void addElasticChannels(const wheelrail::RailVehicleSystem& sys, size_t i, std::vector<Channel>& channels) {
  const auto& w = sys.wheelsets()[i];
  const int e = sys.tree().elasticIndex(w.body);
  if (e < 0) return;
  const auto& name = sys.tree().bodies()[w.body].name;
  const auto& eb = sys.tree().elasticBodies()[static_cast<size_t>(e)];
  for (int m = 0; m < eb.model->modes(); ++m)
    channels.push_back({fmt::format("/{}/elastic/modes/w{}", name, m + 1), "m kg^0.5",
                        fmt::format("modal coordinate of mode {} ({:.1f} Hz)", m + 1,
                                    eb.model->data().omega[m] / (2 * std::numbers::pi))});
  for (const char* side : kSideNames)
    for (const auto& c : kPoseChannels)
      channels.push_back({fmt::format("/{}/elastic/{}/{}", name, side, c.name), c.unit,
                          fmt::format("{} wheel: {}", side, c.description)});
  for (const auto& f : eb.interfaces)
    for (const char* axis : kAxisNames)
      channels.push_back({fmt::format("/{}/elastic/{}/{}", name, f.name, axis), "m",
                          fmt::format("elastic displacement of interface {} along body {}", f.name, axis + 1)});
  for (const auto& c : w.control_nodes) {
    for (const char* axis : kAxisNames)
      channels.push_back(
          {fmt::format("/{}/elastic/{}/{}", name, c.name, axis), "m",
           fmt::format("elastic displacement of control node {} (node {}) along body {}", c.name, c.node, axis + 1)});
    if (c.stress.cols() > 0)
      channels.push_back({fmt::format("/{}/elastic/{}/von_mises", name, c.name), "Pa",
                          fmt::format("von Mises stress at control node {} (node {})", c.name, c.node)});
  }
}

void evaluateElasticChannels(const wheelrail::RailVehicleSystem& sys, size_t i, const wheelrail::RailVehicleWorkspace& ws,
                             Eigen::VectorXd& out,
                             int& k) {
  const auto& w = sys.wheelsets()[i];
  const int e = sys.tree().elasticIndex(w.body);
  if (e < 0) return;
  const auto& eb = sys.tree().elasticBodies()[static_cast<size_t>(e)];
  const int nm = eb.model->modes();
  const auto q = ws.mbs.tree.elastic[static_cast<size_t>(e)].q.tail(nm);
  for (int m = 0; m < nm; ++m) out[k++] = q[m];
  for (int side = 0; side < 2; ++side)
    for (int c = 0; c < 3; ++c) out[k++] = ws.wheel_poses[2 * i + static_cast<size_t>(side)].pose[c];
  for (const auto& f : eb.interfaces) {
    const Eigen::Vector3d u = f.H_t * q;
    for (int c = 0; c < 3; ++c) out[k++] = u[c];
  }
  for (const auto& c : w.control_nodes) {
    const Eigen::Vector3d u = eb.model->data().H.middleRows(3 * c.node, 3) * q;
    for (int d = 0; d < 3; ++d) out[k++] = u[d];
    if (c.stress.cols() > 0) out[k++] = fe::vonMises((c.stress * q).transpose());
  }
}

}  // namespace

std::shared_ptr<const Model> Model::load(const std::filesystem::path& file) {
  const auto document = model::readJsonFile(file);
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
  const auto& sys = *m->system_;
  for (const auto& ws : sys.wheelsets()) {
    const auto& name = sys.tree().bodies()[ws.body].name;
    for (const auto& c : kBodyChannels)
      m->channels_.push_back({fmt::format("/{}/{}", name, c.name), c.unit, c.description});
    for (const char* side : kSideNames)
      for (const auto& c : kContactChannels)
        m->channels_.push_back({fmt::format("/{}/contact/{}/{}", name, side, c.name), c.unit,
                                fmt::format("{} wheel: {}", side, c.description)});
    for (const char* side : kSideNames)
      for (const auto& c : kRailChannels)
        m->channels_.push_back({fmt::format("/{}/rail/{}/{}", name, side, c.name), c.unit,
                                fmt::format("{} rail: {}", side, c.description)});
    addElasticChannels(sys, static_cast<size_t>(&ws - sys.wheelsets().data()), m->channels_);
  }
  for (int b = static_cast<int>(sys.wheelsets().size()); b < sys.tree().bodyCount(); ++b)
    for (const auto& c : kBodyChannels)
      if (std::string(c.name) != "spin_rate")
        m->channels_.push_back({fmt::format("/{}/{}", sys.tree().bodies()[b].name, c.name), c.unit, c.description});
  for (const auto& e : sys.forceElements())
    for (const auto& c : e.element->outputChannels())
      m->channels_.push_back({fmt::format("/{}/{}", e.element->name(), c.name), c.unit,
                              fmt::format("force element {}: {}", e.element->name(), c.name)});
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
  int k = 0;
  for (size_t i = 0; i < system_->wheelsets().size(); ++i) {
    const auto& body = ws.mbs.tree.bodies[system_->wheelsets()[i].body];
    const auto rel = system_->relativeToTrack(body, ws.frames[i].frame.s);
    const double values[kBodyChannelCount] = {rel.s,           rel.r_local.y(),    rel.r_local.z(), rel.yaw,
                                              rel.roll,        body.angles[2],     rel.v_local.x(), rel.v_local.y(),
                                              rel.v_local.z(), body.omega_body.y()};
    for (double v : values) out[k++] = v;
    for (size_t wheel = 2 * i; wheel < 2 * i + 2; ++wheel) {
      const auto& c = ws.contacts[wheel];
      const double contact_values[kContactChannelCount] = {
          c.normal_force,     c.creep_force.fx, c.creep_force.fy, c.creep_force.mz, c.creepage.longitudinal,
          c.creepage.lateral, c.creepage.spin,  c.rolling_radius, c.approach,       c.patch.a,
          c.patch.b,          c.patch.p_max,    c.point_track.y()};
      for (double v : contact_values) out[k++] = v;
    }
    for (size_t wheel = 2 * i; wheel < 2 * i + 2; ++wheel) {
      const auto& r = ws.rails[wheel];
      const double rail_values[kRailChannelCount] = {r.y, r.z, r.force_local.y(), r.force_local.z()};
      for (double v : rail_values) out[k++] = v;
    }
    evaluateElasticChannels(*system_, i, ws, out, k);
  }
  for (int b = static_cast<int>(system_->wheelsets().size()); b < system_->tree().bodyCount(); ++b) {
    const auto& body = ws.mbs.tree.bodies[b];
    const double guess = ws.frames.empty() ? body.r_track.x() : ws.frames[0].frame.s;
    const auto rel = system_->relativeToTrack(body, guess);
    const double values[kBodyChannelCount - 1] = {rel.s,           rel.r_local.y(), rel.r_local.z(),
                                                  rel.yaw,         rel.roll,        body.angles[2],
                                                  rel.v_local.x(), rel.v_local.y(), rel.v_local.z()};
    for (double v : values) out[k++] = v;
  }
  for (size_t i = 0; i < system_->forceElements().size(); ++i) {
    const auto count = system_->forceElements()[i].element->outputChannels().size();
    for (size_t c = 0; c < count; ++c) out[k++] = ws.mbs.elements[i].outputs[c];
  }
}

}  // namespace railflex::engine
