#include "core/wheelrail/combinations.h"

#include <array>

namespace railflex::wheelrail {

namespace {
// None today: elastic wheelsets on the elastic track run since Park's fixed step splits a step whose Newton
// iteration fails (the wheel's rim vibrating against the rail). A new refusal goes here, with its reason.
constexpr std::array<RefusedCombination, 0> kRefused{};
}  // namespace

std::span<const RefusedCombination> refusedCombinations() {
  return kRefused;
}

const RefusedCombination* findRefusal(WheelsetKind wheelset, ContactKind contact, TrackDynamics track) {
  for (const auto& r : kRefused)
    if (r.wheelset == wheelset && (!r.contact || *r.contact == contact) && (!r.track || *r.track == track)) return &r;
  return nullptr;
}

}  // namespace railflex::wheelrail
