// Every example in examples/ gives the same channels as the reference files in tests/data/regression/,
// written by the engine before the wheel-rail layer was split out of the multibody core (issue 11). The
// runs are cut short (end time per example below) so the suite stays fast; every channel of every sample
// is compared. Tolerance: 1e-9 of the channel's largest magnitude over the run (bit-identical in practice;
// the slack covers a warm start whose last bits may differ).
//
// Regenerate the references (only when a change of results is intended, and say why in the commit):
//   RAILFLEX_WRITE_REGRESSION_REFERENCE=1 build/bin/test_core_wheelrail_unit --gtest_filter='ExamplesRegression*'
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "test_support.h"

namespace railflex::testing {
namespace {

struct Example {
  const char* name;  // file stem in examples/
  double end_time;   // [s], the run is cut here
};

constexpr Example kExamples[] = {
    {"wheelset-klingel", 0.5},     {"wheelset-s1002", 0.3},        {"bogie", 0.3},
    {"curve-bogie", 0.3},          {"curve-bogie-irregular", 0.3}, {"two-bogie-car", 0.2},
    {"elastic-track", 0.03},       {"elastic-wheelset", 0.05},     {"elastic-wheelset-curve", 0.03},
    {"approaches-lagrange", 0.02}, {"approaches-euler", 0.02},
};

// gtest prints a parameter by this (the ctest names stay readable).
void PrintTo(const Example& example, std::ostream* os) {
  *os << example.name;
}

class SampleCollector : public engine::RunObserver {
 public:
  void onSample(double t, std::span<const double> values) override {
    std::vector<double> row{t};
    row.insert(row.end(), values.begin(), values.end());
    rows.push_back(std::move(row));
  }
  std::vector<std::vector<double>> rows;
};

std::filesystem::path referenceFile(const std::string& name) {
  return sourceDir() / "tests" / "data" / "regression" / (name + ".csv");
}

void writeReference(const std::filesystem::path& file, const std::vector<engine::Channel>& channels,
                    const std::vector<std::vector<double>>& rows) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  out << "t";
  for (const auto& c : channels) out << "," << c.path;
  out << "\n";
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << fmt::format("{:.17g}", row[i]);
    out << "\n";
  }
}

struct Reference {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Reference readReference(const std::filesystem::path& file) {
  Reference r;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return r;
  std::stringstream head(line);
  for (std::string cell; std::getline(head, cell, ',');) r.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::vector<double> row;
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    r.rows.push_back(std::move(row));
  }
  return r;
}

class ExamplesRegression : public ::testing::TestWithParam<Example> {};

TEST_P(ExamplesRegression, ChannelsEqualTheReference) {
  const Example example = GetParam();
  nlohmann::json scenario = railflex::readJsonFile(sourceDir() / "examples" / (std::string(example.name) + ".json"));
  scenario["simulation"]["end_time"] = example.end_time;
  // (An elastic wheelset's geometry is reduced on demand into the test cache: the same reduction as the
  // fixture's coarse model.)
  for (auto& w : scenario["vehicle"]["wheelsets"])
    if (w.contains("elastic") && w["elastic"].contains("geometry"))
      w["elastic"]["geometry"] = (sourceDir() / "examples" / w["elastic"]["geometry"].get<std::string>()).string();
  const auto dir = scratchDir();
  const auto file = dir / (std::string(example.name) + ".json");
  std::ofstream(file) << scenario.dump(2);

  const auto model = engine::Model::load(file);
  SampleCollector samples;
  const auto outcome = engine::runModel(*model, dir / "result.h5", samples);
  ASSERT_EQ(outcome.status, engine::RunStatus::Completed) << outcome.message;

  const auto reference_file = referenceFile(example.name);
  if (std::getenv("RAILFLEX_WRITE_REGRESSION_REFERENCE")) {
    writeReference(reference_file, model->channels(), samples.rows);
    GTEST_SKIP() << "reference written: " << reference_file;
  }
  const Reference ref = readReference(reference_file);
  ASSERT_FALSE(ref.header.empty()) << "missing reference " << reference_file << " (see the comment at the top)";
  ASSERT_EQ(ref.header.size(), model->channels().size() + 1);
  for (size_t c = 0; c < model->channels().size(); ++c)
    ASSERT_EQ(ref.header[c + 1], model->channels()[c].path) << "channel " << c;
  ASSERT_EQ(ref.rows.size(), samples.rows.size());
  std::vector<double> scale(ref.header.size(), 0.0);
  for (const auto& row : ref.rows)
    for (size_t c = 0; c < row.size(); ++c) scale[c] = std::max(scale[c], std::abs(row[c]));
  int reported = 0;
  long values = 0, identical = 0;
  for (size_t i = 0; i < ref.rows.size(); ++i) {
    ASSERT_EQ(ref.rows[i].size(), samples.rows[i].size());
    for (size_t c = 0; c < ref.rows[i].size(); ++c) {
      ++values;
      identical += samples.rows[i][c] == ref.rows[i][c] ? 1 : 0;
      const double tolerance = 1e-9 * scale[c] + 1e-300;
      if (std::abs(samples.rows[i][c] - ref.rows[i][c]) > tolerance && reported++ < 20)
        ADD_FAILURE() << ref.header[c] << " at t = " << ref.rows[i][0] << ": " << samples.rows[i][c]
                      << " vs the reference " << ref.rows[i][c] << " (tolerance " << tolerance << ")";
    }
  }
  std::cout << example.name << ": " << identical << " of " << values << " values identical bit for bit\n";
}

INSTANTIATE_TEST_SUITE_P(Examples, ExamplesRegression, ::testing::ValuesIn(kExamples),
                         [](const ::testing::TestParamInfo<Example>& example) {
                           std::string name = example.param.name;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace railflex::testing
