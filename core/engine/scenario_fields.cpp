#include "core/engine/scenario_fields.h"

#include "core/mbs/force_elements/force_element_schema.h"

namespace railflex::engine {

const std::vector<std::string>& forceElementTypes() {
  return mbs::forceElementTypes();
}

const schema::ObjectSpec& forceElementSpec(const std::string& type) {
  return mbs::forceElementSpec(type);
}

}  // namespace railflex::engine
