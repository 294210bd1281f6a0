#include "core/model/track_schema.h"

namespace railflex::model {

using namespace railflex::schema;
namespace pl = railflex::plausible;

using nlohmann::json;

namespace {
using Spec = std::shared_ptr<const ObjectSpec>;

// A stiffness [N/m] or damping [N s/m] of the track's supports, with its plausibility bound.
Field supportStiffness(std::string key, std::string description, double value) {
  return number(std::move(key), "N/m", std::move(description)).defaults(value).positive().upTo(pl::kStiffness);
}
Field supportDamping(std::string key, std::string description, double value) {
  return number(std::move(key), "N s/m", std::move(description)).defaults(value).nonNegative().upTo(pl::kDamping);
}

Spec startSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "route start",
      "Position and heading of the track centre line at s = 0.",
      {number("x", "m", "Start x.").defaults(0.0).magnitude(pl::kTrackDistance),
       number("y", "m", "Start y.").defaults(0.0).magnitude(pl::kTrackDistance),
       number("heading", "rad", "Start heading from the x axis towards y.").defaults(0.0).magnitude(pl::kAngle),
       number("elevation", "m", "Start elevation.").defaults(0.0).magnitude(pl::kElevation)}});
}

Spec elementSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"route element",
                 "One element of the route. A transition is a clothoid whose curvature, cant and gauge widening ramp "
                 "linearly from the previous element's values to the next element's.",
                 {choice("type", {"straight", "transition", "curve"}, "Kind of element.").isRequired(),
                  number("length", "m", "Length along the centre line.").isRequired().positive().upTo(pl::kTrackLength),
                  number("radius", "m", "Radius of a curve (required for curves).")
                      .positive()
                      .atLeast(10.0)
                      .upTo(pl::kCurveRadius),
                  choice("direction", {"left", "right"}, "Direction a curve turns, seen in the direction of travel.")
                      .defaults("left"),
                  number("cant", "m", "Superelevation of the outer rail on a curve.").defaults(0.0).range(0.0, 0.3),
                  number("gauge_widening", "m", "Gauge widening on a curve.").defaults(0.0).range(0.0, 0.05),
                  number("gradient", "", "Vertical gradient dz/ds of the element.").defaults(0.0).range(-0.2, 0.2)}});
}

Spec routeSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"route",
                 "The alignment: either a list of elements or a CSV table of curvature and cant against s "
                 "(columns s [m], curvature [1/m], cant [m, positive lifts the right rail], linear in between).",
                 {object("start", startSpec(), "Where s = 0 lies."),
                  objectArray("elements", elementSpec(), "Straights, transitions and curves in order of s.")
                      .defaults(json::array()),
                  path("table_file", "CSV file with columns s, curvature, cant (instead of elements).")
                      .files("CSV tables (*.csv *.txt);;All files (*)"),
                  number("gauge", "m", "Nominal track gauge.").defaults(1.435).range(0.5, 2.0),
                  number("rail_distance", "m", "Lateral distance between the rail centres (turns cant into an angle).")
                      .defaults(1.5)
                      .range(0.5, 2.5),
                  number("inclination", "rad", "Rail inclination towards the track centre (1:40 = 0.025).")
                      .defaults(0.025)
                      .range(0.0, 0.1)}});
}

Spec irregularitySpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"irregularities",
                 "Track irregularities: vertical profile, lateral alignment, cross level and gauge, synthesized from a "
                 "one-sided PSD or read from measured data.",
                 {choice("source", {"none", "psd", "measured"}, "Where the irregularities come from.").defaults("none"),
                  choice("spectrum",
                         {"ore_b176_low", "ore_b176_high", "fra_class_1", "fra_class_2", "fra_class_3", "fra_class_4",
                          "fra_class_5", "fra_class_6", "table"},
                         "PSD for source psd: ORE B176 low/high level, FRA track classes 1-6, or a user table.")
                      .defaults("ore_b176_low"),
                  path("table_file",
                       "User PSD: CSV with column wavenumber [rad/m] and any of vertical, alignment, "
                       "cross_level, gauge [m^2/(rad/m)].")
                      .files("CSV tables (*.csv *.txt);;All files (*)"),
                  number("wavelength_min", "m", "Shortest wavelength synthesized.")
                      .defaults(1.0)
                      .positive()
                      .upTo(pl::kTrackLength),
                  number("wavelength_max", "m", "Longest wavelength synthesized.")
                      .defaults(120.0)
                      .positive()
                      .upTo(pl::kTrackLength),
                  integer("seed", "Seed of the random phases (same seed, same track).").defaults(1).nonNegative(),
                  number("ds", "m", "Sampling step of the synthesized signals.").defaults(0.05).positive().atMost(1.0),
                  number("scale", "", "Factor on all amplitudes.").defaults(1.0).nonNegative().atMost(1e3),
                  path("file",
                       "Measured irregularities for source measured: CSV with column s and any of vertical_left, "
                       "vertical_right, lateral_left, lateral_right, vertical, alignment, cross_level, gauge [m].")
                      .files("CSV tables (*.csv *.txt);;All files (*)")}});
}

