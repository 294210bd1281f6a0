#include "core/engine/channel_table.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/fe/assembly.h"
#include "core/mbs/rigid_body.h"
#include "core/wheelrail/control_point.h"

namespace railflex::engine {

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

// One channel per wheel side and entry of `defs`: /NAME/GROUP/SIDE/ENTRY, described as "SIDE LABEL: ...".
template <size_t N>
std::vector<Channel> sideChannels(const std::string& name, const char* group, const ChannelDef (&defs)[N],
                                  const char* label) {
  std::vector<Channel> channels;
  for (const char* side : kSideNames)
    for (const auto& c : defs)
      channels.push_back({fmt::format("/{}/{}/{}/{}", name, group, side, c.name), c.unit,
                          fmt::format("{} {}: {}", side, label, c.description)});
  return channels;
}

constexpr ChannelDef kPoseChannels[] = {
    {"dy", "m", "elastic lateral shift of the wheel profile at the contact section"},
    {"dz", "m", "elastic vertical shift of the wheel profile at the contact section"},
    {"droll", "rad", "elastic roll of the wheel profile at the contact section"},
};
constexpr const char* kAxisNames[] = {"ux", "uy", "uz"};

// Channels of an elastic wheelset (docs/results.md): modal coordinates, the profile pose per wheel, the
// elastic displacement of each interface (journals) and control node, von Mises stress where available.
void addElasticChannels(const wheelrail::RailVehicleSystem& sys, size_t i, ChannelTable& table) {
  const auto& w = sys.wheelsets()[i];
  const int e = sys.tree().elasticIndex(w.body);
  if (e < 0) return;
  const auto& name = sys.tree().bodies()[w.body].name;
  const auto& eb = sys.tree().elasticBodies()[static_cast<size_t>(e)];
  const int nm = eb.model->modes();
  // The body's modal coordinates at the sample.
  auto modal = [e, nm](const ChannelSample& c) { return c.ws.mbs.tree.elastic[static_cast<size_t>(e)].q.tail(nm); };
  std::vector<Channel> modes;
  for (int m = 0; m < nm; ++m)
    modes.push_back({fmt::format("/{}/elastic/modes/w{}", name, m + 1), "m kg^0.5",
                     fmt::format("modal coordinate of mode {} ({:.1f} Hz)", m + 1,
                                 eb.model->data().omega[m] / (2 * std::numbers::pi))});
  table.add(std::move(modes), [modal, nm](const ChannelSample& c, std::span<double> out) {
    const auto q = modal(c);
    for (int m = 0; m < nm; ++m) out[static_cast<size_t>(m)] = q[m];
  });
  if (w.euler_shift) {
    // The mesh's own angle (the body channel pitch is the wheel's, euler_remap.h): where the nodes of the
    // non-rotating mesh are, for drawing the deformed wheelset (railflex export --vtk).
    table.add({{fmt::format("/{}/elastic/frame_pitch", name), "rad",
                "angle of the floating frame (the mesh) about the axle; the wheel's angle pitch less the turns it "
                "was carried back by"}},
              [body = w.body](const ChannelSample& c, std::span<double> out) {
                out[0] = c.ws.mbs.tree.bodies[static_cast<size_t>(body)].angles[2];
              });
  }
  table.add(sideChannels(name, "elastic", kPoseChannels, "wheel"), [i](const ChannelSample& c, std::span<double> out) {
    size_t k = 0;
    for (size_t side = 0; side < 2; ++side)
      for (int d = 0; d < 3; ++d) out[k++] = c.ws.wheel_poses[2 * i + side].pose[d];
  });
  for (const auto& f : eb.interfaces) {
    std::vector<Channel> axes;
    for (const char* axis : kAxisNames)
      axes.push_back({fmt::format("/{}/elastic/{}/{}", name, f.name, axis), "m",
                      fmt::format("elastic displacement of interface {} along body {}", f.name, axis + 1)});
    table.add(std::move(axes), [modal, H_t = f.H_t](const ChannelSample& c, std::span<double> out) {
      const Eigen::Vector3d u = H_t * modal(c);
      for (int d = 0; d < 3; ++d) out[static_cast<size_t>(d)] = u[d];
    });
  }
  const auto* model = eb.model.get();  // owned by the system, which outlives the table's use
  for (const auto& point : w.control_nodes) {
    const bool rotating = point.frame == wheelrail::ControlFrame::Rotating;
    const std::string axes = rotating ? "the wheel's material axes" : "the non-spinning wheelset frame";
    const std::string what = fmt::format("control point {} ({}, node {})", point.name,
                                         rotating ? "turning with the wheel" : "fixed under the axle", point.node);
    std::vector<Channel> group;
    for (const char* axis : kAxisNames)
      group.push_back({fmt::format("/{}/elastic/{}/{}", name, point.name, axis), "m",
                       fmt::format("elastic displacement of {} along {} of {}", what, axis + 1, axes)});
    group.push_back({fmt::format("/{}/elastic/{}/radial", name, point.name), "m",
                     fmt::format("elastic displacement of {} along its outward radius", what)});
    for (const char* axis : {"ax", "ay", "az"})
      group.push_back(
          {fmt::format("/{}/elastic/{}/{}", name, point.name, axis), "m/s^2",
           fmt::format("absolute acceleration of the material at {} along {} of {}", what, axis + 1, axes)});
    group.push_back({fmt::format("/{}/elastic/{}/a_radial", name, point.name), "m/s^2",
                     fmt::format("absolute acceleration of the material at {} along its outward radius", what)});
    const bool stress = !point.stress.empty();
    if (stress)
      group.push_back({fmt::format("/{}/elastic/{}/von_mises", name, point.name), "Pa",
                       fmt::format("von Mises stress at {}", what)});
    const int turn_state = sys.turnState(i);
    table.add(
        std::move(group), [e, model, point, stress, turn_state, i](const ChannelSample& c, std::span<double> out) {
          const auto& ew = c.ws.mbs.tree.elastic[static_cast<size_t>(e)];
          const int n = c.system.tree().coordinateCount();
          Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6 + 128, 1> qddot(ew.q.size());  // no heap below 128 modes
          for (Eigen::Index k = 0; k < qddot.size(); ++k) qddot[k] = c.xdot[n + ew.coordinates[static_cast<size_t>(k)]];
          const double turn = turn_state < 0 ? 0.0 : c.ws.turns[i];
          const auto v = wheelrail::evaluateControlPoint(point, *model, ew.q, ew.qdot, qddot, turn);
          const double values[] = {v.displacement.x(), v.displacement.y(), v.displacement.z(), v.radial,
                                   v.acceleration.x(), v.acceleration.y(), v.acceleration.z(), v.radial_acceleration};
          for (size_t k = 0; k < 8; ++k) out[k] = values[k];
          if (stress) out[8] = v.von_mises;
        });
  }
}

// The body channels of `names` (kBodyChannels, the first `count` of them) for tree body b, relative to the
// track at its projected s (the wheelset's own frame as the first guess, else the first wheelset's).
void addBodyChannels(const wheelrail::RailVehicleSystem& sys, int b, int wheelset, int count, ChannelTable& table) {
  std::vector<Channel> group;
  for (int k = 0; k < count; ++k) {
    const auto& c = kBodyChannels[k];
    group.push_back({fmt::format("/{}/{}", sys.tree().bodies()[b].name, c.name), c.unit, c.description});
  }
  table.add(std::move(group), [b, wheelset, count](const ChannelSample& c, std::span<double> out) {
    const auto& body = c.ws.mbs.tree.bodies[b];
    const double guess = wheelset >= 0         ? c.ws.frames[static_cast<size_t>(wheelset)].frame.s
                         : c.ws.frames.empty() ? body.r_track.x()
                                               : c.ws.frames[0].frame.s;
    const auto rel = c.system.relativeToTrack(body, guess);
    // An Euler wheelset's frame was turned back by its turn (euler_remap.h): the wheel's angle is the sum.
    // Wrapped as the body angles are.
    const double turn = wheelset >= 0 ? c.ws.turns[static_cast<size_t>(wheelset)] : 0.0;
    const double pitch = turn == 0 ? body.angles[2] : std::remainder(body.angles[2] + turn, 2 * std::numbers::pi);
    const double values[kBodyChannelCount] = {
        rel.s, rel.r_local.y(), rel.r_local.z(), rel.yaw,         rel.roll,
        pitch, rel.v_local.x(), rel.v_local.y(), rel.v_local.z(), body.omega_body.y()};
    for (int k = 0; k < count; ++k) out[static_cast<size_t>(k)] = values[k];
  });
}

// Absolute acceleration of body b's centre of mass (an elastic body's frame origin) from the sample's rates:
// a = J_v qddot + the bias acceleration. A wheelset's in its non-spinning frame, any other body's in its axes.
void addAccelerationChannels(const wheelrail::RailVehicleSystem& sys, int b, bool wheelset, ChannelTable& table) {
  const std::string axes = wheelset ? "the non-spinning wheelset frame" : "body";
  std::vector<Channel> group;
  for (const char* axis : {"ax", "ay", "az"})
    group.push_back({fmt::format("/{}/{}", sys.tree().bodies()[b].name, axis), "m/s^2",
                     fmt::format("absolute acceleration of the centre of mass along {} axis {}", axes, axis + 1)});
  table.add(std::move(group), [b, wheelset](const ChannelSample& c, std::span<double> out) {
    const auto& tree = c.ws.mbs.tree;
    const int n = c.system.tree().coordinateCount();
    const Eigen::Vector3d a_track = tree.Jv[b] * c.xdot.segment(n, n) + tree.bias_v[b];
    const auto& k = tree.bodies[b];
    const Eigen::Matrix3d A = wheelset ? mbs::rotationYawRoll(k.angles[0], k.angles[1]) : k.A_track_body;
    const Eigen::Vector3d a = A.transpose() * a_track;
    for (int d = 0; d < 3; ++d) out[static_cast<size_t>(d)] = a[d];
  });
}

}  // namespace

