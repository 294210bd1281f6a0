#pragma once
// The field specifications of scenario objects that the editors need, from the layers that own them: the
// user interface reaches the multibody layer's force element schemas through the engine.
#include <string>
#include <vector>

#include "core/base/schema.h"

namespace railflex::engine {

// The force element "type" values and the schema of each (core/mbs/force_elements/force_element_schema.h).
const std::vector<std::string>& forceElementTypes();
const schema::ObjectSpec& forceElementSpec(const std::string& type);  // throws std::out_of_range

}  // namespace railflex::engine
