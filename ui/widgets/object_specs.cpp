#include "ui/widgets/object_specs.h"

#include <stdexcept>

#include "core/engine/scenario_fields.h"
#include "core/model/scenario_schema.h"

namespace railflex::widgets {

namespace {

constexpr const char* kForceElements = "/vehicle/force_elements";

// Splits "/a/b/3/c" after the external array "/a/b": index 3 and the rest "/c".
bool splitElement(const std::string& pointer, const std::string& array, size_t& index, std::string& rest) {
  if (pointer.rfind(array + "/", 0) != 0) return false;
  const size_t start = array.size() + 1;
  const size_t end = pointer.find('/', start);
  const std::string token = pointer.substr(start, end == std::string::npos ? std::string::npos : end - start);
  if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos) return false;
  index = std::stoul(token);
  rest = end == std::string::npos ? std::string() : pointer.substr(end);
  return true;
}

const schema::ObjectSpec* descend(const schema::ObjectSpec& spec, const std::string& rest) {
  if (rest.empty()) return &spec;
  const schema::Field* f = schema::findField(spec, rest);
  return f ? f->object.get() : nullptr;
}

}  // namespace

const schema::ObjectSpec* externalElementSpec(const std::string& array_pointer, const nlohmann::json& element) {
  if (array_pointer != kForceElements || !element.is_object() || !element.contains("type") ||
      !element["type"].is_string())
    return nullptr;
  try {
    return &engine::forceElementSpec(element["type"].get<std::string>());
  } catch (const std::out_of_range&) {
    return nullptr;
  }
}

const schema::ObjectSpec* objectSpecAt(const nlohmann::json& document, const std::string& pointer) {
  const auto& root = model::scenarioSchema();
  if (pointer.empty()) return &root;
  size_t index = 0;
  std::string rest;
  if (splitElement(pointer, kForceElements, index, rest)) {
    const nlohmann::json::json_pointer array(kForceElements);
    if (!document.contains(array) || !document.at(array).is_array() || index >= document.at(array).size())
      return nullptr;
    const schema::ObjectSpec* spec = externalElementSpec(kForceElements, document.at(array)[index]);
    return spec ? descend(*spec, rest) : nullptr;
  }
  const schema::Field* f = schema::findField(root, pointer);
  return f ? f->object.get() : nullptr;
}

}  // namespace railflex::widgets
