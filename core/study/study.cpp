#include "core/study/study.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/base/json_file.h"
#include "core/base/schema.h"
#include "core/engine/model.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/scenario.h"
#include "core/model/scenario_schema.h"
#include "core/study/sampling.h"

namespace railflex::study {
namespace {

using nlohmann::json;

constexpr const char* kStatisticNames[] = {"max", "min", "abs_max", "rms", "mean", "value"};
constexpr const char* kMethodNames[] = {"grid", "latin_hypercube", "random"};

std::string typeName(const json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "true or false";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

bool sameKind(const json& a, const json& b) {
  return (a.is_number() && b.is_number()) || (a.is_string() && b.is_string()) || (a.is_boolean() && b.is_boolean()) ||
         (a.is_array() && b.is_array()) || (a.is_object() && b.is_object());
}

// Checks that `object` has only `allowed` keys.
void onlyKeys(const json& object, const std::string& where, std::initializer_list<const char*> allowed,
              IssueList& issues) {
  for (const auto& [key, value] : object.items()) {
    (void)value;
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      issues.add(where + "/" + key, fmt::format("unknown field \"{}\" (expected one of: {})", key, list));
    }
  }
}

std::optional<double> numberAt(const json& object, const char* key, const std::string& where, IssueList& issues) {
  const auto it = object.find(key);
  if (it == object.end()) return std::nullopt;
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    issues.add(where + "/" + key, fmt::format("expected a finite number, got {}", typeName(*it)));
    return std::nullopt;
  }
  return it->get<double>();
}

// The value the scenario has at `pointer`: the file's, else the default the scenario's normalized document has
// there (a field the file leaves out) provided the file has its parent. Null when neither.
json scenarioValue(const json& scenario, const json* normalized, const json::json_pointer& pointer) {
  if (scenario.contains(pointer)) return scenario.at(pointer);
  if (normalized && pointer != json::json_pointer() && scenario.contains(pointer.parent_pointer()) &&
      normalized->contains(pointer))
    return normalized->at(pointer);
  return nullptr;
}

std::optional<Variable> variableFromJson(const json& v, const std::string& where, const json& scenario,
                                         const json* normalized, const Sampling& sampling, IssueList& issues) {
  if (!v.is_object()) {
    issues.add(where, fmt::format("expected an object {{\"pointer\": ..., \"values\": [...]}}, got {}", typeName(v)));
    return std::nullopt;
  }
  onlyKeys(v, where, {"pointer", "values", "from", "to", "count", "step"}, issues);
  Variable var;
  const size_t before = issues.issues().size();
  const auto p = v.find("pointer");
  json base;
  if (p == v.end() || !p->is_string()) {
    issues.add(where + "/pointer", "required: the JSON pointer of the scenario field, e.g. \"/simulation/speed\"");
  } else {
    var.pointer = p->get<std::string>();
    try {
      const json::json_pointer pointer(var.pointer);
      if (var.pointer.empty() || var.pointer == "/format" || var.pointer == "/version")
        issues.add(where + "/pointer", fmt::format("\"{}\" is not a field a study can vary", var.pointer));
      else {
        base = scenarioValue(scenario, normalized, pointer);
        if (base.is_null())
          issues.add(where + "/pointer",
                     fmt::format("\"{}\" does not exist in the scenario (a field of the scenario file, or one "
                                 "with a default inside an object the file has)",
                                 var.pointer));
      }
    } catch (const json::exception&) {
      issues.add(
          where + "/pointer",
          fmt::format("\"{}\" is not a JSON pointer (expected \"/name/0/field\", each step after a '/')", var.pointer));
    }
  }
  const schema::Field* field = var.pointer.empty() ? nullptr : schema::findField(model::scenarioSchema(), var.pointer);
  const auto values = v.find("values");
  const bool has_range = v.contains("from") || v.contains("to") || v.contains("count") || v.contains("step");
  if (values != v.end() && has_range) {
    issues.add(where, "give either \"values\" or a range (\"from\", \"to\" and \"count\" or \"step\"), not both");
  } else if (values != v.end()) {
    if (!values->is_array() || values->empty()) {
      issues.add(where + "/values", fmt::format("expected a non-empty list of values, got {}",
                                                values->is_array() ? "an empty list" : typeName(*values)));
    } else {
      for (size_t i = 0; i < values->size(); ++i) {
        const json& value = (*values)[i];
        if (!base.is_null() && !sameKind(value, base))
          issues.add(fmt::format("{}/values/{}", where, i),
                     fmt::format("expected {} like the scenario's {} ({}), got {}", typeName(base), var.pointer,
                                 base.dump(), typeName(value)));
        else if (value.is_null())
          issues.add(fmt::format("{}/values/{}", where, i), "null is not a value");
        var.values.push_back(value);
      }
      var.integer =
          std::all_of(var.values.begin(), var.values.end(), [](const json& x) { return x.is_number_integer(); });
    }
  } else if (has_range) {
    var.is_range = true;
    const auto from = numberAt(v, "from", where, issues);
    const auto to = numberAt(v, "to", where, issues);
    const auto count = v.find("count");
    const auto step = numberAt(v, "step", where, issues);
    if (!from) issues.add(where + "/from", "a range needs \"from\" (a number)");
    if (!to) issues.add(where + "/to", "a range needs \"to\" (a number)");
    if (!base.is_null() && !base.is_number())
      issues.add(where,
                 fmt::format("a range needs a numeric field; the scenario's {} is {}", var.pointer, typeName(base)));
    if (count != v.end() && v.contains("step")) issues.add(where, "give \"count\" or \"step\", not both");
    int n = 0;
    if (count != v.end()) {
      if (!count->is_number_integer() || count->get<long long>() < 1 || count->get<long long>() > 1000000)
        issues.add(where + "/count", fmt::format("expected an integer from 1 to 1000000, got {}", count->dump()));
      else
        n = count->get<int>();
    }
    if (step && !(*step > 0)) issues.add(where + "/step", fmt::format("expected a number > 0, got {}", *step));
    if (from && to) {
      var.from = *from;
      var.to = *to;
      if (*to < *from) issues.add(where + "/to", fmt::format("expected to >= from ({}), got {}", *from, *to));
    }
    const bool integer_field =
        field ? field->type == schema::ValueType::Integer
              : base.is_number_integer() && from && to && std::floor(*from) == *from && std::floor(*to) == *to;
    var.integer = integer_field;
    if (sampling.method == SamplingMethod::Grid && count == v.end() && !step)
      issues.add(where, "a range in a grid needs \"count\" (points from `from` to `to`) or \"step\"");
    if (issues.issues().size() == before && from && to) {
      std::vector<double> points;
      if (n > 0)
        points = linearPoints(*from, *to, n);
      else if (step) {
        if ((*to - *from) / *step > 1e6)
          issues.add(where + "/step", "more than a million points");
        else
          points = steppedPoints(*from, *to, *step);
      }
      for (double x : points) var.values.push_back(var.integer ? json(std::llround(x)) : json(x));
    }
  } else {
    issues.add(where, "expected \"values\" (a list) or a range (\"from\", \"to\" and \"count\" or \"step\")");
  }
  if (issues.issues().size() != before) return std::nullopt;
  return var;
}

}  // namespace

