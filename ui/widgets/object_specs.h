#pragma once
// The schema of any object of a scenario document, found by its JSON pointer: the objects of the scenario
// schema itself and those whose schema a higher layer defines (force elements, chosen by their "type").
// The scenario tree and the property editor both show objects through this one lookup.
#include <string>

#include <nlohmann/json.hpp>

#include "core/base/schema.h"

namespace railflex::widgets {

// The schema of the object at `pointer` ("" = the scenario), or nullptr when the pointer names no object
// (a plain value, an unknown key, a force element of unknown type).
const schema::ObjectSpec* objectSpecAt(const nlohmann::json& document, const std::string& pointer);

// The schema of one element of the external array `field` (e.g. /vehicle/force_elements) as written in
// `element`, or nullptr.
const schema::ObjectSpec* externalElementSpec(const std::string& array_pointer, const nlohmann::json& element);

}  // namespace railflex::widgets
