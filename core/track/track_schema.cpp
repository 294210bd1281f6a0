#include "core/track/track_schema.h"

#include <cmath>

#include <fmt/format.h>

#include "core/model/track_schema.h"
#include "core/track/csv_table.h"

namespace railflex::track {

using namespace railflex::schema;
using nlohmann::json;

namespace {

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? path : base / path;
}

void readRoute(const json& j, const std::filesystem::path& base, const std::string& at, IssueList& issues,
               RouteSpec& r) {
  r.start = {j["start"]["x"], j["start"]["y"], j["start"]["heading"], j["start"]["elevation"]};
  r.gauge = j["gauge"];
  r.rail_distance = j["rail_distance"];
  r.inclination = j["inclination"];
  const auto& elements = j["elements"];
  const bool has_table = j.contains("table_file");
  if (elements.empty() && !has_table) issues.add(at, "expected a route: \"elements\" or \"table_file\"");
  if (!elements.empty() && has_table)
    issues.add(at + "/table_file", "give either \"elements\" or \"table_file\", not both");
  for (size_t i = 0; i < elements.size(); ++i) {
    const auto& e = elements[i];
    const auto where = fmt::format("{}/elements/{}", at, i);
    RouteElement el;
    const std::string type = e.value("type", "straight");
    el.type = type == "curve"        ? RouteElementType::Curve
              : type == "transition" ? RouteElementType::Transition
                                     : RouteElementType::Straight;
    el.length = e.value("length", 1.0);
    el.left = e["direction"] == "left";
    el.cant = e["cant"];
    el.gauge_widening = e["gauge_widening"];
    el.gradient = e["gradient"];
    if (el.type == RouteElementType::Curve) {
      if (!e.contains("radius"))
        issues.add(where + "/radius", "a curve needs \"radius\" (number [m], > 0)");
      else
        el.radius = e["radius"];
    } else if (e.contains("radius")) {
      issues.add(where + "/radius", fmt::format("only curves take a radius; this element is a {}", type));
    } else if (el.cant != 0.0 || el.gauge_widening != 0.0) {
      issues.add(where,
                 fmt::format("cant and gauge_widening belong to curves; a {} takes them from its neighbours", type));
    }
    r.elements.push_back(el);
  }
  if (has_table && issues.empty()) {
    const auto file = resolve(base, j["table_file"]);
    const auto table = readCsvTable(file, {"s", "curvature", "cant"}, {"s", "curvature", "cant"});
    requireIncreasing(table, "s");
    if (table.rows() < 2) throw InputError(file.string(), "line 2", "a route table needs at least two rows");
    const auto& s = table.column("s");
    if (s.front() != 0.0)
      throw InputError(file.string(), fmt::format("line {}", table.lines[0]), "the first s must be 0");
    for (size_t i = 0; i < table.rows(); ++i)
      r.table.push_back({s[i], table.column("curvature")[i], table.column("cant")[i]});
    r.table_file = file.string();
  }
}

void readIrregularities(const json& j, const std::string& at, IssueList& issues, IrregularitySpec& irr) {
  const std::string source = j["source"];
  irr.source = source == "psd"        ? IrregularitySource::Psd
               : source == "measured" ? IrregularitySource::Measured
                                      : IrregularitySource::None;
  irr.spectrum = j["spectrum"];
  irr.wavelength_min = j["wavelength_min"];
  irr.wavelength_max = j["wavelength_max"];
  irr.seed = j["seed"].get<std::uint64_t>();
  irr.ds = j["ds"];
  irr.scale = j["scale"];
  if (irr.wavelength_min >= irr.wavelength_max)
    issues.add(at + "/wavelength_min", fmt::format("must be below wavelength_max ({} m)", irr.wavelength_max));
  if (irr.ds > irr.wavelength_min / 4)
    issues.add(at + "/ds",
               fmt::format("must be at most wavelength_min / 4 = {} m to resolve the band", irr.wavelength_min / 4));
  if (j.contains("table_file")) irr.table_file = j["table_file"];
  if (j.contains("file")) irr.file = j["file"];
  if (irr.source == IrregularitySource::Psd && irr.spectrum == "table" && irr.table_file.empty())
    issues.add(at + "/table_file", "spectrum \"table\" needs \"table_file\" (CSV of the PSD)");
  if (irr.source == IrregularitySource::Measured && irr.file.empty())
    issues.add(at + "/file", "source \"measured\" needs \"file\" (CSV of the measured irregularities)");
}

void readElastic(const json& j, const std::string& at, IssueList& issues, ElasticTrackSpec& e) {
  const auto& rail = j["rail"];
  e.rail = railSection(rail["section"]);
  const auto opt = [&](const char* key, double& v) {
    if (rail.contains(key)) v = rail[key];
  };
  opt("E", e.rail.E);
  opt("G", e.rail.G);
  opt("density", e.rail.density);
  opt("area", e.rail.area);
  opt("I_vertical", e.rail.I_vertical);
  opt("I_lateral", e.rail.I_lateral);
  opt("J_torsion", e.rail.J_torsion);
  opt("shear_factor_vertical", e.rail.shear_factor_vertical);
  opt("shear_factor_lateral", e.rail.shear_factor_lateral);
  opt("foot_depth", e.rail.foot_depth);
  const auto& pad = j["pad"];
  e.pad.vertical_stiffness = pad["vertical_stiffness"];
  e.pad.vertical_damping = pad["vertical_damping"];
  e.pad.lateral_stiffness = pad["lateral_stiffness"];
  e.pad.lateral_damping = pad["lateral_damping"];
  e.pad.roll_stiffness = pad["roll_stiffness"];
  e.pad.preload = pad["preload"];
  if (pad.contains("table_deflection") != pad.contains("table_force")) {
    issues.add(at + "/pad", "give both table_deflection and table_force, or neither");
  } else if (pad.contains("table_deflection")) {
    e.pad.table_deflection = pad["table_deflection"].get<std::vector<double>>();
    e.pad.table_force = pad["table_force"].get<std::vector<double>>();
    const auto& d = e.pad.table_deflection;
    if (d.size() != e.pad.table_force.size() || d.size() < 2)
      issues.add(at + "/pad/table_force", "expected as many forces as deflections, at least two");
    for (size_t i = 1; i < d.size(); ++i)
      if (!(d[i] > d[i - 1])) issues.add(fmt::format("{}/pad/table_deflection/{}", at, i), "deflections must increase");
  }
  e.sleeper.mass = j["sleeper"]["mass"];
  e.sleeper.roll_inertia = j["sleeper"]["roll_inertia"];
  const auto& b = j["ballast"];
  e.ballast = {b["vertical_stiffness"], b["vertical_damping"], b["lateral_stiffness"], b["lateral_damping"]};
  e.sleeper_spacing = j["sleeper_spacing"];
  e.element_length = j["element_length"];
  e.sleepers = j["sleepers"];
  const std::string ends = j["ends"];
  e.ends = ends == "free" ? EndCondition::Free : ends == "pinned" ? EndCondition::Pinned : EndCondition::Clamped;
  e.moving_section = j["moving_section"];
  e.time_step = j["time_step"];
  e.deformation_output_rate = j["deformation_output_rate"];
  const double ratio = e.sleeper_spacing / e.element_length;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    issues.add(at + "/element_length",
               fmt::format("sleeper_spacing ({} m) must be a whole multiple of element_length ({} m)",
                           e.sleeper_spacing, e.element_length));
}
}  // namespace

