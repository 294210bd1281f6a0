#pragma once
// Multipoint wheel-rail contact of one wheelset on one straight track section: contact search (every
// contact point of each wheel), normal contact (Hertz or Kik-Piotrowski per patch), creepage and tangential
// forces (linear Kalker or FASTSIM). Frames: track frame of DESIGN.md (x along the track, y left, z up);
// profiles in the internal convention of docs/profiles.md (left side; the right side is mirrored).
// Per-step use: build a WheelsetContact once (allocates), then evaluate() with a ContactWorkspace
// (allocation-free).
#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/contact/fastsim.h"
#include "core/contact/hertz.h"
#include "core/contact/kalker_linear.h"
#include "core/contact/kik_piotrowski.h"
#include "core/profile/profile.h"

namespace railflex::contact {

struct TrackSection {
  double gauge = 1.435;           // between the rails' gauge points [m]
  double gauge_height = 0.014;    // gauge point below the top of rail [m]
  double rail_inclination = 0.0;  // applied to the rail profile, head turned toward the centre [rad]
  double cant = 0.0;              // rotation of the section about x (positive lifts the left rail) [rad]
};

struct WheelsetDimensions {
  double flange_back = 1.360;    // distance between the wheels' inner (back) faces [m]
  double nominal_radius = 0.46;  // rolling radius at the taping line [m]
  double back_face_y = -0.070;   // back face coordinate in the wheel profile (default: 70 mm to the flange)
};

// Wheelset position in the track frame: lateral y, vertical z of the axle centre relative to its nominal
// height (nominal radius above the top of rail), roll about x, yaw about z [m, rad].
struct WheelsetPose {
  double y = 0, z = 0, roll = 0, yaw = 0;
};

struct WheelsetMotion {
  double speed = 0;  // forward speed V [m/s]
  double omega = 0;  // wheelset spin about its axle, positive for forward rolling [rad/s]
  double lateral_velocity = 0, yaw_rate = 0;
  // Roll rate about the track's x and vertical velocity (track plane normal) of the wheelset centre: small
  // for a rigid wheelset, but an elastic wheel's profile rolls and bounces with its modes, and leaving
  // them out of the contact point's velocity couples the modes non-conservatively (they flutter).
  double roll_rate = 0, vertical_velocity = 0;
};

enum class NormalMethod { Hertz, KikPiotrowski };
enum class TangentialMethod { None, Linear, Fastsim };

struct ContactSettings {
  ElasticMaterial material;
  NormalMethod normal = NormalMethod::KikPiotrowski;
  TangentialMethod tangential = TangentialMethod::Fastsim;
  KikPiotrowskiSettings kp;
  FastsimSettings fastsim;
  int strips = 24;                    // strips per patch (Kik-Piotrowski separation; Hertz ellipse for FASTSIM)
  double search_step = 1e-3;          // coarse lateral search step along the wheel profile [m]
  double hertz_min_curvature = 0.05;  // lower bound of B for conformal Hertz contacts [1/m]
};

inline constexpr int kMaxPatches = 4;  // per wheel

struct PatchResult {
  Eigen::Vector3d p_track = Eigen::Vector3d::Zero();   // contact (deepest) point
  Eigen::Vector3d n_track = Eigen::Vector3d::Zero();   // normal, from the rail into the wheel
  Eigen::Vector3d tx_track = Eigen::Vector3d::Zero();  // rolling direction in the contact plane
  Eigen::Vector3d ty_track = Eigen::Vector3d::Zero();  // lateral direction in the contact plane (n x tx)
  double y_wheel = 0, y_rail = 0;                      // lateral coordinate in the source profile files [m]
  double contact_angle = 0;                            // rail surface slope angle, positive toward the flange [rad]
  double rolling_radius = 0;                           // [m]
  double approach = 0;                                 // penetration along the normal [m]
  double curvature_sum_x = 0, curvature_sum_y = 0;     // Hertz A and B [1/m]
  double wheel_lateral_curvature = 0, rail_lateral_curvature = 0;  // convex positive [1/m]
  double yaw_shift = 0;  // lead of the contact point ahead of its wheel circle centre (yaw) [m]
  Creepage creepage;
  NormalPatch normal;
  TangentialResult tangential;
  bool conformal_clamped = false;  // Hertz B was below hertz_min_curvature
  // Load factor of a patch merging into a deeper neighbour over a low ridge (1: a separate patch; 0: merged).
  double merge_fade = 1.0;
  // Force on the wheel in the track frame [N] and spin moment about the normal [N m].
  Eigen::Vector3d force_track() const {
    return normal.normal_force * n_track + tangential.force.fx * tx_track + tangential.force.fy * ty_track;
  }
};

struct WheelResult {
  int count = 0;
  std::array<PatchResult, kMaxPatches> patches;
  Eigen::Vector3d force_track = Eigen::Vector3d::Zero();
  double vertical_shift = 0;  // extra vertical approach of this wheel used by the load solve [m]
};

struct WheelsetResult {
  WheelsetPose pose;
  WheelResult left, right;
};

// Rigid contact geometry of the pair at one lateral shift (contact-geometry functions).
struct RigidContactPoint {
  double y = 0;            // wheelset lateral shift [m]
  double roll = 0, z = 0;  // equilibrium roll and vertical position [rad, m]
  double r_left = 0, r_right = 0;
  double angle_left = 0, angle_right = 0;          // contact angles, positive toward the flange [rad]
  double y_contact_left = 0, y_contact_right = 0;  // contact point lateral position, track frame [m]
};

class WheelsetContact;

// Scratch memory of one evaluation; sized from the WheelsetContact that creates it.
class ContactWorkspace {
 public:
  explicit ContactWorkspace(const WheelsetContact& c);

