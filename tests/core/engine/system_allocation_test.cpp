// The multibody residual (core/mbs/system.cpp) allocates nothing once its workspace exists: the
// per-step work of a vehicle (bodies, joints, force elements, contacts) is allocation-free.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "core/engine/model.h"
#include "test_support.h"

using namespace railflex;

TEST(SystemAllocation, ResidualOfTheBogieAllocatesNothing) {
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  const auto model = engine::Model::load(railflex::testing::sourceDir() / "examples" / "bogie.json");
  const auto& system = model->system();
  auto ws = system.makeWorkspace();
  const Eigen::VectorXd x = system.initialState();
  Eigen::VectorXd xdot(x.size());
  system.derivative(0.0, x, xdot, ws);
  EXPECT_EQ(railflex::testing::countAllocations([&] {
              for (int i = 0; i < 10; ++i) system.derivative(0.01 * i, x, xdot, ws);
            }),
            0);
  EXPECT_TRUE(xdot.allFinite());
}

// The same on the route with cant and irregularities and with each lumped track model: the projection,
// the rail placement, the massless rail's velocity solve and the inertial rail's equations allocate nothing.
TEST(SystemAllocation, ResidualOnACurvedIrregularTrackAllocatesNothing) {
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  for (const char* type : {"rigid", "massless", "inertial"}) {
    auto scenario = model::loadScenario(railflex::testing::sourceDir() / "examples" / "curve-bogie-irregular.json");
    scenario.track.model = type;
    const auto model = engine::Model::finalize(scenario);
    const auto& system = model->system();
    const int rail_states = system.stateSize() - system.trackStateOffset();
    EXPECT_EQ(rail_states, std::string(type) == "rigid" ? 0 : std::string(type) == "massless" ? 8 : 12) << type;
    auto ws = system.makeWorkspace();
    const Eigen::VectorXd x = system.initialState();
    Eigen::VectorXd xdot(x.size());
    system.derivative(0.0, x, xdot, ws);
    EXPECT_EQ(railflex::testing::countAllocations([&] {
                for (int i = 0; i < 10; ++i) system.derivative(0.01 * i, x, xdot, ws);
              }),
              0)
        << type;
    EXPECT_TRUE(xdot.allFinite()) << type;
  }
}