ChannelTable ChannelTable::build(const wheelrail::RailVehicleSystem& sys) {
  ChannelTable table;
  for (size_t i = 0; i < sys.wheelsets().size(); ++i) {
    const auto& w = sys.wheelsets()[i];
    const auto& name = sys.tree().bodies()[w.body].name;
    addBodyChannels(sys, w.body, static_cast<int>(i), kBodyChannelCount, table);
    addAccelerationChannels(sys, w.body, true, table);
    table.add(sideChannels(name, "contact", kContactChannels, "wheel"),
              [i](const ChannelSample& s, std::span<double> out) {
                size_t k = 0;
                for (size_t wheel = 2 * i; wheel < 2 * i + 2; ++wheel) {
                  const auto& c = s.ws.contacts[wheel];
                  const double values[kContactChannelCount] = {
                      c.normal_force,     c.creep_force.fx, c.creep_force.fy, c.creep_force.mz, c.creepage.longitudinal,
                      c.creepage.lateral, c.creepage.spin,  c.rolling_radius, c.approach,       c.patch.a,
                      c.patch.b,          c.patch.p_max,    c.point_track.y()};
                  for (double v : values) out[k++] = v;
                }
              });
    table.add(sideChannels(name, "rail", kRailChannels, "rail"), [i](const ChannelSample& s, std::span<double> out) {
      size_t k = 0;
      for (size_t wheel = 2 * i; wheel < 2 * i + 2; ++wheel) {
        const auto& r = s.ws.rails[wheel];
        const double values[kRailChannelCount] = {r.y, r.z, r.force_local.y(), r.force_local.z()};
        for (double v : values) out[k++] = v;
      }
    });
    addElasticChannels(sys, i, table);
  }
  // Other bodies: the body channels but the spin rate (the last).
  for (int b = static_cast<int>(sys.wheelsets().size()); b < sys.tree().bodyCount(); ++b) {
    addBodyChannels(sys, b, -1, kBodyChannelCount - 1, table);
    addAccelerationChannels(sys, b, false, table);
  }
  if (const auto* control = sys.speedControl()) {
    // Only with the controller on: a coasting run's result keeps its channels (docs/results.md).
    double mean_radius = 0;
    for (double r : control->radius) mean_radius += r;
    mean_radius /= static_cast<double>(control->radius.size());
    table.add({{"/speed_control/error", "m/s",
                "speed error: simulation.speed minus the mean forward velocity of the wheelsets along the track"},
               {"/speed_control/force", "N", "total traction force of the speed controller (negative brakes)"},
               {"/speed_control/torque", "N m",
                "total traction torque about the axles, the sum over the wheelsets (negative brakes)"}},
              [mean_radius](const ChannelSample& s, std::span<double> out) {
                out[0] = s.ws.speed_error;
                out[1] = s.ws.traction_force;
                out[2] = s.ws.traction_force * mean_radius;
              });
  }
  for (size_t i = 0; i < sys.forceElements().size(); ++i) {
    const auto& e = *sys.forceElements()[i].element;
    std::vector<Channel> group;
    for (const auto& c : e.outputChannels())
      group.push_back(
          {fmt::format("/{}/{}", e.name(), c.name), c.unit, fmt::format("force element {}: {}", e.name(), c.name)});
    const size_t count = group.size();
    table.add(std::move(group), [i, count](const ChannelSample& s, std::span<double> out) {
      for (size_t c = 0; c < count; ++c) out[c] = s.ws.mbs.elements[i].outputs[c];
    });
  }
  return table;
}

void ChannelTable::add(std::vector<Channel> group, Evaluator evaluator) {
  groups_.push_back({channels_.size(), group.size(), std::move(evaluator)});
  channels_.insert(channels_.end(), std::make_move_iterator(group.begin()), std::make_move_iterator(group.end()));
}

void ChannelTable::evaluate(const ChannelSample& sample, Eigen::VectorXd& out) const {
  for (const auto& g : groups_) g.evaluate(sample, std::span<double>(out.data() + g.first, g.count));
}

}  // namespace railflex::engine
