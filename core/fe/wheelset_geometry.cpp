#include "core/fe/wheelset_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/profile/standard_profiles.h"

namespace railflex::fe {
namespace {

using namespace railflex::schema;
using Spec = std::shared_ptr<const ObjectSpec>;
using nlohmann::json;

Spec segmentSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "axle segment",
      "A cylindrical piece of the axle. The nodes on its surface form a node set of its name (journals: "
      "the Craig-Bampton interface).",
      {text("name", "Name of the segment and of the node set of its surface, e.g. \"journal_left\".").isRequired(),
       number("length", "m", "Axial length.").isRequired().positive().upTo(plausible::kWheelsetSize),
       number("radius", "m", "Outer radius.").isRequired().positive().upTo(plausible::kWheelsetSize)}});
}

Spec pointSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "profile point",
      "One point of the running surface in the profile frame (unit: profile.unit).",
      {number("y", "", "Lateral coordinate from the taping line, positive towards the flange.").isRequired(),
       number("z", "", "Radial coordinate from the nominal rolling radius, positive outwards.").isRequired()}});
}

Spec profileSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"profile",
                 "Running surface of the wheel as a polyline from the field side to the flange back (every point "
                 "becomes a mesh node of every section), or a standard profile.",
                 {choice("standard", {"none", "S1002"},
                         "A standard profile instead of points: S1002 (EN 13715, flange height 28 mm, thickness "
                         "32.5 mm) sampled every millimetre from S = 60 mm to the back face, with the taping line "
                         "70 mm from the back face; the same profile the wheel-rail contact uses by that name.")
                      .defaults("none"),
                  choice("unit", {"m", "mm"}, "Unit of the point coordinates.").defaults("mm"),
                  objectArray("points", pointSpec(),
                              "At least 2 points, ordered from the field side to the flange (unless `standard`).")}});
}

Spec hubSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"hub",
                 "The wheel hub, pressed on an axle seat.",
                 {number("centre", "m", "Axial distance of the hub centre from the wheelset centre.")
                      .isRequired()
                      .positive()
                      .upTo(plausible::kWheelsetSize),
                  number("width", "m", "Axial width.").isRequired().positive().upTo(plausible::kWheelsetSize),
                  number("radius", "m", "Outer radius.").isRequired().positive().upTo(plausible::kWheelsetSize)}});
}

Spec webSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "web",
      "The wheel web (disc) between hub and rim, a straight radial plate.",
      {number("centre", "m", "Axial distance of the web centre from the wheelset centre.")
           .isRequired()
           .positive()
           .upTo(plausible::kWheelsetSize),
       number("thickness", "m", "Axial thickness.").isRequired().positive().upTo(plausible::kWheelsetSize)}});
}

Spec wheelSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"wheel",
                 "Both wheels (mirror images about the wheelset centre).",
                 {number("tape_distance", "m", "Distance between the taping-line planes of the two wheels.")
                      .defaults(1.5)
                      .positive()
                      .upTo(plausible::kWheelsetSize),
                  number("nominal_radius", "m", "Rolling radius at the taping line.")
                      .defaults(0.46)
                      .positive()
                      .upTo(plausible::kWheelsetSize),
                  object("hub", hubSpec(), "Hub.").isRequired(), object("web", webSpec(), "Web.").isRequired(),
                  number("rim_inner_radius", "m", "Inner radius of the rim.")
                      .isRequired()
                      .positive()
                      .upTo(plausible::kWheelsetSize),
                  object("profile", profileSpec(), "Running surface.").isRequired()}});
}

Spec discSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "brake disc",
      "An axle-mounted brake disc, modelled as a solid ring on the axle.",
      {number("position", "m", "Axial centre y (body frame).").isRequired().magnitude(plausible::kWheelsetSize),
       number("thickness", "m", "Axial thickness.").isRequired().positive().upTo(plausible::kWheelsetSize),
       number("outer_radius", "m", "Outer radius.").isRequired().positive().upTo(plausible::kWheelsetSize)}});
}

Spec axleSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"axle",
                 "The stepped axle, from its left end (y < 0) to its right end; symmetric about y = 0.",
                 {objectArray("segments", segmentSpec(), "Cylindrical segments from left to right.").isRequired(),
                  number("bore_radius", "m", "Radius of the central bore; 0 for a solid axle.")
                      .defaults(0.0)
                      .nonNegative()
                      .upTo(plausible::kWheelsetSize)}});
}

Spec materialSpec() {
  return std::make_shared<ObjectSpec>(ObjectSpec{
      "material",
      "Isotropic linear elastic material of the whole wheelset.",
      {number("E", "Pa", "Young's modulus.").defaults(2.1e11).positive().atLeast(1e5).upTo(plausible::kModulus),
       number("nu", "", "Poisson's ratio.").defaults(0.3).range(0.0, 0.49),
       number("rho", "kg/m^3", "Density.").defaults(7850.0).positive().atLeast(1.0).upTo(plausible::kDensity)}});
}

