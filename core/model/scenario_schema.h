#pragma once
// The schema of the scenario file: every field with its type, unit, default and description.
#include <memory>
#include <string>

#include "core/base/schema.h"

namespace railflex::model {

const schema::ObjectSpec& scenarioSchema();
// The field reference of the scenario format (docs/scenario-reference.md), generated from the schema.
std::string scenarioReferenceMarkdown();

}  // namespace railflex::model
