#include "core/model/subsystems.h"

#include <set>

#include <Eigen/Core>

#include <fmt/format.h>

namespace railflex::model {

namespace {

using json = nlohmann::json;

constexpr const char* kArrays[] = {"wheelsets", "bodies", "joints", "force_elements"};
constexpr const char* kGround = "ground";

std::string escape(const std::string& key) {  // JSON pointer token (RFC 6901)
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

// Replaces every string "$name" by the parameter's value. Names the subsystem does not declare are
// reported at their pointer; declared ones without a value were reported with the instance.
void substitute(json& node, const json& values, const json& declared, const std::string& pointer, IssueList& issues) {
  if (node.is_string()) {
    const auto& s = node.get_ref<const std::string&>();
    if (s.size() > 1 && s[0] == '$') {
      const std::string name = s.substr(1);
      if (values.contains(name))
        node = values[name];
      else if (!declared.contains(name))
        issues.add(pointer, fmt::format("\"{}\" names no parameter of this subsystem", s));
    }
  } else if (node.is_array()) {
    for (size_t i = 0; i < node.size(); ++i)
      substitute(node[i], values, declared, fmt::format("{}/{}", pointer, i), issues);
  } else if (node.is_object()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      substitute(it.value(), values, declared, pointer + "/" + escape(it.key()), issues);
  }
}

// Adds `offset` to the 3-vector `key` of `item` (absent: it starts from zero). Non-numeric vectors are
// left for the schema to report.
void shift(json& item, const char* key, const Eigen::Vector3d& offset) {
  if (!item.contains(key)) item[key] = json::array({0.0, 0.0, 0.0});
  json& v = item[key];
  if (!v.is_array() || v.size() != 3) return;
  for (int k = 0; k < 3; ++k)
    if (v[k].is_number()) v[k] = v[k].get<double>() + offset[k];
}

std::string textOf(const json& item, const char* key) {
  return item.is_object() && item.contains(key) && item[key].is_string() ? item[key].get<std::string>() : "";
}

// The parameter values of one instance: the subsystem's defaults overridden by the instance's own.
json parameterValues(const json& subsystem, const json& instance, const std::string& subsystem_pointer,
                     const std::string& instance_pointer, IssueList& issues) {
  json values = json::object();
  const json declared = subsystem.value("parameters", json::object());
  if (!declared.is_object()) {
    issues.add(subsystem_pointer + "/parameters", "an object of parameter names and default values");
    return values;
  }
  const json given = instance.value("parameters", json::object());
  if (!given.is_object()) {
    issues.add(instance_pointer + "/parameters", "an object of parameter names and values");
    return values;
  }
  for (auto it = given.begin(); it != given.end(); ++it)
    if (!declared.contains(it.key()))
      issues.add(instance_pointer + "/parameters/" + escape(it.key()),
                 fmt::format("a parameter the subsystem declares (\"{}\" is not one)", it.key()));
  for (auto it = declared.begin(); it != declared.end(); ++it) {
    if (given.contains(it.key()))
      values[it.key()] = given[it.key()];
    else if (!it.value().is_null())
      values[it.key()] = it.value();
    else
      issues.add(instance_pointer + "/parameters",
                 fmt::format("a value for \"{}\" (the subsystem gives it no default)", it.key()));
  }
  return values;
}

void expandInstance(const json& instance, const std::string& pointer, const json& subsystems, json& vehicle,
                    IssueList& issues) {
  const std::string name = textOf(instance, "name");
  const std::string which = textOf(instance, "subsystem");
  if (name.empty()) issues.add(pointer + "/name", "a non-empty instance name");
  if (name.find_first_of("/. ") != std::string::npos)
    issues.add(pointer + "/name", "a name without '/', '.' or spaces");
  if (!subsystems.is_object() || !subsystems.contains(which)) {
    std::string known;
    if (subsystems.is_object())
      for (auto it = subsystems.begin(); it != subsystems.end(); ++it) known += (known.empty() ? "" : ", ") + it.key();
    issues.add(pointer + "/subsystem", fmt::format("the name of a subsystem defined under /subsystems (\"{}\" is not; "
                                                   "defined: {})",
                                                   which, known.empty() ? "none" : known));
    return;
  }
  const std::string subsystem_pointer = "/subsystems/" + escape(which);
  const json& subsystem = subsystems[which];
  if (!subsystem.is_object() || !subsystem.contains("vehicle") || !subsystem["vehicle"].is_object()) {
    issues.add(subsystem_pointer + "/vehicle",
               "an object with the subsystem's wheelsets, bodies, joints, force elements");
    return;
  }
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  if (instance.contains("offset")) {
    const json& o = instance["offset"];
    if (o.is_array() && o.size() == 3 && o[0].is_number() && o[1].is_number() && o[2].is_number())
      offset = {o[0].get<double>(), o[1].get<double>(), o[2].get<double>()};
    else
      issues.add(pointer + "/offset", "3 numbers [m]: the instance's offset in the track frame");
  }
  const json values = parameterValues(subsystem, instance, subsystem_pointer, pointer, issues);
  json part = subsystem["vehicle"];
  const json declared = subsystem.value("parameters", json::object());
  substitute(part, values, declared.is_object() ? declared : json::object(), subsystem_pointer + "/vehicle", issues);

  std::set<std::string> local;
  for (const char* array : kArrays)
    if (part.contains(array) && part[array].is_array())
      for (const auto& item : part[array]) local.insert(textOf(item, "name"));
  local.erase("");
  const std::string prefix = name + "_";
  auto rename = [&](json& item, const char* key) {
    const std::string ref = textOf(item, key);
    if (local.count(ref)) item[key] = prefix + ref;
  };
  auto grounded = [&](const json& item, const char* key) {
    return !item.contains(key) || textOf(item, key) == kGround;
  };

  for (const char* array : kArrays) {
    if (!part.contains(array)) continue;
    if (!part[array].is_array()) {
      issues.add(fmt::format("{}/vehicle/{}", subsystem_pointer, array), "an array of objects");
      continue;
    }
    for (json item : part[array]) {
      if (!item.is_object()) continue;  // the schema reports it after expansion
      const std::string array_name = array;
      if (array_name == "joints") {
        if (grounded(item, "parent")) shift(item, "position_parent", offset);
        rename(item, "parent");
        rename(item, "child");
      } else if (array_name == "force_elements") {
        if (grounded(item, "body_a")) shift(item, "point_a", offset);
        if (grounded(item, "body_b")) shift(item, "point_b", offset);
        rename(item, "body_a");
        rename(item, "body_b");
      } else if (array_name == "bodies") {
        shift(item, "position", offset);
      } else if (array_name == "wheelsets") {
        const double s =
            item.contains("position") && item["position"].is_number() ? item["position"].get<double>() : 0.0;
        item["position"] = s + offset.x();
      }
      rename(item, "name");
      if (!vehicle.contains(array) || !vehicle[array].is_array()) vehicle[array] = json::array();
      vehicle[array].push_back(std::move(item));
    }
  }
}

}  // namespace

bool hasSubsystems(const json& document) {
  if (!document.is_object()) return false;
  const auto vehicle = document.find("vehicle");
  return document.contains("subsystems") ||
         (vehicle != document.end() && vehicle->is_object() && vehicle->contains("instances"));
}

json expandSubsystems(const json& document, IssueList& issues) {
  if (!hasSubsystems(document)) return document;
  json out = document;
  const json subsystems = out.value("subsystems", json::object());
  if (!subsystems.is_object()) issues.add("/subsystems", "an object mapping subsystem names to their definitions");
  out.erase("subsystems");
  if (!out.contains("vehicle") || !out["vehicle"].is_object()) return out;
  json& vehicle = out["vehicle"];
  const json instances = vehicle.value("instances", json::array());
  vehicle.erase("instances");
  if (!instances.is_array()) {
    issues.add("/vehicle/instances", "an array of subsystem instances");
    return out;
  }
  std::set<std::string> names;
  for (size_t i = 0; i < instances.size(); ++i) {
    const std::string pointer = fmt::format("/vehicle/instances/{}", i);
    if (!instances[i].is_object()) {
      issues.add(pointer, "an object with name, subsystem, offset and parameters");
      continue;
    }
    const std::string name = textOf(instances[i], "name");
    if (!name.empty() && !names.insert(name).second)
      issues.add(pointer + "/name", fmt::format("a unique instance name (\"{}\" is used twice)", name));
    expandInstance(instances[i], pointer, subsystems, vehicle, issues);
  }
  return out;
}

}  // namespace railflex::model
