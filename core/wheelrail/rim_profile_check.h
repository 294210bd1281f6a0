#pragma once
// Does the wheel profile the contact uses match the elastic wheelset's mesh? The profile contact poses
// the scenario's wheel profile on the rim; if that profile is not the one the mesh was made with (another
// nominal radius, taping line or back-to-back distance, another profile, mm read as m), the contact would
// run on a wheel that is not there. Compared: every running-surface node of both rims (section 0) against
// the profile's radius at the node's axial position, R0 - z(u) with u the profile coordinate of the node
// (u = |y| - taping line).
#include <optional>
#include <string>

#include "core/contact/wheelset_contact.h"
#include "core/wheelrail/elastic_rim.h"

namespace railflex::wheelrail {

struct RimProfileMismatch {
  double largest = 0;  // largest |r_node - r_profile| over the nodes the profile spans [m]
  double axial = 0;    // wheelset-frame y of that node [m]
  int compared = 0;    // nodes within the profile's lateral range
  int outside = 0;     // nodes beyond it
};

RimProfileMismatch compareRimWithProfile(const ElasticWheelsetRims& rims, const contact::WheelsetContact& contact);

// A user-facing message when the mismatch exceeds `tolerance` (or no node lies within the profile);
// nullopt when they agree.
std::optional<std::string> rimProfileProblem(const RimProfileMismatch& m, double tolerance);

}  // namespace railflex::wheelrail
