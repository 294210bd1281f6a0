#include "core/model/scenario.h"

#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/base/json_file.h"
#include "core/model/scenario_schema.h"
#include "core/model/subsystems.h"
#include "core/model/track_schema.h"

namespace railflex::model {

using namespace railflex::schema;

using nlohmann::json;

namespace {
Eigen::Vector3d vec3(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}
json toJson3(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

// Checks that the schema cannot express.
void crossCheck(const json& doc, IssueList& issues) {
  const auto& wheelsets = doc["vehicle"]["wheelsets"];
  if (!wheelsets.is_array()) return;
  if (wheelsets.empty()) issues.add("/vehicle/wheelsets", "expected at least one wheelset");
  std::set<std::string> names;
  for (size_t i = 0; i < wheelsets.size(); ++i) {
    const auto& name = wheelsets[i]["name"];
    if (!name.is_string()) continue;
    const auto s = name.get<std::string>();
    if (s.empty() || s.find_first_of("/ .") != std::string::npos)
      issues.add(fmt::format("/vehicle/wheelsets/{}/name", i),
                 fmt::format("expected a non-empty name without '/', '.' or spaces, got \"{}\"", s));
    else if (!names.insert(s).second)
      issues.add(fmt::format("/vehicle/wheelsets/{}/name", i), fmt::format("duplicate wheelset name \"{}\"", s));
  }
}

// Files a scenario refers to are relative to the scenario's folder.
void checkReferencedFile(const json& value, const std::string& pointer, IssueList& issues) {
  const auto name = value.get<std::string>();
  if (name.empty()) return;
  std::filesystem::path path(name);
  if (path.is_relative() && !issues.file().empty()) path = std::filesystem::path(issues.file()).parent_path() / path;
  if (!std::filesystem::exists(path))
    issues.add(pointer, fmt::format("referenced file \"{}\" does not exist (looked for {})", name, path.string()));
}

void crossCheckBodiesAndJoints(const json& vehicle, IssueList& issues) {
  std::set<std::string> wheelsets, bodies;
  for (const auto& w : vehicle["wheelsets"])
    if (w["name"].is_string()) wheelsets.insert(w["name"].get<std::string>());
  const auto& bodyList = vehicle["bodies"];
  for (size_t i = 0; i < bodyList.size(); ++i) {
    const auto name = bodyList[i]["name"].get<std::string>();
    const auto at = fmt::format("/vehicle/bodies/{}/name", i);
    if (name.empty() || name == "ground" || name.find_first_of("/ .") != std::string::npos)
      issues.add(at, fmt::format("expected a name other than \"ground\" without '/', '.' or spaces, got \"{}\"", name));
    else if (wheelsets.count(name) || !bodies.insert(name).second)
      issues.add(at, fmt::format("duplicate name \"{}\" (bodies and wheelsets share one namespace)", name));
    checkReferencedFile(bodyList[i]["visual"], fmt::format("/vehicle/bodies/{}/visual", i), issues);
  }
  std::set<std::string> jointNames, children;
  const auto& joints = vehicle["joints"];
  for (size_t i = 0; i < joints.size(); ++i) {
    const auto& j = joints[i];
    const auto at = fmt::format("/vehicle/joints/{}", i);
    if (!jointNames.insert(j["name"].get<std::string>()).second)
      issues.add(at + "/name", fmt::format("duplicate joint name \"{}\"", j["name"].get<std::string>()));
    const auto child = j["child"].get<std::string>(), parent = j["parent"].get<std::string>();
    if (!bodies.count(child))
      issues.add(at + "/child", fmt::format("expected the name of a body in /vehicle/bodies, got \"{}\"", child));
    else if (!children.insert(child).second)
      issues.add(at + "/child", fmt::format("body \"{}\" already has a joint", child));
    if (parent != "ground" && !bodies.count(parent) && !wheelsets.count(parent))
      issues.add(at + "/parent", fmt::format("expected \"ground\", a body or a wheelset, got \"{}\"", parent));
    if (parent == child) issues.add(at + "/parent", "a joint cannot connect a body to itself");
    if (j["type"] == "generic") {
      std::istringstream tokens(j["motions"].get<std::string>());
      int count = 0;
      for (std::string m; tokens >> m; ++count)
        if (std::string("tx ty tz rz rx ry").find(m) == std::string::npos || m.size() != 2)
          issues.add(at + "/motions", fmt::format("expected motions among tx ty tz rz rx ry, got \"{}\"", m));
      if (count == 0) issues.add(at + "/motions", "a generic joint needs at least one motion (or use type \"fixed\")");
    }
  }
}

json normalized(const json& document, IssueList& issues) {
  const json expanded = expandSubsystems(document, issues);  // docs/subsystems.md
  if (!issues.empty()) return expanded;
  json doc = normalize(expanded, scenarioSchema(), "", issues);
  if (issues.empty()) crossCheck(doc, issues);
  if (issues.empty()) crossCheckBodiesAndJoints(doc["vehicle"], issues);
  return doc;
}

WheelsetSpec wheelsetFromJson(const json& j) {
  WheelsetSpec w;
  w.name = j["name"];
  w.type = j["type"];
  w.mass = j["mass"];
  w.inertia = vec3(j["inertia"]);
  w.radius = j["radius"];
  w.conicity = j["conicity"];
  w.contact_distance = j["contact_distance"];
  w.position = j["position"];
  const auto& ini = j["initial"];
  w.initial = {ini["y"], ini["yaw"], ini["vy"], ini["yaw_rate"]};
  const auto& c = j["contact"];
  w.contact = {c["model"],       c["wheel_profile"], c["rail_profile"], c["rail_inclination"],
               c["flange_back"], c["normal"],        c["tangential"],   c["friction"]};
  const auto& el = j["elastic"];
  w.elastic.modal = el["modal"];
  w.elastic.geometry = el["geometry"];
  const auto& red = el["reduction"];
  w.elastic.reduction = {red["interfaces"], red["fixed_interface_modes"], red["fmax"], red["damping_ratio"],
                         red["static_correction"]};
  w.elastic.max_modes = el["max_modes"];
  w.elastic.fmax = el["fmax"];
  w.elastic.damping_ratio = el["damping_ratio"];
  w.elastic.contact_forces = el["contact_forces"];
  w.elastic.approach = el["approach"];
  w.elastic.euler_remap = el["euler_remap"];
  for (const auto& node : el["control_nodes"])
    w.elastic.control_nodes.push_back({node["name"], vec3(node["point"]), node["frame"]});
  return w;
}
std::array<double, 6> array6(const json& j) {
  std::array<double, 6> a{};
  for (int i = 0; i < 6; ++i) a[i] = j.at(i).get<double>();
  return a;
}

BodySpec bodyFromJson(const json& j) {
  return {j["name"], j["mass"], vec3(j["inertia"]), vec3(j["position"]), vec3(j["box"]), j["visual"]};
}

JointSpec jointFromJson(const json& j) {
  JointSpec s;
  s.name = j["name"], s.type = j["type"], s.parent = j["parent"], s.child = j["child"];
  s.position_parent = vec3(j["position_parent"]), s.position_child = vec3(j["position_child"]);
  s.axis = j["axis"], s.motions = j["motions"];
  s.initial_position = array6(j["initial_position"]), s.initial_velocity = array6(j["initial_velocity"]);
  for (const auto& p : j["prescribed"])
    s.prescribed.push_back({p["motion"], p["q0"], p["rate"], p["amplitude"], p["frequency"], p["phase"]});
  return s;
}

json toJson(const BodySpec& b) {
  return {
      {"name", b.name},        {"mass", b.mass},    {"inertia", toJson3(b.inertia)}, {"position", toJson3(b.position)},
      {"box", toJson3(b.box)}, {"visual", b.visual}};
}

json toJson(const JointSpec& j) {
  json prescribed = json::array();
  for (const auto& p : j.prescribed)
    prescribed.push_back({{"motion", p.motion},
                          {"q0", p.q0},
                          {"rate", p.rate},
                          {"amplitude", p.amplitude},
                          {"frequency", p.frequency},
                          {"phase", p.phase}});
  return {{"name", j.name},
          {"type", j.type},
          {"parent", j.parent},
          {"child", j.child},
          {"position_parent", toJson3(j.position_parent)},
          {"position_child", toJson3(j.position_child)},
          {"axis", j.axis},
          {"motions", j.motions},
          {"initial_position", j.initial_position},
          {"initial_velocity", j.initial_velocity},
          {"prescribed", prescribed}};
}
}  // namespace

std::vector<Issue> validateScenario(const json& document, const std::string& file) {
  IssueList issues(file);
  normalized(document, issues);
  return issues.issues();
}

Scenario scenarioFromJson(const json& document, const std::string& file) {
  IssueList issues(file);
  const json doc = normalized(document, issues);
  issues.throwIfAny();

  Scenario s;
  s.file = file;
  s.name = doc["name"];
  s.description = doc["description"];
  const auto& vehicle = doc["vehicle"];
  for (const auto& w : vehicle["wheelsets"]) s.wheelsets.push_back(wheelsetFromJson(w));
  for (const auto& b : vehicle["bodies"]) s.bodies.push_back(bodyFromJson(b));
  for (const auto& j : vehicle["joints"]) s.joints.push_back(jointFromJson(j));
  s.force_elements = vehicle["force_elements"];
  const auto& t = doc["track"];
  s.track = {t, t["model"]["type"], t["rail_head_radius"], t["model"]["elastic"]["sleeper_spacing"], t["length"]};
  const auto& c = doc["contact"];
  s.contact = {c["E"], c["nu"], c["creep_model"]};
  const auto& m = doc["simulation"];
  s.simulation = {m["speed"], m["end_time"], m["output_rate"], m["integrator"],    m["rtol"],
                  m["atol"],  m["max_step"], m["gravity"],     m["initial_state"], {}};
  const auto& control = m["speed_control"];
  s.simulation.speed_control.mode = control["mode"];
  s.simulation.speed_control.time_constant = control["time_constant"];
  if (control.contains("kp")) s.simulation.speed_control.kp = control["kp"].get<double>();
  if (control.contains("ki")) s.simulation.speed_control.ki = control["ki"].get<double>();
  const auto& o = doc["output"];
  s.output = {o["file"], o["flush_interval"]};
  return s;
}

Scenario loadScenario(const std::filesystem::path& file) {
  return scenarioFromJson(readJsonFile(file), file.string());
}

json trackDocument(const TrackSpec& t) {
  IssueList ignored;
  json j = normalize(t.object.is_object() ? t.object : json::object(), *trackObjectSpec(), "/track", ignored);
  j["model"]["type"] = t.model;
  j["rail_head_radius"] = t.rail_head_radius;
  j["model"]["elastic"]["sleeper_spacing"] = t.sleeper_spacing;
  j["length"] = t.length;
  return j;
}

static json elasticToJson(const ElasticWheelsetSpec& e) {
  json nodes = json::array();
  for (const auto& c : e.control_nodes)
    nodes.push_back({{"name", c.name}, {"point", toJson3(c.point)}, {"frame", c.frame}});
  const auto& r = e.reduction;
  return {{"modal", e.modal},
          {"geometry", e.geometry},
          {"reduction",
           {{"interfaces", r.interfaces},
            {"fixed_interface_modes", r.fixed_interface_modes},
            {"fmax", r.fmax},
            {"damping_ratio", r.damping_ratio},
            {"static_correction", r.static_correction}}},
          {"max_modes", e.max_modes},
          {"fmax", e.fmax},
          {"damping_ratio", e.damping_ratio},
          {"contact_forces", e.contact_forces},
          {"approach", e.approach},
          {"euler_remap", e.euler_remap},
          {"control_nodes", nodes}};
}

json toJson(const Scenario& s) {
  json wheelsets = json::array();
  for (const auto& w : s.wheelsets) {
    wheelsets.push_back(
        {{"name", w.name},
         {"type", w.type},
         {"mass", w.mass},
         {"inertia", toJson3(w.inertia)},
         {"radius", w.radius},
         {"conicity", w.conicity},
         {"contact_distance", w.contact_distance},
         {"position", w.position},
         {"initial",
          {{"y", w.initial.y}, {"yaw", w.initial.yaw}, {"vy", w.initial.vy}, {"yaw_rate", w.initial.yaw_rate}}},
         {"contact",
          {{"model", w.contact.model},
           {"wheel_profile", w.contact.wheel_profile},
           {"rail_profile", w.contact.rail_profile},
           {"rail_inclination", w.contact.rail_inclination},
           {"flange_back", w.contact.flange_back},
           {"normal", w.contact.normal},
           {"tangential", w.contact.tangential},
           {"friction", w.contact.friction}}},
         {"elastic", elasticToJson(w.elastic)}});
  }
  json bodies = json::array(), joints = json::array();
  for (const auto& b : s.bodies) bodies.push_back(toJson(b));
  for (const auto& j : s.joints) joints.push_back(toJson(j));
  const auto& m = s.simulation;
  json speed_control = {{"mode", m.speed_control.mode}, {"time_constant", m.speed_control.time_constant}};
  if (m.speed_control.kp) speed_control["kp"] = *m.speed_control.kp;
  if (m.speed_control.ki) speed_control["ki"] = *m.speed_control.ki;
  return {{"format", kScenarioFormat},
          {"version", kScenarioVersion},
          {"name", s.name},
          {"description", s.description},
          {"vehicle",
           {{"wheelsets", wheelsets}, {"bodies", bodies}, {"joints", joints}, {"force_elements", s.force_elements}}},
          {"track", trackDocument(s.track)},
          {"contact", {{"E", s.contact.E}, {"nu", s.contact.nu}, {"creep_model", s.contact.creep_model}}},
          {"simulation",
           {{"speed", m.speed},
            {"end_time", m.end_time},
            {"output_rate", m.output_rate},
            {"integrator", m.integrator},
            {"rtol", m.rtol},
            {"atol", m.atol},
            {"max_step", m.max_step},
            {"gravity", m.gravity},
            {"initial_state", m.initial_state},
            {"speed_control", speed_control}}},
          {"output", {{"file", s.output.file}, {"flush_interval", s.output.flush_interval}}}};
}

void saveScenario(const Scenario& scenario, const std::filesystem::path& file) {
  writeJsonFile(file, toJson(scenario));
}

}  // namespace railflex::model
