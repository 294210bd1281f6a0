#pragma once
// The track as plain data: route (alignment), irregularities and the track model with its parameters.
// This is what the `track` object of a scenario file holds (schema: core/track/track_schema.h,
// reference: docs/track.md). SI units throughout.
#include <cstdint>
#include <string>
#include <vector>

#include "core/track/alignment.h"

namespace railflex::track {

enum class RouteElementType { Straight, Transition, Curve };

struct RouteElement {
  RouteElementType type = RouteElementType::Straight;
  double length = 0;          // [m]
  double radius = 0;          // curve radius [m] (curves only)
  bool left = true;           // curve direction seen in the direction of travel
  double cant = 0;            // superelevation of the outer rail on a curve [m]
  double gauge_widening = 0;  // on a curve [m]
  double gradient = 0;        // dz/ds of this element [-]
};

// One row of a route given as a table of curvature and cant against s (linear in between).
struct RouteTablePoint {
  double s = 0;          // [m]
  double curvature = 0;  // [1/m], positive turning left
  double cant = 0;       // signed superelevation [m], positive lifts the right rail
};

struct RouteSpec {
  AlignmentStart start;
  std::vector<RouteElement> elements;  // either elements ...
  std::vector<RouteTablePoint> table;  // ... or a table (filled from table_file when given)
  std::string table_file;              // CSV with columns s, curvature, cant
  double gauge = 1.435;                // nominal gauge [m]
  double rail_distance = 1.5;          // distance between rail centres, for the cant angle [m]
  double inclination = 0.025;          // rail inclination angle (1:40 is 0.025) [rad]
};

enum class IrregularitySource { None, Psd, Measured };

struct IrregularitySpec {
  IrregularitySource source = IrregularitySource::None;
  std::string spectrum = "ore_b176_low";  // ore_b176_low|ore_b176_high|fra_class_1..6|table
  std::string table_file;                 // user PSD table (spectrum "table")
  double wavelength_min = 1.0;            // synthesis band [m]
  double wavelength_max = 120.0;          // [m]
  std::uint64_t seed = 1;
  double ds = 0.05;    // sampling step of the synthesized signals [m]
  double scale = 1.0;  // amplitude factor on every channel [-]
  std::string file;    // measured irregularities (CSV)
};

struct MasslessRailSpec {
  double vertical_stiffness = 1.0e8;  // [N/m] per wheel
  double vertical_damping = 1.0e5;    // [N s/m]
  double lateral_stiffness = 5.0e7;   // [N/m]
  double lateral_damping = 5.0e4;     // [N s/m]
};

struct InertialRailSpec {
  bool per_wheel = false;             // one rail body per wheel (true) or per wheelset (false)
  double mass = 200.0;                // [kg] per rail body
  double vertical_stiffness = 1.0e8;  // [N/m] per wheel
  double vertical_damping = 1.0e5;    // [N s/m]
  double lateral_stiffness = 5.0e7;   // [N/m]
  double lateral_damping = 5.0e4;     // [N s/m]
};

struct RailSection {
  std::string name = "60E1";
  double E = 2.1e11;                   // [Pa]
  double G = 8.1e10;                   // [Pa]
  double density = 7850.0;             // [kg/m^3]
  double area = 76.70e-4;              // [m^2]
  double I_vertical = 3038.3e-8;       // second moment for vertical bending (about the horizontal axis) [m^4]
  double I_lateral = 512.3e-8;         // second moment for lateral bending [m^4]
  double J_torsion = 2.1e-6;           // St Venant torsion constant (approximate) [m^4]
  double shear_factor_vertical = 0.4;  // Timoshenko shear coefficient [-]
  double shear_factor_lateral = 0.5;   // [-]
  double foot_depth = 0.081;           // distance from the neutral axis down to the rail foot (pad) [m]
};

// The standard rail sections. Known names: 60E1, UIC60, 54E1.
RailSection railSection(const std::string& name);

struct PadSpec {
  double vertical_stiffness = 3.5e8;  // [N/m] per rail seat
  double vertical_damping = 3.0e4;    // [N s/m]
  double lateral_stiffness = 1.0e8;   // [N/m]
  double lateral_damping = 3.0e4;     // [N s/m]
  double roll_stiffness = 2.0e5;      // rail roll on the pad [N m/rad]
  // Nonlinear vertical characteristic: compression [m] -> force [N] pairs (piecewise linear, through 0);
  // empty means linear. The linear track matrices use its slope at the static preload point.
  std::vector<double> table_deflection;
  std::vector<double> table_force;
  double preload = 0;  // static force per rail seat where the table is linearized [N]
};

struct SleeperSpec {
  double mass = 300.0;          // whole sleeper [kg]
  double roll_inertia = 100.0;  // about the track axis [kg m^2]
};

struct BallastSpec {
  double vertical_stiffness = 5.0e7;  // per rail seat [N/m]
  double vertical_damping = 5.0e4;    // per rail seat [N s/m]
  double lateral_stiffness = 5.0e7;   // per sleeper [N/m]
  double lateral_damping = 5.0e4;     // per sleeper [N s/m]
};

enum class EndCondition { Clamped, Pinned, Free };

struct ElasticTrackSpec {
  RailSection rail;
  PadSpec pad;
  SleeperSpec sleeper;
  BallastSpec ballast;
  double sleeper_spacing = 0.6;  // [m]
  double element_length = 0.15;  // rail element length; sleeper_spacing / element_length must be an integer [m]
  int sleepers = 80;             // sleepers in the finite section
  EndCondition ends = EndCondition::Clamped;
  bool moving_section = true;            // the section follows the vehicle (docs/track.md)
  double time_step = 1e-4;               // fixed step of a coupled run [s]
  double deformation_output_rate = 100;  // deformation samples in a run's result file [Hz]; 0: none
};

enum class TrackModelType { Rigid, Massless, Inertial, Elastic };

struct TrackModelSpec {
  TrackModelType type = TrackModelType::Rigid;
  MasslessRailSpec massless;
  InertialRailSpec inertial;
  ElasticTrackSpec elastic;
};

struct TrackDescription {
  RouteSpec route;
  IrregularitySpec irregularities;
  TrackModelSpec model;
  double rail_head_radius = 0.3;  // transverse radius of the rail crown for the conical wheel contact [m]
  double length = 100;            // track drawn in the 3D view; the straight of a scenario without a route [m]
};

// The alignment of a route: elements are turned into segments (transitions take their curvature, cant
// and widening from the neighbouring elements), a table into one segment per table interval.
Alignment buildAlignment(const RouteSpec& route);

}  // namespace railflex::track