const ObjectSpec& trackSchema() {
  return *railflex::model::trackObjectSpec();
}

TrackDescription readTrack(const json& track, const std::filesystem::path& base_dir, const std::string& file,
                           const std::string& pointer) {
  IssueList issues(file);
  const json j = normalize(track, trackSchema(), pointer, issues);
  issues.throwIfAny();
  TrackDescription d;
  readIrregularities(j["irregularities"], pointer + "/irregularities", issues, d.irregularities);
  const auto& m = j["model"];
  const std::string type = m["type"];
  d.model.type = type == "massless"   ? TrackModelType::Massless
                 : type == "inertial" ? TrackModelType::Inertial
                 : type == "elastic"  ? TrackModelType::Elastic
                                      : TrackModelType::Rigid;
  const auto& ml = m["massless"];
  d.model.massless = {ml["vertical_stiffness"], ml["vertical_damping"], ml["lateral_stiffness"], ml["lateral_damping"]};
  const auto& in = m["inertial"];
  d.model.inertial = {in["per"] == "wheel",    in["mass"],           in["vertical_stiffness"], in["vertical_damping"],
                      in["lateral_stiffness"], in["lateral_damping"]};
  readElastic(m["elastic"], pointer + "/model/elastic", issues, d.model.elastic);
  d.rail_head_radius = j["rail_head_radius"];
  d.length = j["length"];
  readRoute(j["route"], base_dir, pointer + "/route", issues, d.route);
  issues.throwIfAny();
  if (!d.irregularities.table_file.empty())
    d.irregularities.table_file = resolve(base_dir, d.irregularities.table_file).string();
  if (!d.irregularities.file.empty()) d.irregularities.file = resolve(base_dir, d.irregularities.file).string();
  return d;
}

json withScenarioRoute(const json& track) {
  if (!track.is_object()) return track;
  const auto route = track.find("route");
  const bool has_route =
      route != track.end() && route->is_object() &&
      ((route->contains("elements") && !(*route)["elements"].empty()) || route->contains("table_file"));
  if (has_route) return track;
  json with_route = track;
  const auto length = track.find("length");
  const double l =
      length != track.end() && length->is_number() && length->get<double>() > 0 ? length->get<double>() : 100.0;
  with_route["route"]["elements"] = json::array({{{"type", "straight"}, {"length", l}}});
  return with_route;
}

TrackDescription readScenarioTrack(const json& track, const std::filesystem::path& base_dir, const std::string& file) {
  return readTrack(withScenarioRoute(track), base_dir, file, "/track");
}

}  // namespace railflex::track
