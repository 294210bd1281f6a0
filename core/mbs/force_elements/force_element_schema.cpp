#include "core/mbs/force_elements/force_element_schema.h"

#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "core/mbs/force_elements/bump_stop.h"
#include "core/mbs/force_elements/bushing.h"
#include "core/mbs/force_elements/friction_damper.h"
#include "core/mbs/force_elements/point_to_point.h"
#include "core/mbs/force_elements/series_spring_damper.h"

namespace railflex::mbs {

using nlohmann::json;
using schema::Field;
using schema::ObjectSpec;

namespace {

std::shared_ptr<const ObjectSpec> tableSpec(std::string name, std::string x_unit, std::string y_unit,
                                            std::string what) {
  return std::make_shared<const ObjectSpec>(
      ObjectSpec{std::move(name),
                 "Piecewise-linear characteristic: " + what +
                     ". At least two points, x strictly increasing; linear between the points.",
                 {schema::vector("x", 0, std::move(x_unit), "Abscissae, strictly increasing.").defaults(json::array()),
                  schema::vector("y", 0, std::move(y_unit), "Values at the abscissae.").defaults(json::array()),
                  schema::choice("extrapolation", {"linear", "constant"},
                                 "Beyond the ends: continue the end segment (linear) or hold the end value (constant).")
                      .defaults("linear")}});
}

std::vector<Field> commonFields(const std::string& type) {
  return {schema::choice("type", {type}, "Element type.").isRequired(),
          schema::text("name", "Unique name; also the group of the element's result channels.").isRequired(),
          schema::text("body_a", "Body of end a, or \"ground\".").defaults(kGroundBody),
          schema::vector("point_a", 3, "m", "Attachment point in the frame of body a.")
              .defaults(json::array({0, 0, 0}))
              .magnitudes({plausible::kTrackDistance, plausible::kBodyDistance, plausible::kBodyDistance}),
          schema::text("body_b", "Body of end b, or \"ground\".").defaults(kGroundBody),
          schema::vector("point_b", 3, "m", "Attachment point in the frame of body b.")
              .defaults(json::array({0, 0, 0}))
              .magnitudes({plausible::kTrackDistance, plausible::kBodyDistance, plausible::kBodyDistance})};
}

ObjectSpec makeSpec(const std::string& type, std::string description, std::vector<Field> own) {
  ObjectSpec spec{type, std::move(description), commonFields(type)};
  for (auto& f : own) spec.fields.push_back(std::move(f));
  return spec;
}

const std::map<std::string, ObjectSpec>& specs() {
  static const std::map<std::string, ObjectSpec> all = [] {
    std::map<std::string, ObjectSpec> m;
    m.emplace(
        "point_to_point",
        makeSpec("point_to_point",
                 "Point-to-point (bipolar) spring and damper in parallel along the line a-b. Elongation = "
                 "length - free_length; force positive in tension.",
                 {schema::number("free_length", "m", "Length at which the spring force equals the preload.")
                      .isRequired()
                      .nonNegative()
                      .upTo(plausible::kElementLength),
                  schema::choice("spring", {"linear", "table"}, "Spring law.").defaults("linear"),
                  schema::number("stiffness", "N/m", "Linear spring stiffness.")
                      .defaults(0.0)
                      .magnitude(plausible::kStiffness),
                  schema::number("preload", "N", "Linear spring force at zero elongation (tension > 0).")
                      .defaults(0.0)
                      .magnitude(plausible::kForce),
                  schema::object("spring_table", tableSpec("spring_table", "m", "N", "force against elongation"),
                                 "Spring force against elongation (spring = \"table\")."),
                  schema::choice("damper", {"linear", "table"}, "Damper law.").defaults("linear"),
                  schema::number("damping", "N s/m", "Linear damping coefficient.")
                      .defaults(0.0)
                      .nonNegative()
                      .magnitude(plausible::kDamping),
                  schema::object("damper_table", tableSpec("damper_table", "m/s", "N", "force against elongation rate"),
                                 "Damper force against elongation rate (damper = \"table\").")}));
    m.emplace(
        "bushing",
        makeSpec(
            "bushing",
            "6-DOF bushing: linear stiffness and damping in the translations and rotations of a bushing "
            "frame fixed in body a (its copy in body b coincides with it when unloaded).",
            {schema::vector("orientation_a", 3, "rad", "Bushing frame in body a: yaw, roll, pitch.")
                 .defaults(json::array({0, 0, 0}))
                 .magnitude(plausible::kAngle),
             schema::vector("orientation_b", 3, "rad", "Bushing frame in body b: yaw, roll, pitch.")
                 .defaults(json::array({0, 0, 0}))
                 .magnitude(plausible::kAngle),
             schema::vector("stiffness", 6, "", "kx, ky, kz [N/m] and krx, kry, krz [N m/rad] in the bushing frame.")
                 .isRequired()
                 .nonNegative()
                 .magnitude(plausible::kStiffness),
             schema::vector("damping", 6, "", "cx, cy, cz [N s/m] and crx, cry, crz [N m s/rad] in the bushing frame.")
                 .defaults(json::array({0, 0, 0, 0, 0, 0}))
                 .nonNegative()
                 .magnitude(plausible::kDamping)}));
    m.emplace(
        "friction_damper",
        makeSpec(
            "friction_damper",
            "Coulomb friction damper that can stick (elasto-plastic bristle model with a Stribeck drop), "
            "with a constant normal force or as the wedge of a three-piece freight bogie.",
            {schema::vector("direction", 3, "", "Sliding direction in the frame of body a (normalized).")
                 .defaults(json::array({0, 0, 1})),
             schema::number("mu_static", "", "Static friction coefficient.").isRequired().nonNegative().atMost(10.0),
             schema::number("mu_kinetic", "", "Kinetic friction coefficient (default: mu_static).")
                 .nonNegative()
                 .atMost(10.0),
             schema::number("stribeck_velocity", "m/s", "Velocity of the drop from static to kinetic.")
                 .defaults(1e-3)
                 .positive()
                 .upTo(plausible::kSpeed),
             schema::number("stick_stiffness", "N/m", "Tangential stiffness of the contact in stick.")
                 .isRequired()
                 .positive()
                 .upTo(plausible::kStiffness),
             schema::number("stick_damping", "N s/m", "Damping of the stick spring.")
                 .defaults(0.0)
                 .nonNegative()
                 .upTo(plausible::kDamping),
             schema::number("presliding_ratio", "",
                            "Share of the friction limit carried purely elastically, in [0, 1).")
                 .defaults(0.8)
                 .range(0.0, 1.0),
             schema::choice("normal_model", {"constant", "wedge"}, "How the normal force arises.").defaults("constant"),
             schema::number("normal_force", "N", "Constant normal force.")
                 .defaults(0.0)
                 .nonNegative()
                 .upTo(plausible::kForce),
             schema::number("wedge_angle", "rad",
                            "Wedge: angle between the sloping face and the sliding direction; tan > "
                            "mu_static.")
                 .range(0.0, 1.5707963267948966),
             schema::number("spring_stiffness", "N/m", "Wedge: control spring stiffness.")
                 .defaults(0.0)
                 .nonNegative()
                 .upTo(plausible::kStiffness),
             schema::number("spring_preload", "N",
                            "Wedge: control spring force (compression) at zero sliding coordinate.")
                 .defaults(0.0)
                 .nonNegative()
                 .magnitude(plausible::kForce)}));
    m.emplace(
        "bump_stop",
        makeSpec(
            "bump_stop",
            "Bump stop with clearance along a direction fixed in body a; force only in contact, damping "
            "only in contact, never pulling.",
            {schema::vector("direction", 3, "", "Direction in the frame of body a (normalized).")
                 .defaults(json::array({0, 1, 0})),
             schema::number("clearance", "m", "Free travel on each side before contact.")
                 .defaults(0.0)
                 .nonNegative()
                 .upTo(plausible::kElementLength),
             schema::choice("sides", {"both", "positive", "negative"}, "Which sides have a stop.").defaults("both"),
             schema::choice("spring", {"linear", "table"}, "Stop stiffness law.").defaults("linear"),
             schema::number("stiffness", "N/m", "Linear stop stiffness.")
                 .defaults(0.0)
                 .nonNegative()
                 .magnitude(plausible::kStiffness),
             schema::object("spring_table",
                            tableSpec("stop_table", "m", "N", "force against penetration beyond the clearance"),
                            "Stop force against penetration (spring = \"table\")."),
             schema::number("damping", "N s/m", "Damping in contact.")
                 .defaults(0.0)
                 .nonNegative()
                 .magnitude(plausible::kDamping)}));
    m.emplace("series_spring_damper",
              makeSpec("series_spring_damper",
                       "Damper with its own stiffness in series (Maxwell element) along the line a-b.",
                       {schema::number("free_length", "m", "Length with the spring and the damper unloaded.")
                            .isRequired()
                            .nonNegative()
                            .upTo(plausible::kElementLength),
                        schema::number("stiffness", "N/m", "Series spring stiffness.")
                            .isRequired()
                            .positive()
                            .magnitude(plausible::kStiffness),
                        schema::number("damping", "N s/m", "Damping coefficient.")
                            .isRequired()
                            .positive()
                            .magnitude(plausible::kDamping),
                        schema::number("initial_damper_elongation", "m", "Damper elongation at the start.")
                            .defaults(0.0)
                            .magnitude(plausible::kElementLength)}));
    return m;
  }();
  return all;
}

Eigen::Vector3d vec3(const json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

std::vector<double> numbers(const json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(x.get<double>());
  return v;
}

// Reads a table; problems go to issues. Returns an empty table on failure.
PiecewiseLinear readTable(const json& j, const std::string& where, IssueList& issues) {
  TableParams t;
  t.x = numbers(j["x"]);
  t.y = numbers(j["y"]);
  t.extrapolation = j["extrapolation"] == "constant" ? Extrapolation::Constant : Extrapolation::Linear;
  const size_t before = issues.issues().size();
  validateTable(t, where, issues);
  if (issues.issues().size() != before) return {};
  return PiecewiseLinear(std::move(t));
}

Characteristic readCharacteristic(const json& j, const std::string& law, const std::string& slope_key,
                                  const std::string& offset_key, const std::string& table_key,
                                  const std::string& pointer, IssueList& issues) {
  Characteristic c;
  if (j[law] == "table") {
    c.use_table = true;
    c.table = readTable(j[table_key], pointer + "/" + table_key, issues);
  } else {
    c.gradient = j[slope_key].get<double>();
    if (!offset_key.empty()) c.offset = j[offset_key].get<double>();
  }
  return c;
}

void readEnds(const json& j, std::string& name, Attachment& a, Attachment& b) {
  name = j["name"].get<std::string>();
  a.body = j["body_a"].get<std::string>();
  a.point_body = vec3(j["point_a"]);
  b.body = j["body_b"].get<std::string>();
  b.point_body = vec3(j["point_b"]);
}

std::unique_ptr<ForceElement> build(const std::string& type, const json& j, const std::string& pointer,
                                    IssueList& issues) {
  if (type == "point_to_point") {
    PointToPointParams p;
    readEnds(j, p.name, p.a, p.b);
    p.free_length = j["free_length"].get<double>();
    p.spring = readCharacteristic(j, "spring", "stiffness", "preload", "spring_table", pointer, issues);
    p.damper = readCharacteristic(j, "damper", "damping", "", "damper_table", pointer, issues);
    if (!issues.empty()) return nullptr;
    return std::make_unique<PointToPointElement>(std::move(p));
  }
  if (type == "bushing") {
    BushingParams p;
    readEnds(j, p.name, p.a, p.b);
    p.orientation_a = vec3(j["orientation_a"]);
    p.orientation_b = vec3(j["orientation_b"]);
    for (int i = 0; i < 6; ++i) {
      p.stiffness[i] = j["stiffness"][i].get<double>();
      p.damping[i] = j["damping"][i].get<double>();
    }
    return std::make_unique<BushingElement>(std::move(p));
  }
  if (type == "friction_damper") {
    FrictionDamperParams p;
    readEnds(j, p.name, p.a, p.b);
    p.direction_a = vec3(j["direction"]);
    p.mu_static = j["mu_static"].get<double>();
    p.mu_kinetic = j.contains("mu_kinetic") ? j["mu_kinetic"].get<double>() : p.mu_static;
    p.stribeck_velocity = j["stribeck_velocity"].get<double>();
    p.stick_stiffness = j["stick_stiffness"].get<double>();
    p.stick_damping = j["stick_damping"].get<double>();
    p.presliding_ratio = j["presliding_ratio"].get<double>();
    p.normal_force = j["normal_force"].get<double>();
    if (j["normal_model"] == "wedge") {
      p.normal_model = NormalForceModel::Wedge;
      if (!j.contains("wedge_angle")) {
        issues.add(pointer + "/wedge_angle", "missing field \"wedge_angle\" (required when normal_model is \"wedge\")");
        return nullptr;
      }
      p.wedge_angle = j["wedge_angle"].get<double>();
      p.spring_stiffness = j["spring_stiffness"].get<double>();
      p.spring_preload = j["spring_preload"].get<double>();
    }
    return std::make_unique<FrictionDamperElement>(std::move(p));
  }
  if (type == "bump_stop") {
    BumpStopParams p;
    readEnds(j, p.name, p.a, p.b);
    p.direction_a = vec3(j["direction"]);
    p.clearance = j["clearance"].get<double>();
    const auto sides = j["sides"].get<std::string>();
    p.sides = sides == "positive"   ? BumpStopSides::Positive
              : sides == "negative" ? BumpStopSides::Negative
                                    : BumpStopSides::Both;
    p.stiffness = readCharacteristic(j, "spring", "stiffness", "", "spring_table", pointer, issues);
    p.damping = j["damping"].get<double>();
    if (!issues.empty()) return nullptr;
    return std::make_unique<BumpStopElement>(std::move(p));
  }
  SeriesSpringDamperParams p;
  readEnds(j, p.name, p.a, p.b);
  p.free_length = j["free_length"].get<double>();
  p.stiffness = j["stiffness"].get<double>();
  p.damping = j["damping"].get<double>();
  p.initial_damper_elongation = j["initial_damper_elongation"].get<double>();
  return std::make_unique<SeriesSpringDamperElement>(std::move(p));
}

}  // namespace

const std::vector<std::string>& forceElementTypes() {
  static const std::vector<std::string> types = [] {
    std::vector<std::string> t;
    for (const auto& [key, spec] : specs()) t.push_back(key);
    return t;
  }();
  return types;
}

const ObjectSpec& forceElementSpec(const std::string& type) {
  return specs().at(type);
}

std::unique_ptr<ForceElement> readForceElement(const json& input, const std::string& pointer, IssueList& issues) {
  std::string known;
  for (const auto& t : forceElementTypes()) known += (known.empty() ? "\"" : ", \"") + t + "\"";
  if (!input.is_object()) {
    issues.add(pointer.empty() ? "/" : pointer, "expected a force element object");
    return nullptr;
  }
  const auto type_it = input.find("type");
  if (type_it == input.end() || !type_it->is_string() || !specs().contains(type_it->get<std::string>())) {
    issues.add(pointer + "/type", "expected the element type, one of " + known);
    return nullptr;
  }
  const std::string type = type_it->get<std::string>();
  IssueList local(issues.file());
  const json j = schema::normalize(input, specs().at(type), pointer, local);
  std::unique_ptr<ForceElement> element;
  if (local.empty()) {
    try {
      element = build(type, j, pointer, local);
    } catch (const InputError& e) {
      // Element constructors report fields relative to the element.
      for (const auto& issue : e.issues()) local.add(pointer + issue.location, issue.message);
    }
  }
  for (const auto& issue : local.issues()) issues.add(issue.location, issue.message);
  return local.empty() ? std::move(element) : nullptr;
}

}  // namespace railflex::mbs
