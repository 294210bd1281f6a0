// The elastic track's per-step work allocates nothing once the run exists: the coupled contact solve in
// the vehicle's right-hand side and the track's prediction, flexibility and update (docs/track.md 9.5).
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "core/engine/model.h"
#include "core/engine/state.h"
#include "core/model/json_file.h"
#include "core/model/scenario.h"
#include "test_support.h"

using namespace railflex;

TEST(ElasticTrackAllocation, CoupledResidualAndTrackStepAllocateNothing) {
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  auto document = model::readJsonFile(railflex::testing::sourceDir() / "examples" / "elastic-track.json");
  document["track"]["model"]["elastic"]["deformation_output_rate"] = 0;  // samples copy q by design
  const auto model = engine::Model::finalize(model::scenarioFromJson(document, "elastic-track.json"));
  const auto& system = model->system();
  engine::State state = engine::initialState(*model);
  auto ws = system.makeWorkspace();
  auto& run = dynamic_cast<wheelrail::ElasticTrackRun&>(*state.track);
  const double h = system.updatePeriod();
  const Eigen::VectorXd x = state.x;
  Eigen::VectorXd xdot(x.size());
  system.periodicUpdate(0.0, x, run, ws);  // the initial forces, and the first step opened
  system.derivative(h, x, xdot, ws, &run);
  EXPECT_EQ(railflex::testing::countAllocations([&] {
              for (int i = 0; i < 10; ++i) system.derivative(h * (1 + 1e-3 * i), x, xdot, ws, &run);
            }),
            0);
  EXPECT_TRUE(xdot.allFinite());
  EXPECT_EQ(railflex::testing::countAllocations([&] {
              for (int i = 1; i <= 10; ++i) {
                system.derivative(i * h, x, xdot, ws, &run);
                system.periodicUpdate(i * h, x, run, ws);
              }
            }),
            0);
  EXPECT_EQ(run.stats().steps, 10);
}
