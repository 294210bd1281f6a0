#pragma once
// Parameter studies (docs/study.md): a base scenario, variables addressed by JSON pointers into it, how
// the variants are sampled from them, and the named quantities each run is reduced to. The study file is
// strict and versioned like a scenario file: every problem at once, each naming the file, the JSON pointer
// of the field and what was expected.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/error.h"

namespace railflex::study {

inline constexpr const char* kStudyFormat = "railflex-study";
inline constexpr int kStudyVersion = 1;

// One variable: the field of the scenario at `pointer` takes each of `values` (a list), or values of
// [from, to] (a range: `count` points or a `step` for the grid, continuous for sampled studies).
struct Variable {
  std::string pointer;
  std::vector<nlohmann::json> values;  // a list (may hold strings or booleans), or the grid points of a range
  bool is_range = false;
  double from = 0, to = 0;
  bool integer = false;  // the field takes integers: sampled values are rounded
};

enum class SamplingMethod { Grid, LatinHypercube, Random };
const char* toString(SamplingMethod method);

struct Sampling {
  SamplingMethod method = SamplingMethod::Grid;
  int count = 0;           // sampled methods: the number of variants
  std::uint64_t seed = 1;  // sampled methods
};

enum class Statistic { Max, Min, AbsMax, Rms, Mean, Value };
const char* toString(Statistic statistic);

// A number per run: a statistic of a result channel (or of a derived signal) over an optional time window,
// or its value at a time.
struct Quantity {
  std::string name;
  std::string channel;   // a result channel path ("/wheelset1/y"); empty for a derived signal
  std::string derived;   // "nadal_ratio": Y/Q of one wheel from the rail force channels
  std::string wheelset;  // derived: the wheelset's name
  std::string side;      // derived: left | right
  Statistic statistic = Statistic::Max;
  std::optional<double> from, to;  // window [s]; absent: open
  double at = 0;                   // Statistic::Value: the time [s]

  // The result channels the quantity reads.
  std::vector<std::string> channels() const;
};

struct Study {
  std::filesystem::path file;           // the study file as given
  std::filesystem::path scenario_file;  // the base scenario, absolute
  nlohmann::json scenario;              // its document as read (before any variant is applied)
  std::vector<Variable> variables;
  Sampling sampling;
  std::vector<Quantity> quantities;
};

// Reads and checks a study file and its base scenario's JSON (not yet the variants); throws InputError listing
// every problem, each with the study file and the pointer of the field.
Study loadStudy(const std::filesystem::path& file);
// The same from a document (`file` names it and anchors the scenario's relative path).
Study studyFromJson(const nlohmann::json& document, const std::filesystem::path& file);
// Parses one quantity object (also used to read a study folder's plan); problems go to `issues` below `where`.
std::optional<Quantity> quantityFromJson(const nlohmann::json& object, const std::string& where, IssueList& issues);
nlohmann::json toJson(const Quantity& quantity);

// The variants: one value per variable each, in the order of the variables. Grid: every combination, the
// first variable changing slowest; sampled methods: sampling.count rows (core/study/sampling.h).
std::vector<std::vector<nlohmann::json>> expandVariants(const Study& study);

// The base scenario with one variant's values written at the variables' pointers.
nlohmann::json applyVariant(const nlohmann::json& scenario, const std::vector<Variable>& variables,
                            const std::vector<nlohmann::json>& values);

// Every problem of every variant, checked as `railflex validate` checks a scenario (engine::checkScenarioDocument,
// against the base scenario's file so its relative paths hold), and of every quantity's channel against the
// channels of the model of the first valid variant. Each issue names the study file and its location says the
// variant and the pointer ("variant 2: /simulation/speed"). `limit` > 0 stops after that many variants with
// problems.
std::vector<Issue> validateVariants(const Study& study, const std::vector<std::vector<nlohmann::json>>& variants,
                                    size_t limit = 0);

}  // namespace railflex::study
