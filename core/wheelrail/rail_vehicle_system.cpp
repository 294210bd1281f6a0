#include "core/wheelrail/rail_vehicle_system.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/error.h"
#include "core/wheelrail/rail_under_wheel.h"

namespace railflex::wheelrail {

using Eigen::Vector3d;

namespace {
double wrapAngle(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}
}  // namespace

// The contact of a wheel for a trial rail state, without applying its wrench (the track models' implicit
// wheel-rail force solves).
class RailVehicleSystem::ContactProbe final : public RailForceProbe {
 public:
  ContactProbe(const RailVehicleSystem& system, RailVehicleWorkspace& ws) : system_(system), ws_(ws) {}
  Eigen::Vector2d forceOnRail(int c, const RailPointState& rail) const override {
    const auto i = static_cast<size_t>(c / 2);
    const Side side = static_cast<Side>(c % 2);
    const auto& w = system_.wheelsets_[i];
    const auto& f = ws_.frames[i];
    mbs::Wrench unused;
    const auto contact = w.contact->evaluate(
        side, ws_.wheel_frames[static_cast<size_t>(c)],
        railUnderWheel(system_.track_.route, f.frame, w.contact_half_distance, side, f.s_rate, rail),
        ws_.contact_scratch[i].get(), unused);
    return {-contact.force_track.y(), -contact.force_track.z()};
  }

 private:
  const RailVehicleSystem& system_;
  RailVehicleWorkspace& ws_;
};

RailVehicleSystem::RailVehicleSystem(mbs::MultibodySystem multibody, std::vector<WheelsetOnTrack> wheelsets,
                                     TrackSetup track, std::optional<SpeedController> speed_control)
    : multibody_(std::move(multibody)),
      wheelsets_(std::move(wheelsets)),
      track_(std::move(track)),
      speed_control_(std::move(speed_control)) {
  if (speed_control_ && (wheelsets_.empty() || speed_control_->radius.size() != wheelsets_.size()))
    throw InputError("", "simulation/speed_control", "the speed controller needs the rolling radius of every wheelset");
  for (const auto& w : wheelsets_) {
    if (!w.wheelset || !w.contact)
      throw InputError("", tree().bodies()[w.body].name, "a wheelset needs its body model and its contact model");
    if (dynamic_cast<const ElasticWheelsetBody*>(w.wheelset.get()) && tree().elasticIndex(w.body) < 0)
      throw InputError("", tree().bodies()[w.body].name,
                       "an elastic wheelset's body must be an elastic body of the tree");
  }
  track_model_ = makeTrackUnderWheels(track_, static_cast<int>(wheelsets_.size()));
  euler_ = EulerRemap(eulerWheelsets());
}

std::vector<EulerWheelset> RailVehicleSystem::eulerWheelsets() {
  const auto& t = tree();
  const int n = t.coordinateCount();
  Eigen::VectorXd q0(n), qdot0(n);
  t.initialState(q0, qdot0);
  std::vector<EulerWheelset> list;
  turn_state_.assign(wheelsets_.size(), -1);
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    if (!w.euler_shift) continue;
    const auto* elastic = dynamic_cast<const ElasticWheelsetBody*>(w.wheelset.get());
    const std::string& name = t.bodies()[w.body].name;
    const int e = t.elasticIndex(w.body);
    if (!elastic || e < 0 || w.euler_shift->rows() != t.elasticBodies()[e].model->modes())
      throw InputError("", name, "the Euler approach needs an elastic wheelset and the shift matrix of its modes");
    EulerWheelset ew;
    ew.pitch = t.coordinateIndex(w.body, mbs::kRy);
    ew.pitch_rate = n + ew.pitch;
    ew.modal = t.modalOffset(e);
    ew.modal_rate = n + ew.modal;
    for (const auto& j : t.joints())
      if (j.parent == w.body) {
        const int c = t.coordinateIndex(j.child, mbs::kRy);
        if (c < 0) throw InputError("", j.name, "a joint on an Euler wheelset must turn freely about the axle");
        ew.bearings.push_back(c);
      }
    ew.turn = turnStateOffset() + static_cast<int>(list.size());
    ew.d_alpha = elastic->rims().dAlpha();
    ew.carry = w.euler_carry;
    // Every step: half a section off the start, so that the contact stays inside one section pair (on a
    // section itself, where the interpolation between sections has its kink, every step would cross it).
    // Whole sections: the contact moves across the section pair from its start.
    ew.reference_pitch = q0[ew.pitch] - (ew.carry != EulerCarry::WholeSections ? 0.5 * ew.d_alpha : 0.0);
    ew.X_p = *w.euler_shift;
    turn_state_[i] = ew.turn;
    list.push_back(std::move(ew));
  }
  return list;
}

TrackRelative RailVehicleSystem::relativeToTrack(const mbs::BodyKinematics& k, double s_guess) const {
  TrackRelative r;
  r.s = project(k.r_track, s_guess);
  const auto f = trackFrame(r.s);
  r.r_local = f.A_inertial_local.transpose() * (k.r_track - f.origin);
  r.v_local = f.A_inertial_local.transpose() * k.v_track;
  r.yaw = wrapAngle(k.angles[0] - f.heading);
  r.roll = k.angles[1] - f.cant_angle;
  return r;
}

void RailVehicleWorkspace::clearCaches() {
  frames_valid = false;
  if (track) track->clearCaches();
}

