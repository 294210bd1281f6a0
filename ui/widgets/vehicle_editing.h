#pragma once
// The document operations behind the vehicle editor's Add, Duplicate and Delete: plain JSON in, JSON out,
// so the editor applies each as one undoable edit of the whole array (ScenarioDocument::edit).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace railflex::widgets {

enum class VehicleItemKind { Wheelset, Body, Joint, ForceElement };

// "/vehicle/wheelsets", "/vehicle/bodies", "/vehicle/joints", "/vehicle/force_elements".
std::string arrayPointer(VehicleItemKind kind);
// The kind whose array holds the element at `pointer` (e.g. "/vehicle/bodies/2/position"); false if none.
bool vehicleItemAt(const std::string& pointer, VehicleItemKind& kind, size_t& index);

// A name not yet used by any wheelset, body, joint or force element: stem1, stem2, ...
std::string uniqueName(const nlohmann::json& document, const std::string& stem);

// A new, valid item with typical railway values. A joint connects the first body that has no joint yet to
// the ground; a force element (of `force_element_type`) connects the ground to the first body or wheelset.
nlohmann::json newVehicleItem(VehicleItemKind kind, const nlohmann::json& document,
                              const std::string& force_element_type = "point_to_point");

// A copy of `item` under a new unique name; bodies and wheelsets are moved 2.5 m forward so the copy is
// seen beside the original.
nlohmann::json duplicatedVehicleItem(VehicleItemKind kind, const nlohmann::json& item, const nlohmann::json& document);

// The array at `array_pointer` with `item` appended / element `index` removed (the document is unchanged).
nlohmann::json withAppended(const nlohmann::json& document, const std::string& array_pointer, nlohmann::json item);
nlohmann::json withRemoved(const nlohmann::json& document, const std::string& array_pointer, size_t index);

// Joints and force elements that refer to `name` (as parent, child, body_a or body_b), by their names.
std::vector<std::string> referencesTo(const nlohmann::json& document, const std::string& name);

}  // namespace railflex::widgets
