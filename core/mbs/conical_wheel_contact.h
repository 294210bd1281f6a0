#pragma once
// Wheel-rail contact of a rigid wheelset with conical treads (the linear wheelset model of Klingel /
// Wickens): each wheel touches its rail, a knife edge along the track, at the nominal lateral distance s
// from the track centre line plus the rail's offset (gauge widening, irregularity, track deflection);
// the rolling radius follows the cone, r = r0 - lambda * (outward axle position - s). Everything is
// evaluated in the local track frame at the wheelset's s (RailUnderWheel): curves, cant and gradient
// enter through that frame, so the contact itself is the same as on straight track. The normal force comes from Hertz's
// theory for the penetration (with a small normal damping), the tangential forces from Kalker's linear theory.
// Implemented as a force element so that the general engine treats it like any other.
#include <array>

#include <Eigen/Core>

#include "core/contact/hertz.h"
#include "core/contact/kalker_linear.h"
#include "core/mbs/rigid_body.h"

namespace railflex::mbs {

struct ConicalWheelsetGeometry {
  double radius = 0.46;                 // r0 [m]
  double conicity = 0.05;               // lambda = tan(cone angle)
  double contact_half_distance = 0.75;  // s [m]
  double rail_head_radius = 0.3;        // transverse rail crown radius [m]
};

// The rail under one wheel. Local track frame: origin on the track centre line at the wheelset's s, x
// along the track, y to the left in the (canted) track plane, z normal to it; A_inertial_local turns
// local into inertial axes. The rail crown nominally lies at (0, +-s, 0); (y, z) is its offset.
struct RailUnderWheel {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();                // [m], inertial
  Eigen::Matrix3d A_inertial_local = Eigen::Matrix3d::Identity();  // local -> inertial axes
  double y = 0, z = 0;                                             // crown offset, local axes [m]
  Eigen::Vector3d v_material = Eigen::Vector3d::Zero();            // rail material velocity [m/s], inertial
  // Velocity of the crown point under the moving contact: material velocity plus the geometric rate of
  // the rail position as the contact runs along s (irregularities, cant ramps) [m/s], inertial.
  Eigen::Vector3d v_point = Eigen::Vector3d::Zero();
};

// Everything known about one wheel's contact at one instant (also the output channels).
struct WheelContactState {
  bool in_contact = false;
  Eigen::Vector3d point_track = Eigen::Vector3d::Zero();    // contact point on the wheel, local track frame
  Eigen::Vector3d normal_track = Eigen::Vector3d::UnitZ();  // unit normal, rail -> wheel, local track frame
  Eigen::Vector3d force_track = Eigen::Vector3d::Zero();    // total force of the rail on the wheel, local axes [N]
  double rolling_radius = 0;                                // [m]
  double approach = 0;                                      // penetration along the normal [m]
  double normal_force = 0;                                  // [N]
  contact::HertzContact patch;
  contact::Creepage creepage;
  contact::CreepForce creep_force;  // in the contact frame (x rolling, y lateral, z normal)
};

struct ContactSettings {
  contact::ElasticMaterial material;
  double normal_damping = 1e5;  // [N s/m], dissipates the contact's vertical vibration
};

enum class Side : int { Left = 0, Right = 1 };
inline double sideSign(Side side) {
  return side == Side::Left ? 1.0 : -1.0;
}

// Contact state of one wheel for the wheelset kinematics k (inertial) on `rail`, and the wrench it applies
// (inertial axes, added to `wrench_on_wheelset`).
WheelContactState evaluateConicalContact(const ConicalWheelsetGeometry& g, const ContactSettings& settings, Side side,
                                         const BodyKinematics& k, const RailUnderWheel& rail,
                                         Wrench& wrench_on_wheelset);
// The same on the rigid straight track along the inertial x axis.
WheelContactState evaluateConicalContact(const ConicalWheelsetGeometry& g, const ContactSettings& settings, Side side,
                                         const BodyKinematics& k, Wrench& wrench_on_wheelset);

// Static approach of one wheel carrying `wheel_load` [N] (for the initial state).
double staticApproach(const ConicalWheelsetGeometry& g, const ContactSettings& settings, double wheel_load);

}  // namespace railflex::mbs
