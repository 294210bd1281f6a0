#pragma once
// The multibody system in first-order form x' = f(t, x), x = [q, qdot]: a tree of rigid bodies in
// joint coordinates (multibody_tree.h), the force elements acting on them, gravity, the wheel-rail
// contacts of the wheelsets on the track's route and, for the lumped track models, the rail states.
// Immutable once built; every evaluation works in a caller-owned SystemWorkspace (allocated once per
// run), so one System may serve several runs and threads at once.
//
// Frames: bodies move in the inertial frame (the "track frame" of the body states: x, y horizontal,
// z up). The rails under a wheelset are evaluated at the wheelset's projected s (the point of the
// centre line nearest to its centre, in plan): local track frame there (heading, gradient, cant),
// rails at the gauge plus widening and the irregularities, moved by the track model (docs/track.md
// section 9). Beyond the ends of the route the track continues straight.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/contact/wheelset_contact.h"
#include "core/mbs/conical_wheel_contact.h"
#include "core/mbs/elastic_track_coupling.h"
#include "core/mbs/elastic_wheelset.h"
#include "core/mbs/force_elements/force_element.h"
#include "core/mbs/multibody_tree.h"
#include "core/track/track_geometry.h"
#include "core/track/track_model.h"

namespace railflex::mbs {

// A rigid wheelset body rolling on the track through its two wheel-rail contacts: conical treads
// (`geometry`) or, when `profile` is set, real wheel and rail profiles (profile_wheel_contact.h).
struct WheelsetContact {
  int body = 0;
  ConicalWheelsetGeometry geometry;
  std::shared_ptr<const contact::WheelsetContact> profile;
  double s0 = 0;     // distance along the track at t = 0 [m]
  double speed = 0;  // nominal forward speed: s0 + speed t is the first guess of the projection [m/s]
  // Elastic wheelset (the body is an elastic body of the tree): its rim structure; null = rigid.
  std::shared_ptr<const ElasticWheelsetRims> rims;
  std::vector<ElasticControlNode> control_nodes;  // output points of an elastic wheelset
};

// A force element between two tree bodies (index -1: the ground), with its internal states at
// `state_offset` in the state vector.
struct ForceElementSlot {
  std::shared_ptr<const ForceElement> element;
  int body_a = -1, body_b = -1;
  int state_offset = 0;
};

// The track: geometry (always) and the dynamic model under the wheels. Rigid: the rails are fixed.
// Massless: rail DOFs q with C q' + K q = f (first order; the rail velocity is solved together with the
// contact force, which is affine in it). Inertial: M q'' + C q' + K q = f. DOFs and matrices come from
// track::LumpedTrack; the rail displacements are relative to the rail's rest position under its own
// weight (no gravity acts on the rail DOFs). Elastic: track::ElasticTrack stepped outside the ODE state by
// an ElasticTrackRun (elastic_track_coupling.h) in lockstep with the vehicle integrator.
enum class TrackDynamics { Rigid, Massless, Inertial, Elastic };

struct TrackSetup {
  std::shared_ptr<const track::TrackGeometry> geometry;  // null: straight along the inertial x axis
  double nominal_gauge = 1.435;                          // gauge the wheels' contact distance is set for [m]
  TrackDynamics dynamics = TrackDynamics::Rigid;
  std::shared_ptr<const track::TrackModel> model;      // massless / inertial
  Eigen::VectorXd initial_q;                           // initial rail displacements (model DOFs)
  std::shared_ptr<const track::ElasticTrack> elastic;  // elastic (model is the same object)
  ElasticTrackSettings elastic_settings;
};

// The local track frame at one s (extrapolated straight beyond the route's ends).
struct TrackFrame {
  double s = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();                    // centre line point [m]
  Eigen::Matrix3d A_inertial_local = Eigen::Matrix3d::Identity();      // Rz(heading) Ry(-gradient) Rx(cant angle)
  double heading = 0, curvature = 0, cant_angle = 0, dcant_angle = 0;  // [rad], [1/m], [rad], [rad/m]
  double gauge = 1.435, dgauge = 0;                                    // [m], [-]
  double gradient = 0;
};

// The local track frame of `track` at s (what System::trackFrame gives; also for drawing the route).
TrackFrame trackFrameAt(const TrackSetup& track, double s);

// A body's position and motion relative to the track (the output channels).
struct TrackRelative {
  double s = 0;                                       // projected distance along the track [m]
  Eigen::Vector3d r_local = Eigen::Vector3d::Zero();  // centre of mass in the local track frame [m]
  Eigen::Vector3d v_local = Eigen::Vector3d::Zero();  // its velocity in local axes [m/s]
  double yaw = 0, roll = 0;                           // relative to the heading and the cant angle [rad]
};

// The rail state under one wheel (output channels): displacement by the track model, force on the rail.
struct RailPointState {
  double y = 0, z = 0;          // rail displacement by the track model, local axes [m]
  double vy = 0, vz = 0;        // [m/s]
  double dy_ds = 0, dz_ds = 0;  // slope of the displacement along the track under the moving contact [-]
  Eigen::Vector3d force_local = Eigen::Vector3d::Zero();  // force of the wheel on the rail, local axes [N]
};

struct SystemWorkspace {
  TreeWorkspace tree;
  std::vector<Wrench> wrenches;
  std::vector<ForceElementResult> elements;
  std::vector<std::array<WheelContactState, 2>> contacts;  // per wheelset: left, right
  std::vector<TrackFrame> frames;                          // per wheelset: track frame at its s
  bool frames_valid = false;                               // frames hold a previous evaluation (projection guess)
  std::vector<std::array<RailPointState, 2>> rails;        // per wheelset: left, right
  Eigen::VectorXd track_force;                             // generalized force on the track DOFs
  std::vector<std::shared_ptr<contact::ContactWorkspace>> profile_contact;  // per wheelset with profiles
  // Elastic track: the run's track state (null: the rails at the static deflection, e.g. for a snapshot).
  std::shared_ptr<ElasticTrackRun> elastic_run;
  ElasticContactScratch elastic_scratch;
  std::vector<std::array<WheelPose, 2>> wheel_poses;  // per wheelset: elastic profile pose, left, right
};

class System {
 public:
  // State vector: [q (n), qdot (n), force element states, track states].
  System(MultibodyTree tree, std::vector<WheelsetContact> wheelsets, std::vector<ForceElementSlot> elements,
         ContactSettings contact, double gravity, TrackSetup track = {});