const char* toString(SamplingMethod method) {
  return kMethodNames[static_cast<int>(method)];
}
const char* toString(Statistic statistic) {
  return kStatisticNames[static_cast<int>(statistic)];
}

std::vector<std::string> Quantity::channels() const {
  if (derived == "nadal_ratio")
    return {fmt::format("/{}/rail/{}/fy", wheelset, side), fmt::format("/{}/rail/{}/fz", wheelset, side)};
  return {channel};
}

std::optional<Quantity> quantityFromJson(const json& q, const std::string& where, IssueList& issues) {
  if (!q.is_object()) {
    issues.add(where, fmt::format("expected an object {{\"name\": ..., \"channel\": ..., \"statistic\": ...}}, got {}",
                                  typeName(q)));
    return std::nullopt;
  }
  const size_t before = issues.issues().size();
  onlyKeys(q, where, {"name", "channel", "derived", "wheelset", "side", "statistic", "from", "to", "at"}, issues);
  Quantity quantity;
  const auto name = q.find("name");
  if (name == q.end() || !name->is_string() || name->get<std::string>().empty())
    issues.add(where + "/name", "required: a non-empty name (the column of the study table)");
  else if (name->get<std::string>().find_first_not_of(
               "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") != std::string::npos ||
           name->get<std::string>()[0] == '.')
    issues.add(where + "/name",
               fmt::format("{} is not a column name: letters, digits, '_', '-' and '.' (not first)", name->dump()));
  else
    quantity.name = name->get<std::string>();
  const auto channel = q.find("channel");
  const auto derived = q.find("derived");
  if (channel != q.end() && derived != q.end()) {
    issues.add(where, "give \"channel\" or \"derived\", not both");
  } else if (channel != q.end()) {
    if (!channel->is_string() || channel->get<std::string>().empty() || channel->get<std::string>()[0] != '/')
      issues.add(where + "/channel",
                 "expected a result channel path such as \"/wheelset1/y\" (railflex export --list)");
    else
      quantity.channel = channel->get<std::string>();
    if (q.contains("wheelset") || q.contains("side"))
      issues.add(where, "\"wheelset\" and \"side\" belong to a derived quantity (\"derived\": \"nadal_ratio\")");
  } else if (derived != q.end()) {
    if (!derived->is_string() || derived->get<std::string>() != "nadal_ratio")
      issues.add(where + "/derived",
                 fmt::format("expected \"nadal_ratio\" (Y/Q of one wheel), got {}", derived->dump()));
    else
      quantity.derived = "nadal_ratio";
    const auto wheelset = q.find("wheelset");
    if (wheelset == q.end() || !wheelset->is_string() || wheelset->get<std::string>().empty())
      issues.add(where + "/wheelset", "required: the name of the wheelset, e.g. \"wheelset1\"");
    else
      quantity.wheelset = wheelset->get<std::string>();
    const auto side = q.find("side");
    if (side == q.end() || !side->is_string() || (*side != "left" && *side != "right"))
      issues.add(where + "/side", "required: \"left\" or \"right\"");
    else
      quantity.side = side->get<std::string>();
  } else {
    issues.add(where, "expected \"channel\" (a result channel path) or \"derived\": \"nadal_ratio\"");
  }
  const auto statistic = q.find("statistic");
  if (statistic == q.end() || !statistic->is_string()) {
    issues.add(where + "/statistic", "required: one of max, min, abs_max, rms, mean, value");
  } else {
    const auto* it = std::find(std::begin(kStatisticNames), std::end(kStatisticNames), statistic->get<std::string>());
    if (it == std::end(kStatisticNames))
      issues.add(
          where + "/statistic",
          fmt::format("unknown statistic {} (expected one of max, min, abs_max, rms, mean, value)", statistic->dump()));
    else
      quantity.statistic = static_cast<Statistic>(it - std::begin(kStatisticNames));
  }
  quantity.from = numberAt(q, "from", where, issues);
  quantity.to = numberAt(q, "to", where, issues);
  const auto at = numberAt(q, "at", where, issues);
  if (quantity.statistic == Statistic::Value) {
    if (!at)
      issues.add(where + "/at", "the statistic \"value\" needs \"at\": the time [s]");
    else
      quantity.at = *at;
    if (quantity.from || quantity.to) issues.add(where, "the statistic \"value\" takes \"at\", not a window");
  } else if (q.contains("at")) {
    issues.add(where + "/at", "\"at\" belongs to the statistic \"value\"; a window is \"from\" and \"to\"");
  }
  if (quantity.from && *quantity.from < 0) issues.add(where + "/from", "expected a time >= 0");
  if (quantity.from && quantity.to && *quantity.to <= *quantity.from)
    issues.add(where + "/to", fmt::format("expected to > from ({})", *quantity.from));
  if (issues.issues().size() != before) return std::nullopt;
  return quantity;
}