 private:
  friend class WheelsetContact;
  struct Sample {
    double gap_v, Y;
    bool valid;
  };
  std::vector<Sample> coarse;
  FastsimSettings fastsim;
};

class WheelsetContact {
 public:
  WheelsetContact(profile::Profile wheel, profile::Profile rail, const WheelsetDimensions& dims,
                  const TrackSection& track, const ContactSettings& settings);

  // Contact at a given pose (penetration from the pose); no allocation.
  void evaluate(const WheelsetPose& pose, const WheelsetMotion& motion, ContactWorkspace& ws,
                WheelsetResult& out) const;

  // One wheel only (side +1 left, -1 right), as evaluate() gives it; for callers that pose each wheel on
  // its own rail (a multibody system with rail offsets per side). No allocation.
  void evaluateWheel(const WheelsetPose& pose, int side, const WheelsetMotion& motion, ContactWorkspace& ws,
                     WheelResult& out) const {
    evaluateWheel(pose, side, 0.0, motion, ws, out);
  }

  // Pose with z and roll from rigid contact (both wheels touching, zero penetration) at y, yaw.
  WheelsetPose rigidPose(double y, double yaw, ContactWorkspace& ws) const;

  // Each wheel pressed with vertical force fz (its approach solved separately, Manchester benchmark
  // definition) at the given pose (z is ignored; each wheel starts from its touching position).
  void evaluateLoaded(const WheelsetPose& pose, double fz, const WheelsetMotion& motion, ContactWorkspace& ws,
                      WheelsetResult& out) const;

  RigidContactPoint rigidContact(double y, ContactWorkspace& ws) const;

  const ContactSettings& settings() const { return settings_; }
  const profile::Profile& wheelProfile() const { return wheel_; }
  const profile::Profile& railProfile() const { return rail_; }
  double railLateralOffset() const { return rail_offset_; }  // track Y of the rail profile origin (left)
  double tapingLineY() const { return taping_y_; }           // wheelset-frame y of the taping line (left)
  const WheelsetDimensions& dimensions() const { return dims_; }
  int coarseSampleCount() const { return static_cast<int>(coarse_u_.size()); }

 private:
  struct Frame;  // pose-dependent axle frame
  struct Locus;  // wheel surface point facing the rail at one profile coordinate
  Frame makeFrame(const WheelsetPose& pose, int side, double extra_drop) const;
  Locus locus(const Frame& f, int side, double u, bool full = true) const;
  void scan(const Frame& f, int side, ContactWorkspace& ws) const;
  double minVerticalGap(const Frame& f, int side, ContactWorkspace& ws, double* u_at = nullptr) const;
  void evaluateWheel(const WheelsetPose& pose, int side, double extra_drop, const WheelsetMotion& motion,
                     ContactWorkspace& ws, WheelResult& out) const;
  // evaluateWheel's phases (wheelset_contact.cpp).
  static constexpr int kMaxCandidates = 32;
  int candidateMinima(const ContactWorkspace& ws, std::array<int, kMaxCandidates>& cand) const;
  double deepestPoint(const Frame& fr, int side, int k0, const ContactWorkspace& ws, double& u_star) const;
  // The profile interval a patch took (from ridge to ridge or where its separation passes the depth) and its
  // deepest point.
  struct PatchWindow {
    double first = 0, second = 0, deepest = 0;
  };
  struct WindowEdge {
    double strips;      // edge of the strips (reaches over a low ridge toward a shallower neighbour)
    double cut;         // edge at the ridge (or where the separation reaches the depth)
    double load_scale;  // 1, or 1 - merge toward a deeper neighbour over a low ridge
  };
  WindowEdge windowEdge(const Frame& fr, int side, int k0, const ContactWorkspace& ws, double u_star, double g_star,
                        double depth, int dir) const;
  double depthEdge(const Frame& fr, int side, double inner, double outer, double g_star, double depth) const;
  void addPatch(const Frame& fr, int side, int k0, const ContactWorkspace& ws,
                std::array<PatchWindow, kMaxPatches>& windows, WheelResult& out) const;
  void interactPatches(WheelResult& out) const;
  void tangentialProblem(const Frame& fr, const WheelsetMotion& motion, ContactWorkspace& ws, WheelResult& out) const;

  profile::Profile wheel_, rail_;
  WheelsetDimensions dims_;
  TrackSection track_;
  ContactSettings settings_;
  double rail_offset_ = 0, rail_top_ = 0, rail_incl_ = 0;
  double taping_y_ = 0;
  std::vector<double> coarse_u_;
};

}  // namespace railflex::contact
