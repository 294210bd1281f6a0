#pragma once
// The real-profile wheel-rail contact of a scenario wheelset (contact "model": "profile"): profiles read
// or generated, the track section of the scenario's track, the contact settings.
#include <memory>

#include "core/base/error.h"
#include "core/contact/wheelset_contact.h"
#include "core/model/scenario.h"

namespace railflex::engine {

// Null (and problems in `issues`, at /vehicle/wheelsets/<index>/contact/...) when a profile cannot be
// read or the inputs do not fit; null without problems for the conical model.
std::shared_ptr<const contact::WheelsetContact> buildProfileContact(const model::Scenario& s, size_t index,
                                                                    double nominal_gauge, IssueList& issues);

}  // namespace railflex::engine
