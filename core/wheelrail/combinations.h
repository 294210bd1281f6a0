#pragma once
// The one place that says which combinations of wheelset body, contact model and track model the engine
// refuses (docs/wheelrail.md lists the same). Everything else composes: the wheel-rail layer has no
// per-combination code paths.
#include <optional>
#include <span>
#include <string>

#include "core/wheelrail/track_setup.h"

namespace railflex::wheelrail {

enum class WheelsetKind { Rigid, Elastic };
enum class ContactKind { Conical, Profile };

struct RefusedCombination {
  WheelsetKind wheelset;
  std::optional<ContactKind> contact;  // empty: any contact model
  std::optional<TrackDynamics> track;  // empty: any track model
  const char* field;                   // the scenario field to change, relative to the wheelset or absolute
  const char* reason;
};

// Every refused combination, in the order they are checked.
std::span<const RefusedCombination> refusedCombinations();
// The first refusal that matches, or null.
const RefusedCombination* findRefusal(WheelsetKind wheelset, ContactKind contact, TrackDynamics track);

}  // namespace railflex::wheelrail