  int stateSize() const { return 2 * tree_.coordinateCount() + element_states_ + track_states_; }
  const std::vector<ForceElementSlot>& forceElements() const { return elements_; }
  const MultibodyTree& tree() const { return tree_; }
  const std::vector<WheelsetContact>& wheelsets() const { return wheelsets_; }
  const ContactSettings& contactSettings() const { return contact_; }
  double gravity() const { return gravity_; }
  const TrackSetup& track() const { return track_; }
  int trackStateOffset() const { return 2 * tree_.coordinateCount() + element_states_; }

  // The local track frame at s, and a point's projection on the centre line (Newton from s_guess).
  TrackFrame trackFrame(double s) const;
  double project(const Eigen::Vector3d& p_inertial, double s_guess) const;
  TrackRelative relativeToTrack(const BodyKinematics& k, double s_guess) const;

  SystemWorkspace makeWorkspace() const;
  Eigen::VectorXd initialState() const;
  // x' = f(t, x); afterwards `ws` holds the body kinematics, contact and rail states at (t, x).
  void derivative(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                  SystemWorkspace& ws) const;

  // Elastic track (elastic_track_coupling.cpp): the per-run track state, at rest at the static deflection.
  bool hasElasticTrack() const { return track_.dynamics == TrackDynamics::Elastic; }
  std::shared_ptr<ElasticTrackRun> makeElasticTrackRun() const;
  // Route s of every contact point (c = 2 i + side) at t + h from the evaluation in ws (at t).
  void elasticContactPositions(const SystemWorkspace& ws, double h, std::vector<double>& s_contact) const;
  // The contact forces on the rails (F[2c] = y, F[2c+1] = z) of the evaluation in ws.
  void elasticContactForces(const SystemWorkspace& ws, Eigen::VectorXd& F) const;

 private:
  // The contact of one wheel by the wheelset's contact model; adds its wrench.
  WheelContactState wheelContact(size_t wheelset, Side side, const BodyKinematics& k, const RailUnderWheel& rail,
                                 SystemWorkspace& ws, Wrench& wrench) const;
  RailUnderWheel railUnderWheel(const TrackFrame& f, const WheelsetContact& w, Side side, double s_rate,
                                const RailPointState& rail) const;
  void wheelsetContacts(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot,
                        SystemWorkspace& ws) const;
  // Contacts on the elastic track: all wheels at once through the rail flexibility (elastic_track_coupling.cpp).
  void elasticTrackContacts(double t, SystemWorkspace& ws) const;
  // Elastic wheelsets: the posed wheel's kinematics for the contact, and the contact force onto the rim.
  const BodyKinematics& contactKinematics(size_t wheelset, Side side, SystemWorkspace& ws, BodyKinematics& posed) const;
  void applyElasticContact(size_t wheelset, Side side, const RailUnderWheel& rail, const Wrench& on_posed,
                           const BodyKinematics& posed, SystemWorkspace& ws) const;
  // A force element end on an elastic body acts at the node nearest to its attachment point.
  const BodyKinematics& elementEndKinematics(int body, int node, SystemWorkspace& ws, BodyKinematics& moved) const;
  void applyElementEnd(int body, int node, const Wrench& on_end, const BodyKinematics& moved,
                       SystemWorkspace& ws) const;

  MultibodyTree tree_;
  std::vector<WheelsetContact> wheelsets_;
  std::vector<ForceElementSlot> elements_;
  int element_states_ = 0;
  ContactSettings contact_;
  double gravity_;
  TrackSetup track_;
  int track_dofs_ = 0, track_states_ = 0;
  Eigen::MatrixXd M_inv_, C_, K_;                             // dense track matrices (small lumped models)
  std::vector<std::array<track::RailPointShape, 2>> shapes_;  // per wheelset: left, right rail points
  std::vector<std::array<int, 2>> element_nodes_;  // per force element: node of end a, b on an elastic body, or -1
};

}  // namespace railflex::mbs
