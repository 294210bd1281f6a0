#include "core/wheelrail/combinations.h"

namespace railflex::wheelrail {

namespace {
// Why it is refused: the elastic track's implicit force solve does not yet take the wheel's own
// flexibility under the contact.
constexpr RefusedCombination kRefused[] = {
    {WheelsetKind::Elastic, std::nullopt, TrackDynamics::Elastic, "/track/model/type",
     "elastic wheelsets on the elastic track are not coupled yet: use a rigid wheelset or another track model"},
};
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