Spec masslessSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"massless rail",
                 "Spring-damper between each wheel and the ground (0-30 Hz studies).",
                 {supportStiffness("vertical_stiffness", "Vertical stiffness per wheel.", 1.0e8),
                  supportDamping("vertical_damping", "Vertical damping per wheel.", 1.0e5),
                  supportStiffness("lateral_stiffness", "Lateral stiffness per wheel.", 5.0e7),
                  supportDamping("lateral_damping", "Lateral damping per wheel.", 5.0e4)}});
}

Spec inertialSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"inertial rail",
                 "A rigid rail body under each wheelset (or each wheel) on springs and dampers (to ~100 Hz).",
                 {choice("per", {"wheelset", "wheel"}, "One rail body per wheelset or per wheel.").defaults("wheelset"),
                  number("mass", "kg", "Mass of one rail body.")
                      .defaults(200.0)
                      .positive()
                      .atLeast(pl::kMinMass.value)
                      .upTo(pl::kMass),
                  supportStiffness("vertical_stiffness", "Vertical stiffness per wheel.", 1.0e8),
                  supportDamping("vertical_damping", "Vertical damping per wheel.", 1.0e5),
                  supportStiffness("lateral_stiffness", "Lateral stiffness per wheel.", 5.0e7),
                  supportDamping("lateral_damping", "Lateral damping per wheel.", 5.0e4)}});
}

Spec railSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "rail",
      "Rail section and material; absent fields take the values of the named section.",
      {choice("section", {"60E1", "UIC60", "54E1"}, "Standard section.").defaults("60E1"),
       number("E", "Pa", "Young's modulus.").positive().atLeast(1e5).upTo(pl::kModulus),
       number("G", "Pa", "Shear modulus.").positive().atLeast(1e5).upTo(pl::kModulus),
       number("density", "kg/m^3", "Density.").positive().atLeast(1.0).upTo(pl::kDensity),
       number("area", "m^2", "Cross-section area.").positive().upTo(pl::kSectionSize),
       number("I_vertical", "m^4", "Second moment of area for vertical bending.").positive().upTo(pl::kSectionSize),
       number("I_lateral", "m^4", "Second moment of area for lateral bending.").positive().upTo(pl::kSectionSize),
       number("J_torsion", "m^4", "St Venant torsion constant.").positive().upTo(pl::kSectionSize),
       number("shear_factor_vertical", "", "Timoshenko shear coefficient, vertical bending.").range(0.05, 1.0),
       number("shear_factor_lateral", "", "Timoshenko shear coefficient, lateral bending.").range(0.05, 1.0),
       number("foot_depth", "m", "Distance from the neutral axis down to the rail foot.")
           .nonNegative()
           .upTo(pl::kSectionSize)}});
}

Spec padSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "rail pad",
      "Rail pad and fastening per rail seat.",
      {supportStiffness("vertical_stiffness", "Vertical stiffness.", 3.5e8),
       supportDamping("vertical_damping", "Vertical damping.", 3.0e4),
       supportStiffness("lateral_stiffness", "Lateral stiffness.", 1.0e8),
       supportDamping("lateral_damping", "Lateral damping.", 3.0e4),
       number("roll_stiffness", "N m/rad", "Rotational stiffness against rail roll.")
           .defaults(2.0e5)
           .nonNegative()
           .upTo(pl::kStiffness),
       vector("table_deflection", 0, "m", "Nonlinear characteristic: compressions (increasing, from 0).")
           .nonNegative()
           .upTo(pl::kSectionSize),
       vector("table_force", 0, "N", "Nonlinear characteristic: forces at those compressions.").magnitude(pl::kForce),
       number("preload", "N", "Static force per rail seat where a nonlinear table is linearized.")
           .defaults(0.0)
           .nonNegative()
           .upTo(pl::kForce)}});
}

