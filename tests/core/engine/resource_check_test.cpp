// Resource limits (issue 15 item 5): a scenario that needs more memory than the machine has, or a result
// file larger than its disk, is refused before the run with the estimate.
#include "core/engine/resource_check.h"

#include <gtest/gtest.h>

#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/scenario.h"
#include "test_support.h"

using namespace railflex;

namespace {
nlohmann::json example(const char* name) {
  return readJsonFile(railflex::testing::sourceDir() / "examples" / name);
}
std::string examplePath(const char* name) {
  return (railflex::testing::sourceDir() / "examples" / name).string();
}
}  // namespace

TEST(ResourceCheck, MemAvailableIsRead) {
  const auto available = engine::availableMemory();
  EXPECT_GT(available, 64u << 20);                // this machine has some
  EXPECT_LT(available, std::uintmax_t(1) << 50);  // and not a petabyte
}

// A huge elastic track section: 100,000 sleepers of 1 mm rail elements (6e8 DOFs, about 1 TiB) is refused by
// validate before the track is built, at the field, with the estimate and what is available.
TEST(ResourceCheck, AHugeElasticTrackSectionIsRefusedUpFront) {
  auto document = example("elastic-track.json");
  document["track"]["model"]["elastic"]["sleepers"] = 100000;
  document["track"]["model"]["elastic"]["element_length"] = 0.001;
  const auto issues = engine::checkScenarioDocument(document, examplePath("elastic-track.json"));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].location, "/track/model/elastic/sleepers");
  EXPECT_NE(issues[0].message.find("the run would need about 1145.2 GiB"), std::string::npos) << issues[0].message;
  EXPECT_NE(issues[0].message.find("600294010 DOFs"), std::string::npos) << issues[0].message;
  EXPECT_NE(issues[0].message.find("this machine has available"), std::string::npos) << issues[0].message;

  // The example itself fits, and the estimate follows the measured 1.4 KiB per DOF above the base.
  const auto scenario = model::scenarioFromJson(example("elastic-track.json"), examplePath("elastic-track.json"));
  IssueList none;
  engine::checkRunMemory(scenario, engine::availableMemory(), none);
  EXPECT_TRUE(none.empty());
  IssueList tight;
  engine::checkRunMemory(scenario, 100u << 20, tight);  // 100 MiB
  EXPECT_FALSE(tight.empty());
}

// An absurd output rate: a million samples per second for a day of simulated running would write petabytes.
TEST(ResourceCheck, AnAbsurdOutputRateIsRefusedBeforeTheFileIsCreated) {
  auto document = example("bogie.json");
  document["simulation"]["output_rate"] = 1e6;
  document["simulation"]["end_time"] = 1e5;
  const auto model = engine::Model::finalize(model::scenarioFromJson(document, examplePath("bogie.json")));
  const auto file = railflex::testing::scratchDir() / "results.h5";
  engine::RunObserver observer;
  try {
    engine::runModel(*model, file, observer);
    ADD_FAILURE() << "the run started";
  } catch (const SystemError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(file.string() + ": the result file would take about", 0), 0u) << message;
    EXPECT_NE(message.find("1e+11 samples"), std::string::npos) << message;
    EXPECT_NE(message.find("lower simulation.output_rate"), std::string::npos) << message;
  }
  EXPECT_FALSE(std::filesystem::exists(file));
}

// The file estimate is close to what a run writes (whole chunks of 1024 samples).
TEST(ResourceCheck, TheFileEstimateMatchesARealRun) {
  auto document = example("bogie.json");
  document["simulation"]["end_time"] = 1.0;
  const auto model = engine::Model::finalize(model::scenarioFromJson(document, examplePath("bogie.json")));
  const auto file = railflex::testing::scratchDir() / "results.h5";
  engine::RunObserver observer;
  ASSERT_EQ(engine::runModel(*model, file, observer).status, engine::RunStatus::Completed);
  const double actual = static_cast<double>(std::filesystem::file_size(file));
  const double estimate = static_cast<double>(engine::estimatedResultFileBytes(*model));
  EXPECT_GT(estimate, actual);
  EXPECT_LT(estimate, 1.5 * actual) << estimate << " against " << actual;
}
