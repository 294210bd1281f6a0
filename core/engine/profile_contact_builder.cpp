#include "core/engine/profile_contact_builder.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "core/profile/standard_profiles.h"

namespace railflex::engine {

namespace {

// A file name relative to the scenario's folder; built-in names stay as they are.
std::string resolve(const std::string& spec, const model::Scenario& s) {
  if (profile::isBuiltInProfile(spec)) return spec;
  const std::filesystem::path p(spec);
  return p.is_relative() && !s.file.empty() ? (s.file.parent_path() / p).string() : spec;
}

}  // namespace

std::shared_ptr<const contact::WheelsetContact> buildProfileContact(const model::Scenario& s, size_t index,
                                                                    double nominal_gauge, IssueList& issues) {
  const model::WheelsetSpec& w = s.wheelsets.at(index);
  const model::WheelsetContactSpec& c = w.contact;
  if (c.model != "profile") return nullptr;
  const std::string at = fmt::format("/vehicle/wheelsets/{}/contact", index);
  const size_t problems = issues.issues().size();
  profile::Profile wheel, rail;
  try {
    wheel = profile::profileByNameOrFile(resolve(c.wheel_profile, s), profile::ProfileSide::Wheel, w.radius);
  } catch (const std::exception& e) {
    issues.add(at + "/wheel_profile", e.what());
  }
  try {
    rail = profile::profileByNameOrFile(resolve(c.rail_profile, s), profile::ProfileSide::Rail);
  } catch (const std::exception& e) {
    issues.add(at + "/rail_profile", e.what());
  }
  contact::TrackSection section;
  section.gauge = nominal_gauge;
  try {
    section.rail_inclination = profile::parseRailInclination(c.rail_inclination);
  } catch (const std::invalid_argument& e) {
    issues.add(at + "/rail_inclination", e.what());
  }
  if (issues.issues().size() != problems) return nullptr;

  contact::WheelsetDimensions dims;
  dims.flange_back = c.flange_back;
  dims.nominal_radius = w.radius;
  dims.back_face_y = wheel.back_face_y ? *wheel.back_face_y : -0.070;  // else 70 mm from the taping line
  contact::ContactSettings settings;
  settings.material = {s.contact.E, s.contact.nu};
  settings.normal = c.normal == "hertz" ? contact::NormalMethod::Hertz : contact::NormalMethod::KikPiotrowski;
  settings.tangential =
      c.tangential == "linear" ? contact::TangentialMethod::Linear : contact::TangentialMethod::Fastsim;
  settings.fastsim.mu = c.friction;
  try {
    return std::make_shared<const contact::WheelsetContact>(std::move(wheel), std::move(rail), dims, section, settings);
  } catch (const std::exception& e) {
    issues.add(at, fmt::format("the wheel and rail profiles do not make a contact pair: {}", e.what()));
    return nullptr;
  }
}

}  // namespace railflex::engine