json toJson(const Quantity& quantity) {
  json q = {{"name", quantity.name}, {"statistic", toString(quantity.statistic)}};
  if (quantity.derived.empty())
    q["channel"] = quantity.channel;
  else
    q.update({{"derived", quantity.derived}, {"wheelset", quantity.wheelset}, {"side", quantity.side}});
  if (quantity.from) q["from"] = *quantity.from;
  if (quantity.to) q["to"] = *quantity.to;
  if (quantity.statistic == Statistic::Value) q["at"] = quantity.at;
  return q;
}

Study loadStudy(const std::filesystem::path& file) {
  return studyFromJson(readJsonFile(file), file);
}

Study studyFromJson(const json& document, const std::filesystem::path& file) {
  IssueList issues(file.string());
  Study study;
  study.file = file;
  if (!document.is_object()) {
    issues.add("", fmt::format("expected a study object {{\"format\": \"{}\", ...}}, got {}", kStudyFormat,
                               typeName(document)));
    issues.throwIfAny();
  }
  onlyKeys(document, "", {"format", "version", "description", "scenario", "variables", "sampling", "quantities"},
           issues);
  if (document.value("format", json()) != kStudyFormat)
    issues.add("/format", fmt::format("expected \"{}\"{}", kStudyFormat,
                                      document.contains("format") ? ", got " + document["format"].dump() : ""));
  if (document.value("version", json()) != kStudyVersion)
    issues.add("/version", fmt::format("expected {} (the version this program reads){}", kStudyVersion,
                                       document.contains("version") ? ", got " + document["version"].dump() : ""));
  if (document.contains("description") && !document["description"].is_string())
    issues.add("/description", "expected a string");

  // The base scenario, relative to the study file.
  const auto scenario = document.find("scenario");
  json normalized_storage;
  const json* normalized = nullptr;
  if (scenario == document.end() || !scenario->is_string() || scenario->get<std::string>().empty()) {
    issues.add("/scenario", "required: the base scenario file, relative to the study file");
  } else {
    const std::filesystem::path path = file.parent_path() / scenario->get<std::string>();
    study.scenario_file = std::filesystem::absolute(path).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(study.scenario_file, ec)) {
      issues.add("/scenario", fmt::format("the scenario file {} does not exist", study.scenario_file.string()));
    } else {
      try {
        study.scenario = readJsonFile(study.scenario_file);
        if (!study.scenario.is_object() || study.scenario.value("format", json()) != model::kScenarioFormat)
          issues.add("/scenario", fmt::format("{} is not a scenario file (expected \"format\": \"{}\")",
                                              study.scenario_file.string(), model::kScenarioFormat));
        // The scenario's defaults, so that a variable may name a field the file leaves out.
        try {
          normalized_storage = model::toJson(model::scenarioFromJson(study.scenario, study.scenario_file.string()));
          normalized = &normalized_storage;
        } catch (const InputError&) {  // the base itself is invalid: its problems show per variant
        }
      } catch (const InputError& e) {
        for (const auto& issue : e.issues()) issues.add("/scenario", issue.toString());
      }
    }
  }

  // Sampling first: a range needs a count or step only in a grid.
  const auto sampling = document.find("sampling");
  if (sampling != document.end()) {
    if (!sampling->is_object()) {
      issues.add("/sampling", "expected an object {\"method\": \"grid\" | \"latin_hypercube\" | \"random\", ...}");
    } else {
      onlyKeys(*sampling, "/sampling", {"method", "count", "seed"}, issues);
      const auto method = sampling->find("method");
      if (method != sampling->end()) {
        const auto* it = method->is_string()
                             ? std::find(std::begin(kMethodNames), std::end(kMethodNames), method->get<std::string>())
                             : std::end(kMethodNames);
        if (it == std::end(kMethodNames))
          issues.add("/sampling/method",
                     fmt::format("expected \"grid\", \"latin_hypercube\" or \"random\", got {}", method->dump()));
        else
          study.sampling.method = static_cast<SamplingMethod>(it - std::begin(kMethodNames));
      }
      const auto count = sampling->find("count");
      const bool sampled = study.sampling.method != SamplingMethod::Grid;
      if (count != sampling->end()) {
        if (!sampled)
          issues.add("/sampling/count", "a grid has every combination; \"count\" is for sampled methods");
        else if (!count->is_number_integer() || count->get<long long>() < 1 || count->get<long long>() > 1000000)
          issues.add("/sampling/count", fmt::format("expected an integer from 1 to 1000000, got {}", count->dump()));
        else
          study.sampling.count = count->get<int>();
      } else if (sampled) {
        issues.add("/sampling/count", "required for a sampled study: the number of variants");
      }
      const auto seed = sampling->find("seed");
      if (seed != sampling->end()) {
        if (!sampled)
          issues.add("/sampling/seed", "a grid is not random; \"seed\" is for sampled methods");
        else if (!seed->is_number_unsigned() && !(seed->is_number_integer() && seed->get<long long>() >= 0))
          issues.add("/sampling/seed", fmt::format("expected an integer >= 0, got {}", seed->dump()));
        else
          study.sampling.seed = seed->get<std::uint64_t>();
      }
    }
  }

  const auto variables = document.find("variables");
  if (variables == document.end() || !variables->is_array() || variables->empty()) {
    issues.add("/variables", "required: a non-empty list of variables {\"pointer\": ..., \"values\": [...]}");
  } else {
    std::set<std::string> pointers;
    for (size_t i = 0; i < variables->size(); ++i) {
      const std::string where = fmt::format("/variables/{}", i);
      auto var = variableFromJson((*variables)[i], where, study.scenario, normalized, study.sampling, issues);
      if (!var) continue;
      if (!pointers.insert(var->pointer).second)
        issues.add(where + "/pointer", fmt::format("\"{}\" is already a variable", var->pointer));
      study.variables.push_back(std::move(*var));
    }
  }
  if (study.sampling.method == SamplingMethod::Grid && issues.empty()) {
    double size = 1;
    for (const auto& v : study.variables) size *= static_cast<double>(v.values.size());
    if (size > 1e6) issues.add("/variables", fmt::format("the grid has {:.0f} variants (at most 1000000)", size));
  }

  const auto quantities = document.find("quantities");
  if (quantities != document.end()) {
    if (!quantities->is_array()) {
      issues.add("/quantities", "expected a list of quantities {\"name\": ..., \"channel\": ..., \"statistic\": ...}");
    } else {
      std::set<std::string> names;
      for (const auto& v : study.variables) names.insert(v.pointer);
      for (size_t i = 0; i < quantities->size(); ++i) {
        const std::string where = fmt::format("/quantities/{}", i);
        auto q = quantityFromJson((*quantities)[i], where, issues);
        if (!q) continue;
        if (!names.insert(q->name).second)
          issues.add(where + "/name", fmt::format("\"{}\" is already a column of the table", q->name));
        study.quantities.push_back(std::move(*q));
      }
    }
  }
  issues.throwIfAny();
  return study;
}

