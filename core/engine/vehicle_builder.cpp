#include "core/engine/vehicle_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "core/engine/modal_body.h"
#include "core/engine/profile_contact_builder.h"
#include "core/engine/resource_check.h"
#include "core/engine/wheelset_reduction.h"
#include "core/fe/rfmodal.h"
#include "core/mbs/elastic_interface.h"
#include "core/mbs/force_elements/force_element_schema.h"
#include "core/model/subsystems.h"
#include "core/track/elastic_track.h"
#include "core/track/lumped_track.h"
#include "core/track/static_deflection.h"
#include "core/track/track_schema.h"
#include "core/wheelrail/combinations.h"
#include "core/wheelrail/profile_contact.h"
#include "core/wheelrail/rim_profile_check.h"

namespace railflex::engine {

namespace {

// How far an elastic wheelset's running-surface nodes may lie from the wheel profile its contact poses:
// nodes sit on the profile the mesh was made from, so the same profile agrees to the polyline's
// interpolation (micrometres); a wrong nominal radius, taping line, profile or unit is off by millimetres.
constexpr double kRimProfileTolerance = 1e-3;  // [m]

int motionIndex(const std::string& m) {
  static const std::map<std::string, int> index = {{"tx", mbs::kTx}, {"ty", mbs::kTy}, {"tz", mbs::kTz},
                                                   {"rz", mbs::kRz}, {"rx", mbs::kRx}, {"ry", mbs::kRy}};
  return index.at(m);
}

// A rigid wheelset is a body on a free joint to the ground, resting on its contacts at the start: placed on
// the track frame at its s (heading, cant), approach for its static wheel load (plus the static rail
// deflection of a massless or inertial track), roll from the cone radii at the initial lateral shift,
// forward speed along the track and spin for pure rolling.
mbs::Joint wheelsetJoint(int body, const model::WheelsetSpec& w, const model::Scenario& s,
                         const wheelrail::ConicalWheelsetGeometry& geometry, const contact::WheelsetContact* profile,
                         const wheelrail::WheelRailMaterial& contact, const track::TrackFrame& frame,
                         double rail_deflection, const track::IrregularityPoint& irregularity) {
  const double wheel_load = 0.5 * w.mass * s.simulation.gravity;
  // Height of the axle centre above the top of rail and roll on nominal rails, resting under its weight.
  double height = 0, roll = 0, rolling_radius = w.radius;
  if (profile) {
    contact::ContactWorkspace scratch(*profile);
    const auto pose = wheelrail::restingPose(*profile, w.initial.y, w.initial.yaw, 2 * wheel_load, scratch);
    height = w.radius + pose.z;
    roll = pose.roll;
    // Spin for pure rolling on the mean rolling radius of the two contacts there.
    const auto rigid = profile->rigidContact(w.initial.y, scratch);
    rolling_radius = 0.5 * (rigid.r_left + rigid.r_right);
  } else {
    const double approach = wheel_load > 0 ? wheelrail::staticApproach(geometry, contact, wheel_load) : 0.0;
    height = w.radius - approach / std::cos(std::atan(w.conicity));
    roll = std::atan(w.conicity * w.initial.y / geometry.contact_half_distance);
  }
  // On the irregular rails: their mean height and lateral alignment, rolled by the cross level.
  const Eigen::Vector3d local(0.0, w.initial.y + irregularity.value[1],
                              height - rail_deflection + irregularity.value[0]);
  const double cross_level_roll = irregularity.value[2] / (2 * geometry.contact_half_distance);
  const Eigen::Vector3d r = frame.origin + frame.A_inertial_local * local;
  const Eigen::Vector3d v = frame.A_inertial_local * Eigen::Vector3d(s.simulation.speed, w.initial.vy, 0.0);
  mbs::Joint j = mbs::Joint::free(body);
  j.name = w.name;
  j.initial_position = {r.x(), r.y(), r.z(), frame.heading + w.initial.yaw, frame.cant_angle + cross_level_roll + roll,
                        0.0};
  j.initial_velocity = {v.x(), v.y(),
                        v.z(), frame.curvature * s.simulation.speed + w.initial.yaw_rate,
                        0.0,   s.simulation.speed / rolling_radius};
  return j;
}

// The elastic track (docs/track.md 9.5): the FE section placed with the vehicle in its middle, so that it
// extends the same margin behind the last and ahead of the first wheelset, and its DOFs at the static
// deflection under the wheelsets' own weight.
void buildElasticTrack(const model::Scenario& s, const track::TrackDescription& d, IssueList& issues,
                       wheelrail::TrackSetup& setup, std::vector<double>& rail_deflection) {
  const auto& spec = d.model.elastic;
  const std::string at = "/track/model/elastic";
  std::shared_ptr<const track::ElasticTrack> elastic;
  try {
    elastic = std::make_shared<const track::ElasticTrack>(spec, d.route.rail_distance);
  } catch (const std::invalid_argument& e) {
    issues.add(at, e.what());
    return;
  }
  if (s.wheelsets.empty()) {
    issues.add("/vehicle/wheelsets", "the elastic track needs at least one wheelset on it");
    return;
  }
  double s_min = s.wheelsets.front().position, s_max = s_min;
  for (const auto& w : s.wheelsets) s_min = std::min(s_min, w.position), s_max = std::max(s_max, w.position);
  // The static deflection decays within ~3/beta (3-4 m on ballasted track): keep >= 4 m and 2 bays beyond
  // the wheels; the section shifts forward by whole bays when the front margin is used up.
  const double spacing = spec.sleeper_spacing;
  const double margin = 0.5 * (elastic->length() - (s_max - s_min));
  const double needed = std::max(4.0, 2 * spacing);
  if (margin < needed) {
    const int sleepers = static_cast<int>(std::ceil((s_max - s_min + 2 * needed) / spacing)) + 1;
    issues.add(at + "/sleepers",
               fmt::format("the section of {} sleepers ({:.2f} m) is too short for the wheelsets ({:.2f} m from first "
                           "to last): it must extend {:.1f} m beyond them at both ends, at least {} sleepers",
                           spec.sleepers, elastic->length(), s_max - s_min, needed, sleepers));
    return;
  }
  const double h = spec.time_step;
  const double end = s.simulation.end_time;
  if (end / h > 5e7)
    issues.add(at + "/time_step", fmt::format("{} s gives more than 5e7 steps to the end time {} s", h, end));
  setup.dynamics = wheelrail::TrackDynamics::Elastic;
  setup.elastic = elastic;
  setup.model = elastic;
  auto& settings = setup.elastic_settings;
  settings.step = h;
  settings.section_origin = s_min - margin;
  settings.moving_section = spec.moving_section;
  settings.front_margin = margin - 0.5 * spacing;
  settings.deformation_interval = spec.deformation_output_rate > 0 ? 1.0 / spec.deformation_output_rate : 0.0;
  std::vector<double> x, wheel_load;
  for (const auto& w : s.wheelsets) {
    x.push_back(w.position - settings.section_origin);
    wheel_load.push_back(0.5 * w.mass * s.simulation.gravity);
  }
  auto statics = track::staticDeflection(*elastic, x, wheel_load);
  if (!statics.converged)
    issues.add(at + "/pad/table_force",
               "the static deflection under the wheelsets does not converge with this pad table (its slopes differ "
               "too much from the slope at the preload)");
  setup.initial_q = std::move(statics.q);
  rail_deflection = std::move(statics.rail_drop);
}

// The track of the scenario: geometry and, for the lumped models, the track model with its DOFs at the
// static deflection under the wheelsets' own weight.
wheelrail::TrackSetup buildTrack(const model::Scenario& s, IssueList& issues, std::vector<double>& rail_deflection) {
  wheelrail::TrackSetup setup;
  rail_deflection.assign(s.wheelsets.size(), 0.0);
  track::TrackDescription d;
  try {
    d = track::readScenarioTrack(model::trackDocument(s.track), s.file.parent_path(), s.file.string());
    setup.route.geometry = std::make_shared<const track::TrackGeometry>(track::buildTrackGeometry(d));
  } catch (const InputError& e) {
    for (const auto& issue : e.issues()) issues.add(issue.location, issue.message);
    return setup;
  }
  setup.route.nominal_gauge = d.route.gauge;
  const int count = static_cast<int>(s.wheelsets.size());
  const double rail_distance = d.route.rail_distance;
  switch (d.model.type) {
    case track::TrackModelType::Rigid:
      return setup;
    case track::TrackModelType::Elastic:
      buildElasticTrack(s, d, issues, setup, rail_deflection);
      return setup;
    case track::TrackModelType::Massless: {
      const auto& m = d.model.massless;
      if (!(m.vertical_damping > 0) || !(m.lateral_damping > 0))
        issues.add("/track/model/massless",
                   "the engine's massless rail needs vertical_damping and lateral_damping > 0 (its displacement is a "
                   "first-order state, c u' + k u = F)");
      setup.dynamics = wheelrail::TrackDynamics::Massless;
      setup.model = std::make_shared<const track::LumpedTrack>(track::LumpedTrack::massless(m, count, rail_distance));
      break;
    }
    case track::TrackModelType::Inertial:
      setup.dynamics = wheelrail::TrackDynamics::Inertial;
      setup.model = std::make_shared<const track::LumpedTrack>(
          track::LumpedTrack::inertial(d.model.inertial, count, rail_distance));
      break;
  }
  // The rails at rest under each wheel's load W = m g / 2.
  std::vector<double> wheel_load;
  for (const auto& w : s.wheelsets) wheel_load.push_back(0.5 * w.mass * s.simulation.gravity);
  auto statics = track::staticDeflection(*setup.model, wheel_load);
  setup.initial_q = std::move(statics.q);
  rail_deflection = std::move(statics.rail_drop);
  return setup;
}

// An elastic wheelset: its reduced body from the .rfmodal (path relative to the scenario), the first
// modes within max_modes / fmax, the damping override, its interfaces (the file's interface sets, fitted
// rigidly), the rim structure for the contact and the control nodes. Problems go to `issues` at `pointer`.
struct ElasticWheelsetBuild {
  mbs::ElasticTreeBody tree_body;
  std::shared_ptr<const wheelrail::ElasticWheelsetRims> rims;
  std::vector<wheelrail::ElasticControlPoint> control_nodes;
  std::shared_ptr<const Eigen::MatrixXd> euler_shift;  // the Euler approach's X_p of the modes kept
  double mass = 0;
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
};

std::optional<ElasticWheelsetBuild> buildElasticWheelset(const model::WheelsetSpec& w, const model::Scenario& s,
                                                         const std::string& pointer, IssueList& issues) {
  const auto& spec = w.elastic;
  if (spec.modal.empty() == spec.geometry.empty()) {
    issues.add(pointer + "/elastic/modal",
               spec.modal.empty() ? "an elastic wheelset needs its .rfmodal file (railflex reduce) or its geometry "
                                    "(elastic.geometry)"
                                  : "give either elastic.modal or elastic.geometry, not both");
    return std::nullopt;
  }
  const bool from_geometry = !spec.geometry.empty();
  const std::filesystem::path file = s.file.parent_path() / (from_geometry ? spec.geometry : spec.modal);
  const std::string field = pointer + (from_geometry ? "/elastic/geometry" : "/elastic/modal");
  auto fail = [&](const std::string& message) {
    issues.add(field, fmt::format("{}: {}", file.string(), message));
    return std::nullopt;
  };
  if (!std::filesystem::exists(file))
    return fail(from_geometry ? "file not found" : "file not found (write it with railflex reduce)");
  fe::ModalBody modal;
  try {
    std::filesystem::path cached;
    modal = from_geometry ? reducedWheelset(file, spec.reduction, cached) : fe::readRfmodal(file);
  } catch (const InputError& e) {
    std::string what;
    for (const auto& issue : e.issues()) what += (what.empty() ? "" : "; ") + issue.location + ": " + issue.message;
    return fail(what.empty() ? e.what() : what);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  int modes = static_cast<int>(modal.H.cols());
  if (spec.max_modes >= 0) modes = std::min(modes, spec.max_modes);
  if (spec.fmax > 0)
    for (int i = 0; i < modes; ++i)
      if (modal.frequencies_hz[i] > spec.fmax) {
        modes = i;
        break;
      }
  mbs::ElasticBodyData data = elasticBodyData(modal, modes, spec.damping_ratio);
  ElasticWheelsetBuild b;
  try {
    auto model = std::make_shared<const mbs::ElasticBodyModel>(std::move(data));
    b.rims = std::make_shared<const wheelrail::ElasticWheelsetRims>(modal.mesh, model->data());
    b.tree_body.model = model;
    for (const auto& name : modal.interface_sets)
      if (const auto* set = fe::findNodeSet(modal.mesh, name))
        b.tree_body.interfaces.push_back(mbs::fitInterface(model->data(), *set, name));
    for (size_t k = 0; k < spec.control_nodes.size(); ++k) {
      const auto& c = spec.control_nodes[k];
      const auto frame = c.frame == "fixed" ? wheelrail::ControlFrame::Fixed : wheelrail::ControlFrame::Rotating;
      try {
        b.control_nodes.push_back(
            wheelrail::makeControlPoint(c.name, frame, c.point, modal.mesh, model->data(), modal.stress_modes));
      } catch (const InputError& e) {
        issues.add(fmt::format("{}/elastic/control_nodes/{}/frame", pointer, k), e.issues().front().message);
        return std::nullopt;
      }
    }
  } catch (const InputError& e) {
    std::string what;
    for (const auto& issue : e.issues()) what += (what.empty() ? "" : "; ") + issue.location + ": " + issue.message;
    return fail("not a usable elastic wheelset: " + what);
  }
  if (spec.approach == "euler") {
    if (s.simulation.integrator != "park") {
      issues.add(pointer + "/elastic/approach",
                 fmt::format("the Euler approach turns the integrator's whole history between steps, which only "
                             "Park's method lets it do: set simulation.integrator to \"park\" (got \"{}\")",
                             s.simulation.integrator));
      return std::nullopt;
    }
    if (modal.X_p.rows() < modes || modal.X_p.cols() < modes)
      return fail(
          "no shift matrix X_p (the modal file of a revolved wheelset mesh has it): the Euler approach "
          "needs it");
    b.euler_shift = std::make_shared<const Eigen::MatrixXd>(modal.X_p.topLeftCorner(modes, modes));
  }
  b.mass = b.tree_body.model->invariants().mass;
  // Inertia about the frame origin, principal axes taken as the body axes (for placement and output).
  const Eigen::Matrix3d& I7 = b.tree_body.model->invariants().I7;
  b.inertia = (I7.trace() * Eigen::Matrix3d::Identity() - I7).diagonal();
  return b;
}

// The Euler approach's frame does not turn with the wheel (core/wheelrail/euler_remap.h): what rides on the
// wheelset must be indifferent to the frame's angle about the axle.
constexpr double kOnAxleTolerance = 1e-3;  // [m]

bool isEulerWheelset(const model::Scenario& s, const std::string& name) {
  return std::any_of(s.wheelsets.begin(), s.wheelsets.end(), [&](const model::WheelsetSpec& w) {
    return w.name == name && w.type == "elastic" && w.elastic.approach == "euler";
  });
}

bool offAxle(const Eigen::Vector3d& p) {
  return std::abs(p.x()) > kOnAxleTolerance || std::abs(p.z()) > kOnAxleTolerance;
}

// A joint on an Euler wheelset must be a bearing: revolute about the axle (or free only about it and along
// it), on the axle, with nothing prescribed; the remap moves its angle with the frame's.
void checkEulerJoints(const model::Scenario& s, IssueList& issues) {
  for (size_t k = 0; k < s.joints.size(); ++k) {
    const auto& j = s.joints[k];
    if (!isEulerWheelset(s, j.parent)) continue;
    const auto pointer = fmt::format("/vehicle/joints/{}", k);
    const bool bearing = (j.type == "revolute" && j.axis == "y") ||
                         (j.type == "generic" && (j.motions == "ry" || j.motions == "ry ty" || j.motions == "ty ry"));
    if (!bearing || !j.prescribed.empty())
      issues.add(pointer + "/type",
                 fmt::format("a joint on the Euler wheelset \"{}\" must be a bearing, revolute about the axle (y) "
                             "with nothing prescribed: the wheelset's frame does not turn with the wheel",
                             j.parent));
    else if (offAxle(j.position_parent))
      issues.add(pointer + "/position_parent",
                 fmt::format("a joint on the Euler wheelset \"{}\" must lie on the axle (x = z = 0 within {} mm)",
                             j.parent, 1e3 * kOnAxleTolerance));
  }
}

mbs::Joint scenarioJoint(const model::JointSpec& spec, int child, int parent, double speed) {
  mbs::Joint j = mbs::Joint::fixed(child, parent);
  j.name = spec.name;
  j.p_parent = spec.position_parent;
  j.p_child = spec.position_child;
  auto freeMotion = [&](int m) { j.kind[m] = mbs::MotionKind::Free; };
  if (spec.type == "free") {
    for (int m = 0; m < mbs::kJointMotions; ++m) freeMotion(m);
  } else if (spec.type == "revolute") {
    freeMotion(motionIndex("r" + spec.axis));
  } else if (spec.type == "prismatic") {
    freeMotion(motionIndex("t" + spec.axis));
  } else if (spec.type == "generic") {
    std::istringstream tokens(spec.motions);
    for (std::string m; tokens >> m;) freeMotion(motionIndex(m));
  }
  j.initial_position = spec.initial_position;
  j.initial_velocity = spec.initial_velocity;
  if (parent < 0) j.initial_velocity[mbs::kTx] += speed;  // the whole vehicle runs at the forward speed
  for (const auto& p : spec.prescribed) {
    const int m = motionIndex(p.motion);
    j.kind[m] = mbs::MotionKind::Prescribed;
    j.prescribed[m] = {p.q0, p.rate, p.amplitude, p.frequency, p.phase};
  }
  return j;
}

}  // namespace

std::shared_ptr<const wheelrail::RailVehicleSystem> buildSystem(const model::Scenario& s, IssueList& issues) {
  wheelrail::WheelRailMaterial contact;
  contact.material = {s.contact.E, s.contact.nu};

  std::vector<mbs::RigidBodyParams> bodies;
  std::map<std::string, int> bodyIndex;
  std::vector<mbs::Joint> joints;
  std::vector<wheelrail::WheelsetOnTrack> wheelsets;
  std::vector<double> rail_deflection;
  wheelrail::TrackSetup track = buildTrack(s, issues, rail_deflection);
  if (!issues.empty()) return nullptr;
  std::vector<mbs::ElasticTreeBody> elastic;
  for (size_t i = 0; i < s.wheelsets.size(); ++i) {
    model::WheelsetSpec w = s.wheelsets[i];
    const auto pointer = fmt::format("/vehicle/wheelsets/{}", i);
    const int body = static_cast<int>(bodies.size());
    const auto kind = w.type == "elastic" ? wheelrail::WheelsetKind::Elastic : wheelrail::WheelsetKind::Rigid;
    const auto contact_kind =
        w.contact.model == "profile" ? wheelrail::ContactKind::Profile : wheelrail::ContactKind::Conical;
    if (const auto* refused = wheelrail::findRefusal(kind, contact_kind, track.dynamics)) {
      const std::string field = refused->field;
      issues.add(field.front() == '/' ? field : pointer + "/" + field, refused->reason);
      continue;
    }
    if (kind == wheelrail::WheelsetKind::Rigid && !(w.mass > 0 && (w.inertia.array() > 0).all())) {
      issues.add(pointer + (w.mass > 0 ? "/inertia" : "/mass"),
                 "a rigid wheelset needs a positive mass and inertia (an elastic one takes its reduced body's)");
      continue;
    }
    wheelrail::WheelsetOnTrack on_track;
    on_track.body = body;
    const wheelrail::ConicalWheelsetGeometry geometry{w.radius, w.conicity, 0.5 * w.contact_distance,
                                                      s.track.rail_head_radius};
    on_track.contact_half_distance = geometry.contact_half_distance;
    on_track.s0 = w.position;
    on_track.speed = s.simulation.speed;
    const auto profile = buildProfileContact(s, i, track.route.nominal_gauge, issues);
    if (contact_kind == wheelrail::ContactKind::Profile && !profile) continue;  // its problems are in `issues`
    if (profile)
      on_track.contact = std::make_shared<const wheelrail::ProfileContactModel>(profile, contact);
    else
      on_track.contact = std::make_shared<const wheelrail::ConicalContactModel>(geometry, contact);
    if (kind == wheelrail::WheelsetKind::Elastic) {
      auto built = buildElasticWheelset(w, s, pointer, issues);
      if (!built) continue;
      w.mass = built->mass, w.inertia = built->inertia;
      built->tree_body.body = body;
      if (profile) {
        const auto mismatch = wheelrail::compareRimWithProfile(*built->rims, *profile);
        if (const auto problem = wheelrail::rimProfileProblem(mismatch, kRimProfileTolerance)) {
          issues.add(pointer + "/contact/wheel_profile", *problem);
          continue;
        }
      }
      on_track.wheelset = std::make_shared<const wheelrail::ElasticWheelsetBody>(
          body, static_cast<int>(elastic.size()), built->tree_body.model, built->rims,
          wheelrail::rimLoadRuleFromName(w.elastic.contact_forces).value_or(wheelrail::RimLoadRule::ShapeFunctions));
      elastic.push_back(std::move(built->tree_body));
      on_track.control_nodes = std::move(built->control_nodes);
      on_track.euler_shift = std::move(built->euler_shift);
      on_track.euler_carry = w.elastic.euler_remap == "whole_sections" ? wheelrail::EulerCarry::WholeSections
                             : w.elastic.euler_remap == "rotation"     ? wheelrail::EulerCarry::Rotation
                                                                       : wheelrail::EulerCarry::Interpolation;
    } else {
      on_track.wheelset = std::make_shared<const wheelrail::RigidWheelsetBody>(body);
    }
    bodies.push_back({w.name, w.mass, w.inertia});
    bodyIndex[w.name] = body;
    wheelsets.push_back(std::move(on_track));
    const auto irregularity = track.route.geometry->irregularities.evaluate(w.position);
    try {
      joints.push_back(wheelsetJoint(body, w, s, geometry, profile.get(), contact, track.route.frameAt(w.position),
                                     rail_deflection[i], irregularity));
    } catch (const NumericalError& e) {  // the profiles do not give a resting position
      issues.add(pointer + "/contact", e.what());
    }
  }
  if (!issues.empty()) return nullptr;
  for (const auto& b : s.bodies) {
    bodyIndex[b.name] = static_cast<int>(bodies.size());
    bodies.push_back({b.name, b.mass, b.inertia});
  }
  auto indexOf = [&](const std::string& name) { return name == mbs::kGroundBody ? -1 : bodyIndex.at(name); };
  std::vector<bool> hasJoint(bodies.size(), false);
  checkEulerJoints(s, issues);
  for (const auto& j : s.joints) {
    const int child = indexOf(j.child);
    hasJoint[child] = true;
    joints.push_back(scenarioJoint(j, child, indexOf(j.parent), s.simulation.speed));
  }
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const int body = static_cast<int>(s.wheelsets.size() + i);
    if (hasJoint[body]) continue;
    // Placed on the track frame at s = x: (y, z) in the canted track plane, heading and cant angle.
    const auto frame = track.route.frameAt(s.bodies[i].position.x());
    const Eigen::Vector3d r =
        frame.origin + frame.A_inertial_local * Eigen::Vector3d(0, s.bodies[i].position.y(), s.bodies[i].position.z());
    const Eigen::Vector3d v = frame.A_inertial_local * Eigen::Vector3d(s.simulation.speed, 0, 0);
    mbs::Joint j = mbs::Joint::free(body);
    j.name = s.bodies[i].name;
    j.initial_position = {r.x(), r.y(), r.z(), frame.heading, frame.cant_angle, 0};
    j.initial_velocity = {v.x(), v.y(), v.z(), frame.curvature * s.simulation.speed, 0, 0};
    joints.push_back(j);
  }

