#include "core/base/schema.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

namespace railflex::schema {

using nlohmann::json;

const Field* ObjectSpec::find(const std::string& key) const {
  for (const auto& f : fields)
    if (f.key == key) return &f;
  return nullptr;
}

namespace {
Field make(std::string key, ValueType type, std::string unit, std::string description) {
  Field f;
  f.key = std::move(key);
  f.type = type;
  f.unit = std::move(unit);
  f.description = std::move(description);
  return f;
}

std::string typeName(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string boundText(const Field& f) {
  std::string text;
  const std::string unit = f.unit.empty() ? "" : " " + f.unit;
  if (f.minimum) text += fmt::format("{} {}{}", f.minimum_exclusive ? ">" : ">=", *f.minimum, unit);
  if (f.maximum)
    text += fmt::format("{}{} {}{}", text.empty() ? "" : ", ", f.maximum_exclusive ? "<" : "<=", *f.maximum, unit);
  for (size_t i = 0; i < f.element_limits.size(); ++i)
    text += fmt::format("{}|[{}]| <= {}{}{}", text.empty() ? "" : ", ", i, f.element_limits[i].value,
                        *f.element_limits[i].unit ? " " : "", f.element_limits[i].unit);
  return text;
}

void checkNumberRange(const Field& f, double v, const std::string& where, IssueList& issues, int element = -1) {
  if (!std::isfinite(v)) {
    issues.add(where, "expected a finite number");
    return;
  }
  if (element >= 0 && element < static_cast<int>(f.element_limits.size())) {
    const auto& limit = f.element_limits[static_cast<size_t>(element)];
    if (std::abs(v) > limit.value)
      issues.add(where, fmt::format("must be within +-{}{}{}, got {}: {}", limit.value, *limit.unit ? " " : "",
                                    limit.unit, v, limit.why));
    return;
  }

  const bool low = f.minimum && (f.minimum_exclusive ? v <= *f.minimum : v < *f.minimum);
  const bool high = f.maximum && (f.maximum_exclusive ? v >= *f.maximum : v > *f.maximum);
  // The reason of a plausibility bound belongs to its upper side (and to both of a symmetric one).
  const bool symmetric = f.minimum && f.maximum && *f.minimum == -*f.maximum;
  const std::string why = !f.bound_reason.empty() && (high || symmetric) ? ": " + f.bound_reason : "";
  if (low || high) issues.add(where, fmt::format("must be {}, got {}{}", boundText(f), v, why));
}

std::string escapePointerToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

json normalizeValue(const json& value, const Field& f, const std::string& where, IssueList& issues) {
  switch (f.type) {
    case ValueType::Number:
      if (!value.is_number()) {
        issues.add(where, fmt::format("expected {}, got {}", describeType(f), typeName(value)));
        return f.default_value;
      }
      checkNumberRange(f, value.get<double>(), where, issues);
      return value;
    case ValueType::Integer:
      if (!value.is_number_integer()) {
        issues.add(where, fmt::format("expected {}, got {}", describeType(f), typeName(value)));
        return f.default_value;
      }
      checkNumberRange(f, static_cast<double>(value.get<long long>()), where, issues);
      return value;
    case ValueType::Boolean:
      if (!value.is_boolean()) issues.add(where, fmt::format("expected true or false, got {}", typeName(value)));
      return value;
    case ValueType::String:
    case ValueType::Path:
      if (!value.is_string())
        issues.add(where, fmt::format("expected a string, got {}", typeName(value)));
      else if (f.type == ValueType::Path && value.get<std::string>().empty())
        issues.add(where, "expected a file path, got an empty string");
      return value;
    case ValueType::Enum: {
      if (!value.is_string()) {
        issues.add(where, fmt::format("expected {}, got {}", describeType(f), typeName(value)));
        return value;
      }
      const auto s = value.get<std::string>();
      bool ok = false;
      for (const auto& c : f.choices) ok = ok || c == s;
      if (!ok) issues.add(where, fmt::format("expected {}, got \"{}\"", describeType(f), s));
      return value;
    }
    case ValueType::Vector: {
      if (!value.is_array()) {
        issues.add(where, fmt::format("expected {}, got {}", describeType(f), typeName(value)));
        return value;
      }
      if ((f.vector_size > 0 && static_cast<int>(value.size()) != f.vector_size) || value.empty()) {
        issues.add(where, fmt::format("expected {}, got {} element(s)", describeType(f), value.size()));
        return value;
      }
      for (size_t i = 0; i < value.size(); ++i) {
        const auto at = where + "/" + std::to_string(i);
        if (!value[i].is_number())
          issues.add(at, fmt::format("expected a number, got {}", typeName(value[i])));
        else
          checkNumberRange(f, value[i].get<double>(), at, issues, static_cast<int>(i));
      }
      return value;
    }
    case ValueType::Object:
      if (!value.is_object()) {
        issues.add(where, fmt::format("expected an object ({}), got {}", f.object->name, typeName(value)));
        return value;
      }
      return normalize(value, *f.object, where, issues);
    case ValueType::ExternalArray:
      if (!value.is_array()) {
        issues.add(where, fmt::format("expected {}, got {}", describeType(f), typeName(value)));
        return json::array();
      }
      for (size_t i = 0; i < value.size(); ++i)
        if (!value[i].is_object())
          issues.add(where + "/" + std::to_string(i), fmt::format("expected an object, got {}", typeName(value[i])));
      return value;
    case ValueType::ObjectArray: {
      if (!value.is_array()) {
        issues.add(where, fmt::format("expected an array of {} objects, got {}", f.object->name, typeName(value)));
        return value;
      }
      json out = json::array();
      for (size_t i = 0; i < value.size(); ++i) {
        const auto at = where + "/" + std::to_string(i);
        if (!value[i].is_object()) {
          issues.add(at, fmt::format("expected an object ({}), got {}", f.object->name, typeName(value[i])));
          out.push_back(value[i]);
        } else {
          out.push_back(normalize(value[i], *f.object, at, issues));
        }
      }
      return out;
    }
  }
  return value;
}
}  // namespace

Field number(std::string key, std::string unit, std::string description) {
  return make(std::move(key), ValueType::Number, std::move(unit), std::move(description));
}
Field integer(std::string key, std::string description) {
  return make(std::move(key), ValueType::Integer, "", std::move(description));
}
Field boolean(std::string key, std::string description) {
  return make(std::move(key), ValueType::Boolean, "", std::move(description));
}
Field text(std::string key, std::string description) {
  return make(std::move(key), ValueType::String, "", std::move(description));
}
Field path(std::string key, std::string description) {
  return make(std::move(key), ValueType::Path, "", std::move(description));
}
Field choice(std::string key, std::vector<std::string> choices, std::string description) {
  Field f = make(std::move(key), ValueType::Enum, "", std::move(description));
  f.choices = std::move(choices);
  return f;
}
Field vector(std::string key, int size, std::string unit, std::string description) {
  Field f = make(std::move(key), ValueType::Vector, std::move(unit), std::move(description));
  f.vector_size = size;
  return f;
}
Field object(std::string key, std::shared_ptr<const ObjectSpec> spec, std::string description) {
  Field f = make(std::move(key), ValueType::Object, "", std::move(description));
  f.object = std::move(spec);
  f.default_value = json::object();
  return f;
}
Field objectArray(std::string key, std::shared_ptr<const ObjectSpec> spec, std::string description) {
  Field f = make(std::move(key), ValueType::ObjectArray, "", std::move(description));
  f.object = std::move(spec);
  f.default_value = json::array();
  return f;
}

Field externalArray(std::string key, std::string element_name, std::string description) {
  Field f = make(std::move(key), ValueType::ExternalArray, "", std::move(description));
  f.choices = {std::move(element_name)};
  f.default_value = json::array();
  return f;
}

json normalize(const json& input, const ObjectSpec& spec, const std::string& pointer, IssueList& issues) {
  json out = json::object();
  if (!input.is_object()) {
    issues.add(pointer.empty() ? "/" : pointer,
               fmt::format("expected an object ({}), got {}", spec.name, typeName(input)));
    return out;
  }
  for (const auto& [key, value] : input.items()) {
    if (!spec.find(key)) {
      std::string known;
      for (const auto& f : spec.fields) known += (known.empty() ? "" : ", ") + f.key;
      issues.add(pointer + "/" + escapePointerToken(key),
                 fmt::format("unknown field \"{}\" in {}; known fields: {}", key, spec.name, known));
    }
  }
  for (const auto& f : spec.fields) {
    const auto where = pointer + "/" + escapePointerToken(f.key);
    const auto it = input.find(f.key);
    if (it == input.end()) {
      if (f.required) {
        issues.add(where, fmt::format("missing required field \"{}\" ({})", f.key, describeType(f)));
      } else if (f.type == ValueType::Object) {
        out[f.key] = normalize(json::object(), *f.object, where, issues);
      } else if (!f.default_value.is_null()) {
        out[f.key] = f.default_value;
      }
      continue;
    }
    out[f.key] = normalizeValue(*it, f, where, issues);
  }
  return out;
}

const Field* findField(const ObjectSpec& root, const std::string& pointer) {
  const ObjectSpec* spec = &root;
  const Field* field = nullptr;
  size_t pos = 0;
  while (pos < pointer.size()) {
    if (pointer[pos] != '/') return nullptr;
    const size_t next = pointer.find('/', pos + 1);
    const std::string token = pointer.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
    pos = next == std::string::npos ? pointer.size() : next;
    const bool isIndex = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
    if (isIndex && field && (field->type == ValueType::ObjectArray || field->type == ValueType::Vector)) continue;
    if (!spec) return nullptr;
    field = spec->find(token);
    if (!field) return nullptr;
    spec = field->object.get();
  }
  return field;
}

std::string describeType(const Field& f) {
  const std::string unit = f.unit.empty() ? "" : fmt::format(" [{}]", f.unit);
  const std::string bounds = boundText(f);
  const std::string tail = bounds.empty() ? "" : ", " + bounds;
  switch (f.type) {
    case ValueType::Number:
      return "a number" + unit + tail;
    case ValueType::Integer:
      return "an integer" + tail;
    case ValueType::Boolean:
      return "true or false";
    case ValueType::String:
      return "a string";
    case ValueType::Path:
      return "a file path (relative to the scenario file)";
    case ValueType::Enum: {
      std::string c;
      for (const auto& s : f.choices) c += (c.empty() ? "" : ", ") + ("\"" + s + "\"");
      return "one of " + c;
    }
    case ValueType::Vector:
      return (f.vector_size > 0 ? fmt::format("an array of {} numbers", f.vector_size)
                                : std::string("an array of numbers")) +
             unit + tail;
    case ValueType::Object:
      return "an object (" + f.object->name + ")";
    case ValueType::ObjectArray:
      return "an array of " + f.object->name + " objects";
    case ValueType::ExternalArray:
      return "an array of " + f.choices.front() + " objects";
  }
  return "a value";
}

namespace {
void markdownSection(const ObjectSpec& spec, const std::string& title, std::string& out,
                     std::set<const ObjectSpec*>& done) {
  if (!done.insert(&spec).second) return;
  out += fmt::format("\n### {}\n\n{}\n\n", title, spec.description);
  out += "| field | type | unit | default | description |\n|---|---|---|---|---|\n";
  for (const auto& f : spec.fields) {
    std::string def = f.required ? "**required**" : (f.default_value.is_null() ? "(none)" : f.default_value.dump());
    if (f.type == ValueType::Object && !f.required) def = "(object of defaults)";
    std::string type = describeType(f);
    // Units have their own column.
    if (!f.unit.empty()) {
      const auto u = " [" + f.unit + "]";
      if (auto p = type.find(u); p != std::string::npos) type.erase(p, u.size());
    }
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", f.key, type, f.unit.empty() ? "-" : f.unit,
                       def == "\"\"" ? "empty" : def, f.description);
  }
  for (const auto& f : spec.fields)
    if (f.object) markdownSection(*f.object, title + " / " + f.key, out, done);
}
}  // namespace

std::string toMarkdown(const ObjectSpec& root) {
  std::string out;
  std::set<const ObjectSpec*> done;
  markdownSection(root, root.name, out, done);
  return out;
}

}  // namespace railflex::schema