RailVehicleWorkspace RailVehicleSystem::makeWorkspace() const {
  RailVehicleWorkspace ws;
  ws.mbs = multibody_.makeWorkspace();
  const size_t wheels = 2 * wheelsets_.size();
  ws.frames.resize(wheelsets_.size());
  ws.wheel_frames.resize(wheels);
  ws.wheel_poses.resize(wheels);
  ws.rails.resize(wheels);
  ws.contacts.resize(wheels);
  for (const auto& w : wheelsets_) ws.contact_scratch.push_back(w.contact->makeScratch());
  ws.track = track_model_->makeScratch();
  ws.xdot_update = Eigen::VectorXd::Zero(stateSize());
  ws.turns.assign(wheelsets_.size(), 0.0);
  ws.remap = euler_.makeWorkspace();
  return ws;
}

Eigen::VectorXd RailVehicleSystem::initialState() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(stateSize());
  multibody_.initialState(x.head(multibody_.stateSize()));
  track_model_->initialState(x.segment(trackStateOffset(), track_model_->stateSize()));
  return x;  // the turns start at zero
}

void RailVehicleSystem::wheelsetFrames(double t, RailVehicleWorkspace& ws) const {
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    const auto& k = ws.mbs.tree.bodies[w.body];
    const double guess = ws.frames_valid ? ws.frames[i].frame.s : w.s0 + w.speed * t;
    auto& f = ws.frames[i];
    f.frame = trackFrame(project(k.r_track, guess));
    const Eigen::Vector2d tangent(std::cos(f.frame.heading), std::sin(f.frame.heading)),
        normal(-tangent.y(), tangent.x());
    const double lateral = (k.r_track.head<2>() - f.frame.origin.head<2>()).dot(normal);
    f.s_rate = k.v_track.head<2>().dot(tangent) / std::max(1.0 - f.frame.curvature * lateral, 0.1);
  }
  ws.frames_valid = true;
}

void RailVehicleSystem::wheelFrames(RailVehicleWorkspace& ws) const {
  for (size_t i = 0; i < wheelsets_.size(); ++i)
    for (Side side : {Side::Left, Side::Right}) {
      const auto c = static_cast<size_t>(wheelIndex(static_cast<int>(i), side));
      wheelsets_[i].wheelset->poseWheel(side, ws.mbs, ws.wheel_poses[c], ws.wheel_frames[c]);
    }
}

void RailVehicleSystem::wheelRailContacts(RailVehicleWorkspace& ws) const {
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    const auto& f = ws.frames[i];
    for (Side side : {Side::Left, Side::Right}) {
      const auto c = static_cast<size_t>(wheelIndex(static_cast<int>(i), side));
      auto& rail = ws.rails[c];
      const RailUnderWheel under = railUnderWheel(track_.route, f.frame, w.contact_half_distance, side, f.s_rate, rail);
      mbs::Wrench scratch;
      mbs::Wrench& wrench = w.wheelset->contactWrench(ws.mbs, scratch);
      ws.contacts[c] = w.contact->evaluate(side, ws.wheel_frames[c], under, ws.contact_scratch[i].get(), wrench);
      rail.force_local = -ws.contacts[c].force_track;
      w.wheelset->applyContact(side, under, ws.contacts[c], scratch, ws.wheel_frames[c], ws.wheel_poses[c], ws.mbs);
    }
  }
}

void RailVehicleSystem::derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                   Eigen::Ref<Eigen::VectorXd> xdot, RailVehicleWorkspace& ws,
                                   const TrackRunState* run) const {
  const int offset = trackStateOffset(), track_states = track_model_->stateSize();
  const auto x_track = x.segment(offset, track_states);
  auto xdot_track = xdot.segment(offset, track_states);
  for (size_t i = 0; i < wheelsets_.size(); ++i) ws.turns[i] = turn_state_[i] < 0 ? 0.0 : x[turn_state_[i]];
  xdot.tail(stateSize() - turnStateOffset()).setZero();
  multibody_.beginEvaluation(t, x, ws.mbs);
  wheelsetFrames(t, ws);
  wheelFrames(ws);
  track_model_->railsUnderWheels(t, x_track, xdot_track, ws.frames, ContactProbe(*this, ws), run, ws.track.get(),
                                 ws.rails);
  wheelRailContacts(ws);
  if (speed_control_) applySpeedControl(x, xdot, ws);
  track_model_->trackLoads(x_track, xdot_track, ws.rails, ws.track.get());
  multibody_.applyForceElements(t, x, xdot, ws.mbs);
  multibody_.finishEvaluation(x, xdot, ws.mbs);
}

void RailVehicleSystem::applySpeedControl(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                                          RailVehicleWorkspace& ws) const {
  const auto& c = *speed_control_;
  double v = 0;
  for (const auto& f : ws.frames) v += f.s_rate;
  v /= static_cast<double>(ws.frames.size());
  const int z = speedControlState();
  ws.speed_error = c.target_speed - v;
  ws.traction_force = c.kp * ws.speed_error + c.ki * x[z];
  xdot[z] = ws.speed_error;
  const double share = ws.traction_force / static_cast<double>(wheelsets_.size());
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const int b = wheelsets_[i].body;
    ws.mbs.wrenches[b].moment += share * c.radius[i] * ws.mbs.tree.bodies[b].A_track_body.col(1);
  }
}

void RailVehicleSystem::periodicUpdate(double t, const Eigen::Ref<const Eigen::VectorXd>& x, TrackRunState& run,
                                       RailVehicleWorkspace& ws) const {
  derivative(t, x, ws.xdot_update, ws, &run);  // the forces on the rails at t, inside the open step
  track_model_->closeStep(ws.rails, run);
  derivative(t, x, ws.xdot_update, ws, &run);  // between steps: the rails of the finished step under the wheels
  track_model_->openStep(t, ws.frames, run);
}

}  // namespace railflex::wheelrail
