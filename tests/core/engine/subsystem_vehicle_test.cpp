// A vehicle written with subsystems (docs/subsystems.md) is the same model as the same vehicle written
// out by hand: examples/two-bogie-car.json against its own expansion saved as a plain file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/subsystems.h"

namespace railflex {
namespace {

const std::filesystem::path kExample = RAILFLEX_SOURCE_DIR "/examples/two-bogie-car.json";

TEST(SubsystemVehicle, RunsExactlyAsTheVehicleWrittenOut) {
  const auto document = railflex::readJsonFile(kExample);
  ASSERT_TRUE(model::hasSubsystems(document));
  IssueList issues;
  const auto flat = model::expandSubsystems(document, issues);
  ASSERT_TRUE(issues.empty());
  ASSERT_FALSE(model::hasSubsystems(flat));
  const auto flat_file = std::filesystem::path(RAILFLEX_BINARY_DIR) / "two-bogie-car-flat.json";
  std::ofstream(flat_file) << flat.dump(2);

  const auto with = engine::Model::load(kExample);
  const auto without = engine::Model::load(flat_file);
  ASSERT_EQ(with->channels().size(), without->channels().size());
  EXPECT_GE(engine::findChannel(with->channels(), "/front_frame/z"), 0);
  EXPECT_GE(engine::findChannel(with->channels(), "/rear_wheelset2/y"), 0);

  engine::State a = engine::initialState(*with), b = engine::initialState(*without);
  Monitor monitor;
  engine::advance(*with, a, 0.3, monitor);
  engine::advance(*without, b, 0.3, monitor);
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_EQ(a.x, b.x) << "the same model must integrate bit for bit the same";
  // The car body rides on its secondary springs (it starts within 1 cm of its equilibrium).
  Eigen::VectorXd values(static_cast<Eigen::Index>(with->channels().size()));
  with->evaluateChannels(a.t, a.x, values);
  EXPECT_NEAR(values[engine::findChannel(with->channels(), "/carbody/z")], 1.8, 0.02);
}

TEST(SubsystemVehicle, InstanceMistakesAreReportedWithTheirPointersInTheFile) {
  auto document = railflex::readJsonFile(kExample);
  document["vehicle"]["instances"][1]["subsystem"] = "bogey";
  const auto issues = engine::checkScenarioDocument(document, "car.json");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues.front().location, "/vehicle/instances/1/subsystem");
}

}  // namespace
}  // namespace railflex
