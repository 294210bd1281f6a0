#pragma once
// The rail vehicle on its track in first-order form x' = f(t, x): a multibody system (mbs::MultibodySystem:
// bodies, joints, elastic bodies, force elements, gravity), its wheelsets coupled to the rails by a wheel-rail
// contact model each (contact_model.h) through the wheelset's body model (rigid or elastic rim,
// wheelset_body.h), and a track-under-wheels model (track_under_wheels.h) that owns the rail states. Any
// contact model composes with any wheelset body and any track model.
//
// One evaluation runs named stages over the immutable system and a caller-owned workspace:
//   1. multibody kinematics      (mbs::MultibodySystem::beginEvaluation)
//   2. wheelset frames           the local track frame at each wheelset's projected s, and ds/dt
//   3. wheel frames              each wheel's frame as its contact sees it (posed elastic profile)
//   4. rails under wheels        by the track model, implicit with the wheel-rail forces where it must be
//   5. wheel-rail contacts       per wheel: contact model -> wrench on the wheelset body, force on the rail
//   6. track loads               the forces on the rails into the track's equations
//   7. force elements, accelerations (mbs::MultibodySystem)
// The state vector is [multibody states, track states, turns, speed controller integral (when there is one)]; a track
// model with a run state (the elastic track) is advanced between integrator steps by periodicUpdate. An elastic
// wheelset of the Euler approach (euler_remap.h) has a turn state: the rotation its frame was turned back by, so that
// its wheel's rotation angle is pitch + turn; its rate is zero and eulerRemap() changes it between steps.
//
// Frames: bodies move in the inertial frame (x, y horizontal, z up). The rails under a wheelset are
// evaluated at the wheelset's projected s (the point of the centre line nearest to its centre, in plan):
// local track frame there (heading, gradient, cant), rails at the gauge plus widening and the
// irregularities, moved by the track model (docs/track.md section 9). Beyond the ends of the route the track
// continues straight.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/mbs/multibody_system.h"
#include "core/wheelrail/contact_model.h"
#include "core/wheelrail/control_point.h"
#include "core/wheelrail/elastic_rim.h"
#include "core/wheelrail/euler_remap.h"
#include "core/wheelrail/track_setup.h"
#include "core/wheelrail/track_under_wheels.h"
#include "core/wheelrail/wheelset_body.h"

namespace railflex::wheelrail {

// A wheelset of the vehicle on the track: its body model, its contact model and where it starts.
struct WheelsetOnTrack {
  int body = 0;  // tree body index
  std::shared_ptr<const WheelsetBody> wheelset;
  std::shared_ptr<const WheelRailContactModel> contact;
  double contact_half_distance = 0.75;  // nominal lateral distance of the rail crowns from the centre line [m]
  double s0 = 0;                        // distance along the track at t = 0 [m]
  double speed = 0;  // nominal forward speed: s0 + speed t is the first guess of the projection [m/s]
  std::vector<ElasticControlPoint> control_nodes;  // output points of an elastic wheelset
  // The Euler approach (euler_remap.h): the shift matrix X_p of the wheelset's modes; null: Lagrange.
  std::shared_ptr<const Eigen::MatrixXd> euler_shift;
  EulerCarry euler_carry = EulerCarry::Interpolation;
};

// The speed controller (simulation.speed_control "traction", docs/scenario.md "Constant speed"): a PI law on
// the speed error e = target_speed - v, v the mean forward velocity of the wheelsets along the track (their
// ds/dt), gives the total traction force F = kp e + ki z, z the integral of e (a state of the system, after the
// turns, so that every integrator carries it and a chunked run is the same run). Every wheelset i gets the
// torque (F / N) radius[i] about its axle (body y axis), positive driving; the reaction goes to inertial space.
struct SpeedController {
  double target_speed = 0;     // [m/s]
  double kp = 0;               // [N s/m]
  double ki = 0;               // [N/m]
  std::vector<double> radius;  // per wheelset: nominal rolling radius, force to torque [m]
};

// A body's position and motion relative to the track (the output channels).
struct TrackRelative {
  double s = 0;                                       // projected distance along the track [m]
  Eigen::Vector3d r_local = Eigen::Vector3d::Zero();  // centre of mass in the local track frame [m]
  Eigen::Vector3d v_local = Eigen::Vector3d::Zero();  // its velocity in local axes [m/s]
  double yaw = 0, roll = 0;                           // relative to the heading and the cant angle [rad]
};

// Scratch of the evaluations (allocated once per run); after an evaluation it holds the body kinematics,
// contact and rail states at (t, x). Only recomputable data; the caches are labelled.
struct RailVehicleWorkspace {
  mbs::MultibodyWorkspace mbs;
  std::vector<WheelsetFrame> frames;  // per wheelset
  bool frames_valid = false;          // cache: frames hold a previous evaluation (the projection's first guess)
  std::vector<mbs::BodyKinematics> wheel_frames;                 // per wheel c = 2 i + side: the frame its contact sees
  std::vector<WheelPose> wheel_poses;                            // per wheel: elastic profile pose (zero when rigid)
  std::vector<RailPointState> rails;                             // per wheel
  std::vector<WheelContactState> contacts;                       // per wheel
  std::vector<std::unique_ptr<ContactScratch>> contact_scratch;  // per wheelset
  std::unique_ptr<TrackScratch> track;
  Eigen::VectorXd xdot_update;  // the periodic update's evaluations
  std::vector<double> turns;    // per wheelset: its turn state (0 for the Lagrange approach) [rad]
  EulerRemapWorkspace remap;    // the Euler remap between steps
  double speed_error = 0;       // the speed controller's error e at the evaluation (0 without one) [m/s]
  double traction_force = 0;    // its total traction force F there [N]