  std::vector<mbs::ForceElementSlot> elements;
  for (size_t i = 0; i < s.force_elements.size(); ++i) {
    const auto pointer = fmt::format("/vehicle/force_elements/{}", i);
    auto element = mbs::readForceElement(s.force_elements[i], pointer, issues);
    if (!element) continue;
    mbs::ForceElementSlot slot;
    bool ok = true;
    for (const auto& [attachment, field, index] : {std::tuple{&element->attachmentA(), "body_a", &slot.body_a},
                                                   {&element->attachmentB(), "body_b", &slot.body_b}}) {
      if (attachment->body == mbs::kGroundBody) {
        *index = -1;
      } else if (auto it = bodyIndex.find(attachment->body); it != bodyIndex.end()) {
        *index = it->second;
      } else {
        issues.add(pointer + "/" + field,
                   fmt::format("expected \"ground\" or the name of a body or wheelset, got \"{}\"", attachment->body));
        ok = false;
      }
    }
    for (const auto* end : {&element->attachmentA(), &element->attachmentB()})
      if (isEulerWheelset(s, end->body) && offAxle(end->point_body))
        issues.add(pointer, fmt::format("an end on the Euler wheelset \"{}\" must lie on the axle (x = z = 0 within "
                                        "{} mm): its frame does not turn with the wheel",
                                        end->body, 1e3 * kOnAxleTolerance));
    slot.element = std::move(element);
    if (ok) elements.push_back(std::move(slot));
  }
  if (!issues.empty()) return nullptr;
  std::optional<wheelrail::SpeedController> speed_control;
  if (s.simulation.speed_control.mode == "traction") {
    // The default gains: a critically damped loop with both poles at -1/time_constant for the mass the
    // traction force accelerates, every body's plus the wheelsets' rotary inertia about the axle over r^2.
    double mass = 0;
    for (const auto& b : bodies) mass += b.mass;
    wheelrail::SpeedController c;
    c.target_speed = s.simulation.speed;
    for (size_t i = 0; i < s.wheelsets.size(); ++i) {
      const double r = s.wheelsets[i].radius;
      mass += bodies[static_cast<size_t>(wheelsets[i].body)].inertia.y() / (r * r);
      c.radius.push_back(r);
    }
    const auto& spec = s.simulation.speed_control;
    const double tau = spec.time_constant;
    c.kp = spec.kp.value_or(2 * mass / tau);
    c.ki = spec.ki.value_or(mass / (tau * tau));
    speed_control = c;
  }
  try {
    mbs::MultibodySystem multibody(mbs::MultibodyTree(std::move(bodies), std::move(joints), std::move(elastic)),
                                   std::move(elements), s.simulation.gravity);
    return std::make_shared<wheelrail::RailVehicleSystem>(std::move(multibody), std::move(wheelsets), std::move(track),
                                                          std::move(speed_control));
  } catch (const InputError& e) {
    for (const auto& issue : e.issues()) issues.add("/vehicle/joints (" + issue.location + ")", issue.message);
    return nullptr;
  }
}

std::vector<Issue> checkScenarioDocument(const nlohmann::json& file_document, const std::string& file,
                                         WheelsetReductions reductions) {
  // Subsystem instances first (docs/subsystems.md): every later check sees the plain vehicle.
  IssueList expansion(file);
  const nlohmann::json document = model::expandSubsystems(file_document, expansion);
  if (!expansion.empty()) return expansion.issues();
  std::vector<Issue> issues = model::validateScenario(document, file);
  if (!issues.empty()) {
    // The force elements are checked even when other fields are wrong, so the user sees everything.
    IssueList elements(file);
    const auto vehicle = document.find("vehicle");
    if (vehicle != document.end() && vehicle->is_object()) {
      const auto list = vehicle->find("force_elements");
      if (list != vehicle->end() && list->is_array())
        for (size_t i = 0; i < list->size(); ++i)
          if ((*list)[i].is_object())
            mbs::readForceElement((*list)[i], fmt::format("/vehicle/force_elements/{}", i), elements);
    }
    issues.insert(issues.end(), elements.issues().begin(), elements.issues().end());
    // The track's own checks (route, CSV files, model parameters) unless its schema already failed.
    const bool track_schema_failed = std::any_of(issues.begin(), issues.end(), [](const Issue& i) {
      return i.location == "/track" || i.location.rfind("/track/", 0) == 0;
    });
    const auto track = document.find("track");
    if (!track_schema_failed && track != document.end()) {
      try {
        track::readScenarioTrack(*track, std::filesystem::path(file).parent_path(), file);
      } catch (const InputError& e) {
        issues.insert(issues.end(), e.issues().begin(), e.issues().end());
      }
    }
    return issues;
  }
  IssueList rest(file);
  const auto scenario = model::scenarioFromJson(document, file);
  if (reductions == WheelsetReductions::Defer && !pendingReductions(scenario).empty()) return rest.issues();
  checkRunMemory(scenario, availableMemory(), rest);  // before the system (and its track) is built
  if (!rest.empty()) return rest.issues();
  buildSystem(scenario, rest);
  return rest.issues();
}

}  // namespace railflex::engine
