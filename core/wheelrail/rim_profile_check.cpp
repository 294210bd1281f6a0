#include "core/wheelrail/rim_profile_check.h"

#include <cmath>

#include <fmt/format.h>

namespace railflex::wheelrail {

RimProfileMismatch compareRimWithProfile(const ElasticWheelsetRims& rims, const contact::WheelsetContact& contact) {
  RimProfileMismatch m;
  const auto& profile = contact.wheelProfile();
  const double r0 = contact.dimensions().nominal_radius;
  for (Side side : {Side::Left, Side::Right}) {
    const auto& rim = rims.wheel(side);
    for (size_t i = 0; i < rim.y.size(); ++i) {
      const double u = std::abs(rim.y[i]) - contact.tapingLineY();
      double z = 0;
      if (!profile.heightAt(u, z)) {
        ++m.outside;
        continue;
      }
      ++m.compared;
      const double d = std::abs(rim.r[i] - (r0 - z));
      if (d > m.largest) m.largest = d, m.axial = rim.y[i];
    }
  }
  return m;
}

std::optional<std::string> rimProfileProblem(const RimProfileMismatch& m, double tolerance) {
  if (m.compared == 0)
    return std::string(
        "the wheel profile does not reach any running-surface node of the elastic wheelset's mesh: check the "
        "nominal radius, the flange back distance and the profile's units against the wheelset geometry");
  if (m.largest <= tolerance) return std::nullopt;
  return fmt::format(
      "the wheel profile is not the elastic wheelset's rim: at y = {:.1f} mm the mesh's running surface lies "
      "{:.2f} mm from the profile (allowed {:.1f} mm; compare the nominal radius, the flange back distance and "
      "the profile with the wheelset geometry the .rfmodal was reduced from)",
      1e3 * m.axial, 1e3 * m.largest, 1e3 * tolerance);
}

}  // namespace railflex::wheelrail
