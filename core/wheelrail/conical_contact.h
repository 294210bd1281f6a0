#pragma once
// Wheel-rail contact of a rigid wheelset with conical treads (the linear wheelset model of Klingel /
// Wickens): each wheel touches its rail, a knife edge along the track, at the nominal lateral distance s
// from the track centre line plus the rail's offset (gauge widening, irregularity, track deflection);
// the rolling radius follows the cone, r = r0 - lambda * (outward axle position - s). Everything is
// evaluated in the local track frame at the wheelset's s (RailUnderWheel): curves, cant and gradient
// enter through that frame, so the contact itself is the same as on straight track. The normal force comes from Hertz's
// theory for the penetration (with a small normal damping), the tangential forces from Kalker's linear theory.
// ConicalContactModel (contact_model.h) is its wheel-rail contact model.
#include <array>

#include <Eigen/Core>

#include "core/mbs/rigid_body.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

struct ConicalWheelsetGeometry {
  double radius = 0.46;                 // r0 [m]
  double conicity = 0.05;               // lambda = tan(cone angle)
  double contact_half_distance = 0.75;  // s [m]
  double rail_head_radius = 0.3;        // transverse rail crown radius [m]
};

// Contact state of one wheel for the wheelset kinematics k (inertial) on `rail`, and the wrench it applies
// (inertial axes, added to `wrench_on_wheelset`).
WheelContactState evaluateConicalContact(const ConicalWheelsetGeometry& g, const WheelRailMaterial& settings, Side side,
                                         const mbs::BodyKinematics& k, const RailUnderWheel& rail,
                                         mbs::Wrench& wrench_on_wheelset);
// The same on the rigid straight track along the inertial x axis.
WheelContactState evaluateConicalContact(const ConicalWheelsetGeometry& g, const WheelRailMaterial& settings, Side side,
                                         const mbs::BodyKinematics& k, mbs::Wrench& wrench_on_wheelset);

// Static approach of one wheel carrying `wheel_load` [N] (for the initial state).
double staticApproach(const ConicalWheelsetGeometry& g, const WheelRailMaterial& settings, double wheel_load);

}  // namespace railflex::wheelrail
