#include "core/fe/import/unit_system.h"

#include <cmath>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex::fe::io {
namespace {

constexpr double kInch = 0.0254;                 // [m], exact
constexpr double kPoundForce = 4.4482216152605;  // [N], exact (0.45359237 kg x 9.80665 m/s^2)

}  // namespace

const std::vector<std::string>& unitSystemNames() {
  static const std::vector<std::string> names{"m-kg-s", "mm-t-s", "mm-kg-ms", "in-lbf-s"};
  return names;
}

std::string toString(UnitSystem units) {
  return unitSystemNames()[static_cast<size_t>(units)];
}

std::string derivedUnits(UnitSystem units) {
  switch (units) {
    case UnitSystem::MeterKilogramSecond:
      return "N, Pa, kg/m^3";
    case UnitSystem::MillimeterTonneSecond:
      return "N, MPa, t/mm^3";
    case UnitSystem::MillimeterKilogramMillisecond:
      return "kN, GPa, kg/mm^3";
    case UnitSystem::InchPoundForceSecond:
      return "lbf, psi, lbf s^2/in^4";
  }
  return {};
}

UnitSystem parseUnitSystem(const std::string& name, const std::string& file, const std::string& field) {
  const auto& names = unitSystemNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) return static_cast<UnitSystem>(i);
  throw InputError(file, field,
                   fmt::format("unknown unit system \"{}\"; expected one of {} (length-mass-time of the file)", name,
                               fmt::join(names, ", ")));
}

UnitFactors unitFactors(UnitSystem units) {
  switch (units) {
    case UnitSystem::MeterKilogramSecond:
      return {1.0, 1.0, 1.0};
    case UnitSystem::MillimeterTonneSecond:
      return {1e-3, 1e3, 1.0};
    case UnitSystem::MillimeterKilogramMillisecond:
      return {1e-3, 1.0, 1e-3};
    case UnitSystem::InchPoundForceSecond:  // the mass unit is the one a pound-force accelerates by 1 in/s^2
      return {kInch, kPoundForce / kInch, 1.0};
  }
  return {};
}

void convertToSi(ImportedModel& model, UnitSystem units) {
  if (units == UnitSystem::MeterKilogramSecond) return;
  const auto f = unitFactors(units);
  for (auto& p : model.mesh.nodes) p *= f.length;
  if (model.hasStiffness()) model.K *= f.stiffness();
  if (model.hasMass()) model.M *= f.mass;
  // A modal coordinate carries sqrt(mass) x length: u = Phi q in file units, and u_SI = L u, q_SI =
  // sqrt(m) L q give Phi_SI = Phi / sqrt(m), so Phi_SI^T M_SI Phi_SI = Phi^T M Phi.
  model.modes /= std::sqrt(f.mass);
  model.frequencies_hz *= f.frequency();
  if (model.material) {
    model.material->E *= f.stress();
    model.material->rho *= f.density();
  }
}

}  // namespace railflex::fe::io
