// The residual evaluation of a vehicle with an elastic wheelset allocates nothing (issue 5 item 8):
// examples/elastic-wheelset.json (the bogie, front wheelset elastic with 18 modes), System::derivative
// counted at the initial state and after 0.05 s of running (contacts, modal deflections, axle boxes on
// the journal interfaces, force elements). Counting interposes malloc (tests/allocation_counter.h).
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "core/base/monitor.h"
#include "core/engine/elastic_wheelset_fixture.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"

using namespace railflex;

TEST(ElasticSystemAllocation, DerivativeOfTheElasticBogieAllocatesNothing) {
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "allocation counting unavailable under sanitizers";
  const auto dir = railflex::testing::scratchDir();
  std::filesystem::copy_file(railflex::testing::coarseWheelsetModal(), dir / "elastic-wheelset.rfmodal");
  std::filesystem::copy_file(railflex::testing::sourceDir() / "examples" / "elastic-wheelset.json",
                             dir / "example.json");
  const auto model = engine::Model::load(dir / "example.json");
  const auto& system = model->system();
  ASSERT_EQ(system.tree().elasticBodies().size(), 1u);
  auto ws = system.makeWorkspace();
  engine::State state = engine::initialState(*model);
  Eigen::VectorXd xdot(state.x.size());
  for (double t : {0.0, 0.05}) {
    if (t > 0) {
      Monitor monitor;
      engine::advance(*model, state, t, monitor);
    }
    system.derivative(state.t, state.x, xdot, ws);  // the first call may size what it needs
    const long n = railflex::testing::countAllocations([&] { system.derivative(state.t, state.x, xdot, ws); });
    EXPECT_EQ(n, 0) << "at t = " << t;
    EXPECT_TRUE(xdot.allFinite());
  }
}