std::vector<std::vector<json>> expandVariants(const Study& study) {
  std::vector<std::vector<json>> rows;
  const auto& vars = study.variables;
  if (study.sampling.method == SamplingMethod::Grid) {
    size_t total = 1;
    for (const auto& v : vars) total *= v.values.size();
    rows.reserve(total);
    for (size_t k = 0; k < total; ++k) {
      std::vector<json> row(vars.size());
      size_t rest = k;
      for (size_t d = vars.size(); d-- > 0;) {
        row[d] = vars[d].values[rest % vars[d].values.size()];
        rest /= vars[d].values.size();
      }
      rows.push_back(std::move(row));
    }
    return rows;
  }
  const int n = study.sampling.count;
  const int dims = static_cast<int>(vars.size());
  const auto unit = study.sampling.method == SamplingMethod::LatinHypercube
                        ? latinHypercube(n, dims, study.sampling.seed)
                        : randomSamples(n, dims, study.sampling.seed);
  for (const auto& u : unit) {
    std::vector<json> row(vars.size());
    for (size_t d = 0; d < vars.size(); ++d) {
      const auto& v = vars[d];
      if (v.is_range) {
        const double x = v.from + u[d] * (v.to - v.from);
        row[d] = v.integer ? json(std::llround(x)) : json(x);
      } else {  // a list: its entries as equal strata
        const auto i = std::min(v.values.size() - 1, static_cast<size_t>(u[d] * static_cast<double>(v.values.size())));
        row[d] = v.values[i];
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

json applyVariant(const json& scenario, const std::vector<Variable>& variables, const std::vector<json>& values) {
  json document = scenario;
  for (size_t i = 0; i < variables.size() && i < values.size(); ++i)
    document[json::json_pointer(variables[i].pointer)] = values[i];
  return document;
}

std::vector<Issue> validateVariants(const Study& study, const std::vector<std::vector<json>>& variants, size_t limit) {
  std::vector<Issue> issues;
  const std::string file = study.file.string();
  const std::string scenario_file = study.scenario_file.string();
  size_t bad = 0;
  std::optional<size_t> first_valid;
  for (size_t k = 0; k < variants.size(); ++k) {
    if (limit > 0 && bad >= limit) {
      issues.push_back({file, "", fmt::format("(stopped after {} variants with problems)", limit)});
      break;
    }
    const json document = applyVariant(study.scenario, study.variables, variants[k]);
    std::vector<Issue> found;
    try {
      found = engine::checkScenarioDocument(document, scenario_file);
    } catch (const InputError& e) {
      found = e.issues();
    }
    if (found.empty()) {
      if (!first_valid) first_valid = k;
      continue;
    }
    ++bad;
    std::string values;
    for (size_t d = 0; d < study.variables.size(); ++d)
      values += fmt::format("{}{} = {}", d ? ", " : "", study.variables[d].pointer, variants[k][d].dump());
    for (const auto& issue : found)
      issues.push_back(
          {file, fmt::format("variant {} ({}): {}", k, values, issue.location),
           issue.message +
               (issue.file.empty() || issue.file == scenario_file ? "" : fmt::format(" (in {})", issue.file))});
  }
  // The quantities' channels against the channels of a model of the study.
  if (first_valid && !study.quantities.empty()) {
    try {
      const json document = applyVariant(study.scenario, study.variables, variants[*first_valid]);
      const auto model = engine::Model::finalize(model::scenarioFromJson(document, scenario_file));
      std::set<std::string> paths;
      for (const auto& c : model->channels()) paths.insert(c.path);
      for (size_t i = 0; i < study.quantities.size(); ++i)
        for (const auto& path : study.quantities[i].channels())
          if (!paths.count(path))
            issues.push_back(
                {file,
                 fmt::format("/quantities/{}/{}", i, study.quantities[i].derived.empty() ? "channel" : "wheelset"),
                 fmt::format("the scenario's runs have no channel \"{}\" (variant {}'s model has {} "
                             "channels; railflex export RESULT.h5 --list shows them)",
                             path, *first_valid, paths.size())});
    } catch (const InputError& e) {
      for (const auto& issue : e.issues())
        issues.push_back({file, fmt::format("variant {}: {}", *first_valid, issue.location), issue.message});
    }
  }
  return issues;
}

}  // namespace railflex::study
