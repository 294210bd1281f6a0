// The massless rail at 20 m/s in the engine (issue 6 item 5, docs/track.md 9.3). The Newton failures seen
// with the bogie example at 20 m/s (10,800 in 20,100 CVODE steps) were not the massless rail's velocity
// solve nor the Jacobian: the example's axle boxes start with the relative spin -V/r of 5 m/s, so at 20 m/s
// they spin against the wheelsets, shake the bogie and the wheels lose contact every few tens of ms (the
// same normal force history with CVODE, IDA and Park, and on rigid and inertial track). Each contact loss
// and re-contact is a kink of the right-hand side; the massless rail makes it worst (unloaded it relaxes
// with c/k = 1 ms, the affine velocity solve switches to F = 0). With consistent initial box rates the run
// is smooth.
#include <cmath>

#include <gtest/gtest.h>

#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "test_support.h"

using namespace railflex;

// Reference: a smooth run has few Newton failures (measured: 0 in 439 steps over 0.3 s, 0.1 s wall; with the
// 5 m/s box rates: 11,679 failures in 20,636 steps over 0.1 s, 81 s wall). Tolerance: at most 1 % of the
// steps fail, and the wheels stay in contact (normal force > 0 at every 5 ms sample).
TEST(MasslessRailSpeed, BogieAt20MetresPerSecondRunsSmoothlyWithConsistentBoxSpin) {
  auto document = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / "bogie.json");
  const double speed = 20.0, radius = document["vehicle"]["wheelsets"][0]["radius"];
  document["simulation"]["speed"] = speed;
  document["simulation"]["end_time"] = 0.3;
  document["track"]["model"] = {{"type", "massless"}};
  for (auto& j : document["vehicle"]["joints"])
    if (j["name"].get<std::string>().rfind("bearing", 0) == 0) j["initial_velocity"][5] = -speed / radius;
  const auto model = engine::Model::finalize(model::scenarioFromJson(document, "bogie.json"));
  engine::State state = engine::initialState(*model);
  Monitor monitor;
  Eigen::VectorXd values(static_cast<Eigen::Index>(model->channels().size()));
  const int fn = engine::findChannel(model->channels(), "/wheelset1/contact/left/fn");
  ASSERT_GE(fn, 0);
  double smallest = 1e30;
  for (int i = 1; i <= 60; ++i) {
    engine::advance(*model, state, 0.005 * i, monitor);
    model->evaluateChannels(state.t, state.x, values);
    smallest = std::min(smallest, values[fn]);
  }
  std::printf("massless rail, bogie at 20 m/s: %ld steps, %ld Newton failures, smallest normal force %.0f N\n",
              state.stats.steps, state.stats.newton_failures, smallest);
  EXPECT_LE(state.stats.newton_failures, state.stats.steps / 100);
  EXPECT_GT(smallest, 0.0);
}
