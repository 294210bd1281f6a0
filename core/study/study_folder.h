#pragma once
// A study's output folder (docs/study.md):
//   DIR/plan.json               the study as planned: base scenario (its path and document), variables, quantities
//   DIR/variants.json           the variants' values, one row per variant
//   DIR/runs/NNNN/scenario.json the variant's scenario (relative paths resolve against the base scenario's folder)
//   DIR/runs/NNNN/results.h5    its result file (railflex's own, /run/status says whether it completed)
//   DIR/runs/NNNN/log.txt       what its run printed
//   DIR/study.h5, DIR/study.csv the table of `railflex study collect`
// The same layout serves the local pool (`study run`) and a cluster's job array (`study task DIR INDEX`).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/study/study.h"

namespace railflex::study {

inline constexpr const char* kPlanFormat = "railflex-study-plan";

struct Plan {
  std::filesystem::path study_file;
  std::filesystem::path scenario_file;  // absolute: the variants' relative paths resolve against its folder
  nlohmann::json scenario;              // the base document
  std::vector<std::string> pointers;    // the variables
  std::vector<Quantity> quantities;
  std::vector<std::vector<nlohmann::json>> variants;  // empty when read with `with_variants` false
  size_t variant_count = 0;
};

Plan makePlan(const Study& study, std::vector<std::vector<nlohmann::json>> variants);

std::filesystem::path runFolder(const std::filesystem::path& dir, size_t index);
std::filesystem::path runResultFile(const std::filesystem::path& dir, size_t index);

// Writes plan.json, variants.json and every run's scenario.json (atomically). A folder that holds another
// study's plan (other base scenario, variables or variants) is refused with InputError naming it: its finished
// runs would not belong to this study. The quantities may change between calls (collect recomputes them).
void writePlan(const std::filesystem::path& dir, const Plan& plan);
// Reads DIR/plan.json (and variants.json); throws InputError naming the file when DIR is not a study folder.
Plan readPlan(const std::filesystem::path& dir, bool with_variants = true);

// "missing" (no result file), the result file's /run/status (running | completed | cancelled | failed) or
// "unreadable"; `message` gets the file's message (or why it could not be read).
std::string runStatus(const std::filesystem::path& dir, size_t index, std::string* message = nullptr);

struct TableRow {
  size_t index = 0;
  std::string status;
  std::string message;
  std::vector<nlohmann::json> values;  // of the variables
  std::vector<double> quantities;      // NaN for a run that did not complete or a quantity it could not give
};

struct Table {
  std::vector<std::string> pointers;
  std::vector<std::string> quantity_names;
  std::vector<TableRow> rows;
  size_t completed = 0, failed = 0, missing = 0;  // failed: every status but completed and missing
};

// The table of a study folder: each run's status and the quantities from its result file.
Table collectTable(const std::filesystem::path& dir);
// Counts only (no quantities).
Table statusTable(const std::filesystem::path& dir);

// CSV: index, status, one column per variable (its pointer), one per quantity (its name), message.
void writeTableCsv(const Table& table, const std::filesystem::path& csv);
// HDF5 (docs/study.md): /index, /status, /message, /variables/<k> (attribute pointer), /quantities/<name>.
void writeTableHdf5(const Table& table, const std::filesystem::path& file);

}  // namespace railflex::study
