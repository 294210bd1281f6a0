#pragma once
// Scenario-file description of the force elements: one schema per element type (strict, with units
// and defaults, the source of the field reference in docs/methods/force-elements.md) and the reader
// that validates a JSON object and builds the element. Every problem is reported with the JSON
// pointer of the field and what was expected.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/base/schema.h"
#include "core/mbs/force_elements/force_element.h"

namespace railflex::mbs {

// The "type" values and their schemas.
const std::vector<std::string>& forceElementTypes();
const schema::ObjectSpec& forceElementSpec(const std::string& type);  // throws std::out_of_range

// Validates `input` (an object with a "type") and builds the element. Problems go to `issues`
// with pointers below `pointer`; returns nullptr if there was any.
std::unique_ptr<ForceElement> readForceElement(const nlohmann::json& input, const std::string& pointer,
                                               IssueList& issues);

}  // namespace railflex::mbs