  // Forgets the caches: the next evaluation is the one a fresh workspace gives.
  void clearCaches();
};

class RailVehicleSystem {
 public:
  // `speed_control`: null, the vehicle coasts (no controller state).
  RailVehicleSystem(mbs::MultibodySystem multibody, std::vector<WheelsetOnTrack> wheelsets, TrackSetup track,
                    std::optional<SpeedController> speed_control = std::nullopt);

  int stateSize() const {
    return turnStateOffset() + static_cast<int>(euler_.wheelsets().size()) + (speed_control_ ? 1 : 0);
  }
  const mbs::MultibodySystem& multibody() const { return multibody_; }
  const mbs::MultibodyTree& tree() const { return multibody_.tree(); }
  const std::vector<mbs::ForceElementSlot>& forceElements() const { return multibody_.forceElements(); }
  double gravity() const { return multibody_.gravity(); }
  const std::vector<WheelsetOnTrack>& wheelsets() const { return wheelsets_; }
  const TrackSetup& track() const { return track_; }
  const TrackUnderWheels& trackModel() const { return *track_model_; }
  int trackStateOffset() const { return multibody_.stateSize(); }
  int turnStateOffset() const { return multibody_.stateSize() + track_model_->stateSize(); }
  // The remap of the Euler wheelsets between steps (empty when every elastic wheelset is Lagrange).
  const EulerRemap& eulerRemap() const { return euler_; }
  // Index of wheelset i's turn state, or -1 (Lagrange, rigid).
  int turnState(size_t i) const { return turn_state_[i]; }
  // The speed controller, or null; its integral state is the last state entry.
  const SpeedController* speedControl() const { return speed_control_ ? &*speed_control_ : nullptr; }
  int speedControlState() const { return speed_control_ ? stateSize() - 1 : -1; }

  track::TrackFrame trackFrame(double s) const { return track_.route.frameAt(s); }
  double project(const Eigen::Vector3d& p_inertial, double s_guess) const {
    return track_.route.project(p_inertial, s_guess);
  }
  TrackRelative relativeToTrack(const mbs::BodyKinematics& k, double s_guess) const;

  RailVehicleWorkspace makeWorkspace() const;
  Eigen::VectorXd initialState() const;
  // x' = f(t, x) with the track model's run state `run` (null: none; the elastic track then stands at its
  // static deflection); afterwards `ws` holds the body kinematics, contact and rail states at (t, x).
  void derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                  RailVehicleWorkspace& ws, const TrackRunState* run = nullptr) const;

  // The track model's periodic update (updatePeriod() > 0): the vehicle integrator runs at that fixed step
  // and, before each of its steps at time t with state x, calls this to close the track's step at t and open
  // the next one.
  double updatePeriod() const { return track_model_->updatePeriod(); }
  std::unique_ptr<TrackRunState> makeTrackRunState() const { return track_model_->makeRunState(); }
  void periodicUpdate(double t, const Eigen::Ref<const Eigen::VectorXd>& x, TrackRunState& run,
                      RailVehicleWorkspace& ws) const;

 private:
  class ContactProbe;
  std::vector<EulerWheelset> eulerWheelsets();  // and turn_state_
  void wheelsetFrames(double t, RailVehicleWorkspace& ws) const;
  void wheelFrames(RailVehicleWorkspace& ws) const;
  void wheelRailContacts(RailVehicleWorkspace& ws) const;
  void applySpeedControl(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                         RailVehicleWorkspace& ws) const;

  mbs::MultibodySystem multibody_;
  std::vector<WheelsetOnTrack> wheelsets_;
  TrackSetup track_;
  std::shared_ptr<const TrackUnderWheels> track_model_;
  EulerRemap euler_;
  std::vector<int> turn_state_;  // per wheelset
  std::optional<SpeedController> speed_control_;
};

}  // namespace railflex::wheelrail
