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
  auto& ws = *state.workspace;
  auto& run = *ws.elastic_run;
  const double h = run.step();
  const Eigen::VectorXd x = state.x;
  Eigen::VectorXd xdot(x.size()), forces;
  std::vector<double> s_contact;
  system.derivative(0.0, x, xdot, ws);
  system.elasticContactForces(ws, forces);
  run.setInitialForces(forces);
  system.elasticContactPositions(ws, h, s_contact);
  run.beginStep(0.0, s_contact);
  system.derivative(h, x, xdot, ws);
  EXPECT_EQ(railflex::testing::countAllocations([&] {
              for (int i = 0; i < 10; ++i) system.derivative(h * (1 + 1e-3 * i), x, xdot, ws);
            }),
            0);
  EXPECT_TRUE(xdot.allFinite());
  EXPECT_EQ(railflex::testing::countAllocations([&] {
              for (int i = 1; i <= 10; ++i) {
                system.derivative(i * h, x, xdot, ws);
                system.elasticContactForces(ws, forces);
                run.finishStep(forces);
                system.elasticContactPositions(ws, h, s_contact);
                run.beginStep(i * h, s_contact);
              }
            }),
            0);
  EXPECT_EQ(run.stats().steps, 10);
}
