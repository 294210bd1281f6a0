// A run never hangs and never writes a NaN (issue 15 item 3): a collapsing step size stops it with a
// message naming the cause, and a NaN or infinity in the state or a channel stops it naming the entry.
#include <chrono>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "core/results/result_file.h"
#include "test_support.h"

using namespace railflex;

namespace {

std::shared_ptr<const engine::Model> example(const char* name, const std::function<void(nlohmann::json&)>& edit) {
  auto document = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / name);
  edit(document);
  return engine::Model::finalize(model::scenarioFromJson(document, name));
}

}  // namespace

// The typo of issue 15: an axle box spinning at 9.2e18 rad/s. Before the check the run took 1.38 million
// steps in 100 s without reaching 1 ms of its 0.05 s. (From the given state: the start in equilibrium sets
// every bearing to its steady rate, which would hide the typo.) A scenario file with it is refused up front now
// (plausible_input_test.cpp); the guard still stops a model built in code, so the typo goes into the
// validated scenario here.
TEST(RunGuard, ACollapsingStepSizeStopsTheRunWithItsCause) {
  auto document = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / "bogie.json");
  document["simulation"]["end_time"] = 0.05;
  document["simulation"]["initial_state"] = "given";
  auto scenario = model::scenarioFromJson(document, "bogie.json");
  scenario.joints[0].initial_velocity[5] = 9.2e18;
  const auto model = engine::Model::finalize(scenario);
  engine::RunObserver observer;
  const auto started = std::chrono::steady_clock::now();
  const auto out = engine::runModel(*model, railflex::testing::scratchDir() / "r.h5", observer);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(out.status, engine::RunStatus::Failed);
  EXPECT_NE(out.message.find("step size has collapsed"), std::string::npos) << out.message;
  EXPECT_LT(wall, 30.0);
  const results::ResultFile file(out.result_file);
  EXPECT_EQ(file.runInfo().status, "failed");
  EXPECT_GE(file.read("/time").size(), 1u);  // the samples before the failure are kept
}

TEST(RunGuard, ANonFiniteStateEntryOrChannelIsNamed) {
  const auto model = example("bogie.json", [](nlohmann::json&) {});
  const engine::State state = engine::initialState(*model);
  Eigen::VectorXd values(static_cast<Eigen::Index>(model->channels().size()));
  model->evaluateChannels(state.t, state.x, values);
  EXPECT_NO_THROW(model->checkFinite(0.1, state.x, values));
  const auto& tree = model->system().tree();
  const int z_rate = tree.coordinateCount() + tree.coordinateIndex(0, mbs::kTz);
  Eigen::VectorXd x = state.x;
  x[z_rate] = std::numeric_limits<double>::quiet_NaN();
  try {
    model->checkFinite(0.1, x, values);
    ADD_FAILURE() << "a NaN passed";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("wheelset1 tz rate"), std::string::npos) << e.what();
    EXPECT_EQ(e.time(), 0.1);
  }
  Eigen::VectorXd bad = values;
  bad[3] = std::numeric_limits<double>::infinity();
  try {
    model->checkFinite(0.2, state.x, bad);
    ADD_FAILURE() << "an infinity passed";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find(model->channels()[3].path), std::string::npos) << e.what();
  }
  // Every state entry has a name.
  for (int i = 0; i < model->system().stateSize(); ++i)
    EXPECT_EQ(model->stateEntryName(i).rfind("state entry", 0), std::string::npos) << i;
}