Spec meshSpec() {
  return std::make_shared<ObjectSpec>(
      ObjectSpec{"mesh",
                 "Mesh parameters.",
                 {number("element_size", "m", "Target element edge length in the cross-section.")
                      .defaults(0.02)
                      .positive()
                      .atLeast(1e-3)
                      .upTo(plausible::kWheelsetSize),
                  number("d_alpha", "rad", "Angular step of the revolution (2 deg = 0.0349066).")
                      .defaults(2.0 * std::numbers::pi / 180.0)
                      .positive()
                      .atMost(std::numbers::pi / 6)
                      .atLeast(1e-3),
                  number("profile_spacing", "m",
                         "Smallest distance between profile points kept as nodes (points closer to the previous kept "
                         "one are skipped; 0 keeps all).")
                      .defaults(0.004)
                      .nonNegative()
                      .upTo(plausible::kWheelsetSize)}});
}

double sum(const std::vector<AxleSegment>& s) {
  double l = 0;
  for (const auto& x : s) l += x.length;
  return l;
}

}  // namespace

double WheelsetGeometry::axleLength() const {
  return sum(axle);
}

double WheelsetGeometry::axleRadiusAt(double y) const {
  double y0 = -0.5 * axleLength();
  for (const auto& s : axle) {
    if (y <= y0 + s.length + 1e-12) return s.radius;
    y0 += s.length;
  }
  return axle.empty() ? 0.0 : axle.back().radius;
}

const schema::ObjectSpec& wheelsetGeometrySchema() {
  static const ObjectSpec spec{
      "wheelset geometry",
      "Geometry, material and mesh parameters of an elastic wheelset (half cross-section revolved "
      "about the axle). Body frame: y along the axle (left positive), wheelset centre at y = 0.",
      {choice("format", {"railflex-wheelset"}, "File type tag (only in a stand-alone wheelset file).")
           .defaults("railflex-wheelset"),
       integer("version", "File format version (only in a stand-alone wheelset file).").defaults(1).range(1, 1),
       object("axle", axleSpec(), "Axle.").isRequired(), object("wheel", wheelSpec(), "Wheels.").isRequired(),
       objectArray("brake_discs", discSpec(), "Axle-mounted brake discs (optional)."),
       object("material", materialSpec(), "Material."), object("mesh", meshSpec(), "Mesh parameters.")}};
  return spec;
}

