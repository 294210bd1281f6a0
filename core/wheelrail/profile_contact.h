#pragma once
// Wheel-rail contact of a rigid wheelset with real wheel and rail profiles in the multibody system: the
// multipoint contact of contact::WheelsetContact (contact search for every contact point, Kik-Piotrowski or
// Hertz normal contact, FASTSIM or linear Kalker creep forces; docs/methods/contact.md) evaluated in the
// local track frame at the wheelset's s (RailUnderWheel, as for the conical contact). Each wheel is
// evaluated on its own rail: the wheelset pose relative to that rail is its pose in the local track frame
// minus the rail's offset (gauge widening, irregularities, track deflection), so each rail keeps the
// section's profile and inclination and moves as a rigid profile. Curves and cant enter through the
// local frame. A normal damping along each patch normal (as in the conical model) damps the contact's
// vertical vibration; it never pulls (the normal force stays >= 0).
#include <memory>

#include "core/contact/wheelset_contact.h"
#include "core/mbs/rigid_body.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

// Contact state of one wheel (channels from the patch carrying the largest normal force; forces and
// normal force summed over all patches) and its wrench on the wheelset (inertial axes, added).
WheelContactState evaluateProfileContact(const contact::WheelsetContact& c, const WheelRailMaterial& settings,
                                         Side side, const mbs::BodyKinematics& k, const RailUnderWheel& rail,
                                         contact::ContactWorkspace& ws, mbs::Wrench& wrench_on_wheelset);

// The wheelset resting on rigid, nominal rails at lateral shift y and yaw, carrying `wheelset_load` [N]
// on its two wheels: roll and z (axle centre height relative to the nominal radius above the top of rail;
// negative by the approach). Throws NumericalError when the wheels do not find the rails.
contact::WheelsetPose restingPose(const contact::WheelsetContact& c, double y, double yaw, double wheelset_load,
                                  contact::ContactWorkspace& ws);

}  // namespace railflex::wheelrail
