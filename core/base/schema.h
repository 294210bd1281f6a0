#pragma once
// Declarative schema of JSON input files. One schema serves four jobs: strict validation with all
// errors reported at once (JSON pointer + what was expected), filling defaults (so a saved file
// holds every field and round-trips), the generated field reference in docs/, and the units and
// descriptions the GUI property editor shows.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/base/plausible.h"

namespace railflex::schema {

// ExternalArray: an array of objects whose content a higher layer validates (e.g. force elements,
// one schema per "type"); normalize() only checks that it is an array of objects.
enum class ValueType { Number, Integer, Boolean, String, Enum, Vector, Object, ObjectArray, Path, ExternalArray };

struct ObjectSpec;

struct Field {
  std::string key;
  ValueType type = ValueType::Number;
  std::string unit;         // SI unit of a number ("" for dimensionless)
  std::string description;  // one sentence for docs and tooltips
  bool required = false;
  nlohmann::json default_value;  // used when the field is absent and not required
  std::optional<double> minimum;
  bool minimum_exclusive = false;
  std::optional<double> maximum;
  bool maximum_exclusive = false;
  std::string bound_reason;  // why the bounds are what they are (a plausible::Limit), said with a violation
  // Vector: per element bounds (+- limit, size vector_size) that replace minimum / maximum, for vectors that
  // mix units.
  std::vector<plausible::Limit> element_limits;
  std::vector<std::string> choices;          // Enum
  int vector_size = 0;                       // Vector: fixed length, 0 = any length >= 1
  std::shared_ptr<const ObjectSpec> object;  // Object / ObjectArray element
  // A file name (Path, or a String that names a file): the GUI offers a file dialog with this filter
  // (Qt syntax, e.g. "CSV files (*.csv)"); `written`: the file is an output (a save dialog).
  std::string file_filter;
  bool written = false;

  // Fluent setters used by the schema tables.
  Field&& isRequired() && {
    required = true;
    return std::move(*this);
  }
  Field&& defaults(nlohmann::json v) && {
    default_value = std::move(v);
    return std::move(*this);
  }
  Field&& positive() && {
    minimum = 0.0;
    minimum_exclusive = true;
    return std::move(*this);
  }
  Field&& nonNegative() && {
    minimum = 0.0;
    return std::move(*this);
  }
  Field&& atLeast(double v) && {
    minimum = v;
    minimum_exclusive = false;
    return std::move(*this);
  }
  Field&& atMost(double v) && {
    maximum = v;
    return std::move(*this);
  }
  Field&& files(std::string filter, bool output = false) && {
    file_filter = std::move(filter);
    written = output;
    return std::move(*this);
  }
  // Whether the GUI offers a file dialog for the field.
  bool namesFile() const { return type == ValueType::Path || !file_filter.empty(); }
  Field&& range(double lo, double hi) && {
    minimum = lo;
    maximum = hi;
    return std::move(*this);
  }
  // Strictly below `v` (e.g. Poisson's ratio < 0.5).
  Field&& below(double v) && {
    maximum = v;
    maximum_exclusive = true;
    return std::move(*this);
  }
  // Plausibility bounds (core/base/plausible.h): at most `limit`, or within +- `limit`; the error says why.
  Field&& upTo(plausible::Limit limit) && {
    maximum = limit.value;
    bound_reason = limit.why;
    return std::move(*this);
  }
  // (A lower bound set before, like positive(), stays.)
  Field&& magnitude(plausible::Limit limit) && {
    if (!minimum || *minimum < -limit.value) {
      minimum = -limit.value;
      minimum_exclusive = false;
    }
    return std::move(*this).upTo(limit);
  }
  // A vector of mixed units: element i within +- limits[i].
  Field&& magnitudes(std::vector<plausible::Limit> limits) && {
    element_limits = std::move(limits);
    return std::move(*this);
  }
};

struct ObjectSpec {
  std::string name;         // for docs: "wheelset"
  std::string description;  // one paragraph for docs
  std::vector<Field> fields;

  const Field* find(const std::string& key) const;
};

// Field constructors.
Field number(std::string key, std::string unit, std::string description);
Field integer(std::string key, std::string description);
Field boolean(std::string key, std::string description);
Field text(std::string key, std::string description);
Field path(std::string key, std::string description);
Field choice(std::string key, std::vector<std::string> choices, std::string description);
Field vector(std::string key, int size, std::string unit, std::string description);
Field object(std::string key, std::shared_ptr<const ObjectSpec> spec, std::string description);
Field objectArray(std::string key, std::shared_ptr<const ObjectSpec> spec, std::string description);
Field externalArray(std::string key, std::string element_name, std::string description);

// Validates `input` against `spec`; returns it with every absent optional field filled with its
// default. Every problem goes to `issues` with the JSON pointer below `pointer`.
nlohmann::json normalize(const nlohmann::json& input, const ObjectSpec& spec, const std::string& pointer,
                         IssueList& issues);

// The field a JSON pointer ("/vehicle/wheelsets/0/mass") designates, or nullptr.
const Field* findField(const ObjectSpec& root, const std::string& pointer);

// Human-readable type of a field ("number [kg], > 0").
std::string describeType(const Field& field);

// Markdown reference of a schema tree (tables of fields with type, unit, default, description).
std::string toMarkdown(const ObjectSpec& root);

}  // namespace railflex::schema
