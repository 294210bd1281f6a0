#pragma once
// The consistent unit system an FE file is written in, and the conversion of what was imported from it to
// SI (RailFlex's units inside, DESIGN.md section 4). FE tools carry no units: a model built in millimetres
// has stiffnesses in N/mm, masses in tonnes and stresses in MPa, and its matrices must be scaled together so
// that the physics (the frequencies) is the same.
#include <string>
#include <vector>

#include "core/fe/import/imported_model.h"

namespace railflex::fe::io {

enum class UnitSystem {
  MeterKilogramSecond,            // m-kg-s: N, Pa, kg/m^3 (SI, the default)
  MillimeterTonneSecond,          // mm-t-s: N, MPa, t/mm^3
  MillimeterKilogramMillisecond,  // mm-kg-ms: kN, GPa, kg/mm^3
  InchPoundForceSecond,           // in-lbf-s: lbf, psi, lbf s^2/in (mass), lbf s^2/in^4 (density)
};

// SI value of one unit of each base and derived quantity of a unit system.
struct UnitFactors {
  double length = 1;  // [m]
  double mass = 1;    // [kg]
  double time = 1;    // [s]

  double force() const { return mass * length / (time * time); }        // [N]
  double stiffness() const { return force() / length; }                 // [N/m]
  double stress() const { return force() / (length * length); }         // [Pa]
  double density() const { return mass / (length * length * length); }  // [kg/m^3]
  double frequency() const { return 1 / time; }                         // [Hz]
};

// The accepted names, in the order the documentation and the GUI list them.
const std::vector<std::string>& unitSystemNames();
std::string toString(UnitSystem units);
// Force, stress and density units of the system, for users choosing one: "N, MPa, t/mm^3".
std::string derivedUnits(UnitSystem units);
// Throws InputError naming `file` and `field` and listing the accepted names when `name` is none of them.
UnitSystem parseUnitSystem(const std::string& name, const std::string& file = "", const std::string& field = "units");
UnitFactors unitFactors(UnitSystem units);

// Converts a model read in `units` to SI: node coordinates by the length factor, K by force/length, M by
// mass, the stated frequencies by 1/time, the material's E by the stress and rho by the density factor, and
// the mode shapes by 1/sqrt(mass factor), which keeps Phi^T M Phi (mass-normalized modes stay so).
void convertToSi(ImportedModel& model, UnitSystem units);

}  // namespace railflex::fe::io