WheelsetGeometry wheelsetGeometryFromJson(const json& j, const std::string& file, const std::string& pointer) {
  IssueList issues(file);
  const json n = normalize(j, wheelsetGeometrySchema(), pointer, issues);
  issues.throwIfAny();
  WheelsetGeometry g;
  for (const auto& s : n["axle"]["segments"])
    g.axle.push_back({s["name"].get<std::string>(), s["length"].get<double>(), s["radius"].get<double>()});
  g.bore_radius = n["axle"]["bore_radius"].get<double>();
  const auto& w = n["wheel"];
  g.wheel.tape_distance = w["tape_distance"];
  g.wheel.nominal_radius = w["nominal_radius"];
  g.wheel.hub_centre = w["hub"]["centre"];
  g.wheel.hub_width = w["hub"]["width"];
  g.wheel.hub_radius = w["hub"]["radius"];
  g.wheel.web_centre = w["web"]["centre"];
  g.wheel.web_thickness = w["web"]["thickness"];
  g.wheel.rim_inner_radius = w["rim_inner_radius"];
  const double unit = w["profile"]["unit"] == "mm" ? 1e-3 : 1.0;
  if (w["profile"]["standard"] == "S1002") {
    if (!w["profile"]["points"].empty())
      issues.add(pointer + "/wheel/profile/points", "give either points or a standard profile, not both");
    // EN 13715 lateral coordinate S (positive away from the flange), F(S) positive outwards (larger radius).
    for (int s_mm = 60; s_mm >= -70; --s_mm) g.wheel.profile.emplace_back(-1e-3 * s_mm, 1e-3 * profile::s1002F(s_mm));
  }
  for (const auto& p : w["profile"]["points"])
    g.wheel.profile.emplace_back(unit * p["y"].get<double>(), unit * p["z"].get<double>());
  for (const auto& d : n["brake_discs"])
    g.brake_discs.push_back(
        {d["position"].get<double>(), d["thickness"].get<double>(), d["outer_radius"].get<double>()});
  g.material = {n["material"]["E"], n["material"]["nu"], n["material"]["rho"]};
  g.mesh.element_size = n["mesh"]["element_size"];
  g.mesh.d_alpha = n["mesh"]["d_alpha"];
  g.mesh.profile_spacing = n["mesh"]["profile_spacing"];

  // Geometric consistency, each rule naming the field to fix.
  const std::string wp = pointer + "/wheel";
  const auto& wh = g.wheel;
  if (g.axle.size() < 1) issues.add(pointer + "/axle/segments", "expected at least one segment");
  for (size_t i = 0; i < g.axle.size(); ++i)
    if (g.axle[i].radius <= g.bore_radius)
      issues.add(fmt::format("{}/axle/segments/{}/radius", pointer, i),
                 fmt::format("must exceed the bore radius {} m", g.bore_radius));
  if (wh.profile.size() < 2) issues.add(wp + "/profile/points", "expected at least 2 points");
  for (size_t i = 1; i < wh.profile.size(); ++i)
    if (!(wh.profile[i].x() > wh.profile[i - 1].x()))
      issues.add(fmt::format("{}/profile/points/{}/y", wp, i),
                 "expected y larger than at the previous point (points ordered from the field side to the flange)");
  if (issues.empty()) {
    const double half = 0.5 * g.axleLength();
    const double hub_lo = wh.hub_centre - 0.5 * wh.hub_width, hub_hi = wh.hub_centre + 0.5 * wh.hub_width;
    if (hub_hi >= half) issues.add(wp + "/hub", fmt::format("the hub reaches beyond the axle end at {} m", half));
    const double seat = g.axleRadiusAt(hub_lo + 1e-9);
    if (std::abs(g.axleRadiusAt(hub_hi - 1e-9) - seat) > 1e-12)
      issues.add(wp + "/hub", "the hub must sit on one axle segment (a seat) of constant radius");
    if (wh.hub_radius <= seat) issues.add(wp + "/hub/radius", fmt::format("must exceed the seat radius {} m", seat));
    double zmin = 1e9, ymin = 1e9, ymax = -1e9;
    for (const auto& p : wh.profile) {
      zmin = std::min(zmin, p.y());
      ymin = std::min(ymin, p.x());
      ymax = std::max(ymax, p.x());
    }
    if (wh.rim_inner_radius <= wh.hub_radius)
      issues.add(wp + "/rim_inner_radius", fmt::format("must exceed the hub radius {} m", wh.hub_radius));
    if (wh.rim_inner_radius >= wh.nominal_radius + zmin)
      issues.add(wp + "/rim_inner_radius",
                 fmt::format("must be below the lowest running-surface radius {} m", wh.nominal_radius + zmin));
    // Rim axial extent in |y| (the flange side, larger profile y, lies towards the centre).
    const double rim_lo = 0.5 * wh.tape_distance - ymax, rim_hi = 0.5 * wh.tape_distance - ymin;
    const double web_lo = wh.web_centre - 0.5 * wh.web_thickness, web_hi = wh.web_centre + 0.5 * wh.web_thickness;
    if (web_lo < std::max(rim_lo, hub_lo) || web_hi > std::min(rim_hi, hub_hi))
      issues.add(wp + "/web", fmt::format("the web [{:.4f}, {:.4f}] m must lie within both the hub [{:.4f}, {:.4f}] "
                                          "m and the rim [{:.4f}, {:.4f}] m",
                                          web_lo, web_hi, hub_lo, hub_hi, rim_lo, rim_hi));
    if (rim_lo <= 0) issues.add(wp + "/tape_distance", "the rims overlap at the wheelset centre");
    for (size_t i = 0; i < g.brake_discs.size(); ++i) {
      const auto& d = g.brake_discs[i];
      const double lo = std::abs(d.position) - 0.5 * d.thickness, hi = std::abs(d.position) + 0.5 * d.thickness;
      const auto at = fmt::format("{}/brake_discs/{}", pointer, i);
      if (hi >= hub_lo && lo <= hub_hi) issues.add(at, "overlaps a wheel hub");
      if (hi >= half) issues.add(at, "reaches beyond the axle end");
      if (lo <= 0 && hi >= 0 && std::abs(d.position) > 0) issues.add(at, "crosses the wheelset centre");
      if (std::abs(g.axleRadiusAt(d.position - 0.5 * d.thickness + 1e-9) -
                   g.axleRadiusAt(d.position + 0.5 * d.thickness - 1e-9)) > 1e-12)
        issues.add(at, "must sit on one axle segment of constant radius");
      if (d.outer_radius <= g.axleRadiusAt(d.position)) issues.add(at + "/outer_radius", "must exceed the axle radius");
    }
  }
  issues.throwIfAny();
  return g;
}

WheelsetGeometry readWheelsetFile(const std::filesystem::path& file) {
  return wheelsetGeometryFromJson(readJsonFile(file), file.string());
}

}  // namespace railflex::fe