Spec sleeperSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{"sleeper",
                                                 "Rigid sleeper.",
                                                 {number("mass", "kg", "Mass of one sleeper.")
                                                      .defaults(300.0)
                                                      .positive()
                                                      .atLeast(pl::kMinMass.value)
                                                      .upTo(pl::kMass),
                                                  number("roll_inertia", "kg m^2", "Roll inertia about the track axis.")
                                                      .defaults(100.0)
                                                      .positive()
                                                      .upTo(pl::kInertia)}});
}

Spec ballastSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"ballast",
                 "Ballast and foundation under the sleepers.",
                 {supportStiffness("vertical_stiffness", "Vertical stiffness per rail seat.", 5.0e7),
                  supportDamping("vertical_damping", "Vertical damping per rail seat.", 5.0e4),
                  supportStiffness("lateral_stiffness", "Lateral stiffness per sleeper.", 5.0e7),
                  supportDamping("lateral_damping", "Lateral damping per sleeper.", 5.0e4)}});
}

Spec elasticSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "elastic track",
      "Rails as Timoshenko beam elements on pads, rigid sleepers and ballast (to ~1-2 kHz).",
      {object("rail", railSpec(), "Rail section and material."), object("pad", padSpec(), "Rail pads."),
       object("sleeper", sleeperSpec(), "Sleepers."), object("ballast", ballastSpec(), "Ballast."),
       number("sleeper_spacing", "m", "Distance between sleepers.").defaults(0.6).positive().upTo(pl::kElementLength),
       number("element_length", "m", "Rail element length; the spacing must be a whole multiple of it.")
           .defaults(0.15)
           .positive()
           .upTo(pl::kElementLength),
       integer("sleepers", "Number of sleepers in the finite section.").defaults(80).atLeast(3).atMost(1e5),
       choice("ends", {"clamped", "pinned", "free"}, "Boundary condition of the rails at the section ends.")
           .defaults("clamped"),
       boolean("moving_section", "The finite section moves with the vehicle (docs/track.md).").defaults(true),
       number("time_step", "s",
              "Fixed step of the track and, in lockstep, of the vehicle integrator in a run (docs/track.md 9.5).")
           .defaults(1.0e-4)
           .positive()
           .atMost(1.0e-3),
       number("deformation_output_rate", "Hz",
              "Rate of the track deformation samples in the result file (/track_deformation); 0: none.")
           .defaults(100.0)
           .nonNegative()
           .upTo(pl::kOutputRate)}});
}

Spec modelSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"track model",
                 "Dynamic model of the track under the wheels.",
                 {choice("type", {"rigid", "massless", "inertial", "elastic"}, "Track model.").defaults("rigid"),
                  object("massless", masslessSpec(), "Parameters of the massless rail."),
                  object("inertial", inertialSpec(), "Parameters of the inertial rail."),
                  object("elastic", elasticSpec(), "Parameters of the elastic track.")}});
}

}  // namespace

std::shared_ptr<const schema::ObjectSpec> trackObjectSpec() {
  static const auto spec = std::make_shared<const ObjectSpec>(ObjectSpec{
      "track",
      "The track under the vehicle: route, irregularities and dynamic track model, and the rail crown radius of "
      "the wheel-rail contact. In a scenario an absent route is a straight line of `length`.",
      {object("route", routeSpec(), "Alignment of the centre line, cant, gauge and inclination."),
       object("irregularities", irregularitySpec(), "Track irregularities."),
       object("model", modelSpec(), "Dynamic track model."),
       number("rail_head_radius", "m", "Transverse radius of the rail crown (Hertz contact of the conical wheels).")
           .defaults(0.3)
           .positive()
           .upTo(pl::kBodyDistance),
       number("length", "m",
              "Length of track drawn in the 3D view; in a scenario without a route, the length of the straight.")
           .defaults(100.0)
           .positive()
           .upTo(pl::kTrackLength)}});
  return spec;
}

}  // namespace railflex::model
