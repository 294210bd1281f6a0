#include "ui/widgets/vehicle_editing.h"

#include <set>

#include <fmt/format.h>

namespace railflex::widgets {

namespace {

using json = nlohmann::json;

const json& arrayAt(const json& document, const std::string& pointer) {
  static const json empty = json::array();
  const json::json_pointer p(pointer);
  return document.contains(p) && document.at(p).is_array() ? document.at(p) : empty;
}

std::string nameOf(const json& item) {
  return item.is_object() && item.contains("name") && item["name"].is_string() ? item["name"].get<std::string>() : "";
}

std::set<std::string> usedNames(const json& document) {
  std::set<std::string> names;
  for (const auto kind :
       {VehicleItemKind::Wheelset, VehicleItemKind::Body, VehicleItemKind::Joint, VehicleItemKind::ForceElement})
    for (const auto& item : arrayAt(document, arrayPointer(kind))) names.insert(nameOf(item));
  return names;
}

// The stem of a name without its trailing number: "frame12" -> "frame".
std::string stemOf(const std::string& name) {
  size_t end = name.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  std::string stem = name.substr(0, end);
  return stem.empty() ? "item" : stem;
}

json forceElementTemplate(const std::string& type) {
  if (type == "point_to_point")
    return {{"free_length", 0.3}, {"point_b", {0.0, 0.0, -0.3}}, {"stiffness", 1.0e6}, {"damping", 1.0e4}};
  if (type == "bushing") return {{"stiffness", {1.0e7, 1.0e7, 1.0e7, 1.0e5, 1.0e5, 1.0e5}}};
  if (type == "friction_damper") return {{"mu_static", 0.3}, {"stick_stiffness", 1.0e7}, {"normal_force", 1.0e4}};
  if (type == "bump_stop") return {{"clearance", 0.01}, {"stiffness", 1.0e7}};
  if (type == "series_spring_damper")
    return {{"free_length", 0.3}, {"point_b", {0.0, 0.0, -0.3}}, {"stiffness", 1.0e7}, {"damping", 1.0e4}};
  return json::object();
}

}  // namespace

std::string arrayPointer(VehicleItemKind kind) {
  switch (kind) {
    case VehicleItemKind::Wheelset:
      return "/vehicle/wheelsets";
    case VehicleItemKind::Body:
      return "/vehicle/bodies";
    case VehicleItemKind::Joint:
      return "/vehicle/joints";
    case VehicleItemKind::ForceElement:
      return "/vehicle/force_elements";
  }
  return {};
}

bool vehicleItemAt(const std::string& pointer, VehicleItemKind& kind, size_t& index) {
  for (const auto k :
       {VehicleItemKind::Wheelset, VehicleItemKind::Body, VehicleItemKind::Joint, VehicleItemKind::ForceElement}) {
    const std::string array = arrayPointer(k) + "/";
    if (pointer.rfind(array, 0) != 0) continue;
    const size_t end = pointer.find('/', array.size());
    const std::string token = pointer.substr(array.size(), end == std::string::npos ? end : end - array.size());
    if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos) return false;
    kind = k;
    index = std::stoul(token);
    return true;
  }
  return false;
}

std::string uniqueName(const json& document, const std::string& stem) {
  const auto used = usedNames(document);
  for (int i = 1;; ++i) {
    std::string name = fmt::format("{}{}", stem, i);
    if (!used.count(name)) return name;
  }
}

json newVehicleItem(VehicleItemKind kind, const json& document, const std::string& force_element_type) {
  const json& bodies = arrayAt(document, arrayPointer(VehicleItemKind::Body));
  const json& wheelsets = arrayAt(document, arrayPointer(VehicleItemKind::Wheelset));
  switch (kind) {
    case VehicleItemKind::Wheelset:
      return {{"name", uniqueName(document, "wheelset")},
              {"mass", 1500.0},
              {"inertia", {800.0, 120.0, 800.0}},
              {"position", 2.5 * static_cast<double>(wheelsets.size())}};
    case VehicleItemKind::Body:
      return {{"name", uniqueName(document, "body")},
              {"mass", 1000.0},
              {"inertia", {400.0, 400.0, 600.0}},
              {"position", {0.0, 0.0, 1.0}},
              {"box", {1.0, 1.0, 0.4}}};
    case VehicleItemKind::Joint: {
      std::set<std::string> jointed;
      for (const auto& j : arrayAt(document, arrayPointer(VehicleItemKind::Joint)))
        if (j.is_object() && j.contains("child") && j["child"].is_string()) jointed.insert(j["child"]);
      std::string child = bodies.empty() ? "" : nameOf(bodies.front());
      for (const auto& b : bodies)
        if (!jointed.count(nameOf(b))) {
          child = nameOf(b);
          break;
        }
      return {{"name", uniqueName(document, "joint")}, {"type", "free"}, {"parent", "ground"}, {"child", child}};
    }
    case VehicleItemKind::ForceElement: {
      json item = forceElementTemplate(force_element_type);
      item["type"] = force_element_type;
      item["name"] = uniqueName(document, force_element_type == "point_to_point" ? "spring" : force_element_type);
      item["body_a"] = "ground";
      item["body_b"] = !bodies.empty()      ? nameOf(bodies.front())
                       : !wheelsets.empty() ? nameOf(wheelsets.front())
                                            : "ground";
      return item;
    }
  }
  return json::object();
}

json duplicatedVehicleItem(VehicleItemKind kind, const json& item, const json& document) {
  json copy = item;
  copy["name"] = uniqueName(document, stemOf(nameOf(item)));
  if (kind == VehicleItemKind::Wheelset) copy["position"] = item.value("position", 0.0) + 2.5;
  if (kind == VehicleItemKind::Body && item.contains("position") && item["position"].is_array() &&
      item["position"].size() == 3 && item["position"][0].is_number())
    copy["position"][0] = item["position"][0].get<double>() + 2.5;
  return copy;
}

json withAppended(const json& document, const std::string& array_pointer, json item) {
  json array = arrayAt(document, array_pointer);
  array.push_back(std::move(item));
  return array;
}

json withRemoved(const json& document, const std::string& array_pointer, size_t index) {
  json array = arrayAt(document, array_pointer);
  if (index < array.size()) array.erase(array.begin() + static_cast<std::ptrdiff_t>(index));
  return array;
}

std::vector<std::string> referencesTo(const json& document, const std::string& name) {
  std::vector<std::string> out;
  const std::pair<VehicleItemKind, std::vector<const char*>> keys[] = {
      {VehicleItemKind::Joint, {"parent", "child"}}, {VehicleItemKind::ForceElement, {"body_a", "body_b"}}};
  for (const auto& [kind, fields] : keys)
    for (const auto& item : arrayAt(document, arrayPointer(kind)))
      for (const char* f : fields)
        if (item.is_object() && item.contains(f) && item[f] == name) {
          out.push_back(nameOf(item));
          break;
        }
  return out;
}

}  // namespace railflex::widgets
