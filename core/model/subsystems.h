#pragma once
// Reusable subsystems of a scenario file: a part of the vehicle (e.g. a bogie) defined once under
// "subsystems" and placed any number of times by "vehicle.instances", each with its own name, offset and
// parameter values. expandSubsystems() turns such a document into the plain one the schema describes:
// every item of an instance is copied into the vehicle's arrays with its name prefixed by
// "<instance>_", references between items of the same subsystem follow the prefix, "$parameter" strings
// are replaced by the instance's values (or the subsystem's defaults) and positions move by the
// instance's offset. docs/subsystems.md describes the format.
#include <string>

#include <nlohmann/json.hpp>

#include "core/base/error.h"

namespace railflex::model {

// True when the document uses subsystems (has "subsystems" or "vehicle.instances").
bool hasSubsystems(const nlohmann::json& document);

// The document with every instance expanded and "subsystems" / "vehicle.instances" removed; a document
// without them is returned unchanged. Problems (unknown subsystem or parameter, a parameter without a
// value, duplicate instance names, malformed parts) go to `issues` with the JSON pointer in the file.
nlohmann::json expandSubsystems(const nlohmann::json& document, IssueList& issues);

}  // namespace railflex::model
