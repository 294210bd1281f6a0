// The workspace of the wheel-rail layer: its hot paths allocate nothing (counted by interposing malloc,
// tests/allocation_counter.h, which one file of an executable may include) and its caches leave only the
// last bits of an evaluation.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "core/wheelrail/elastic_wheelset_fixture.h"
#include "test_support.h"

using namespace railflex;

namespace {

// Ten residual evaluations after a first (warm) one allocate nothing, and give finite rates.
void expectResidualAllocatesNothing(const wheelrail::RailVehicleSystem& system, const std::string& what) {
  auto ws = system.makeWorkspace();
  const Eigen::VectorXd x = system.initialState();
  Eigen::VectorXd xdot(x.size());
  system.derivative(0.0, x, xdot, ws);
  EXPECT_EQ(railflex::testing::countAllocations([&] {
              for (int i = 0; i < 10; ++i) system.derivative(0.01 * i, x, xdot, ws);
            }),
            0)
      << what;
  EXPECT_TRUE(xdot.allFinite()) << what;
}

}  // namespace

// The residual of a rail vehicle (core/wheelrail/rail_vehicle_system.cpp over core/mbs/multibody_system.cpp)
// allocates nothing once its workspace exists: the per-step work of a vehicle (bodies, joints, force
// elements, contacts) is allocation-free.
TEST(SystemAllocation, ResidualOfTheBogieAllocatesNothing) {
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  const auto model = engine::Model::load(railflex::testing::sourceDir() / "examples" / "bogie.json");
  const auto& system = model->system();
  expectResidualAllocatesNothing(system, "bogie");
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
    expectResidualAllocatesNothing(system, type);
  }
}

// The residual evaluation of a vehicle with an elastic wheelset allocates nothing (issue 5 item 8):
// examples/elastic-wheelset.json (the bogie, front wheelset elastic with 18 modes), RailVehicleSystem::derivative
// counted at the initial state and after 0.05 s of running (contacts, modal deflections, axle boxes on
// the journal interfaces, force elements). Counting interposes malloc (tests/allocation_counter.h).
TEST(ElasticSystemAllocation, DerivativeOfTheElasticBogieAllocatesNothing) {
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "allocation counting unavailable under sanitizers";
  const auto dir = railflex::testing::scratchDir();
  const auto model = engine::Model::load(railflex::testing::sourceDir() / "examples" / "elastic-wheelset.json");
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

// The elastic track's per-step work allocates nothing once the run exists: the coupled contact solve in
// the vehicle's right-hand side and the track's prediction, flexibility and update (docs/track.md 9.5).
TEST(ElasticTrackAllocation, CoupledResidualAndTrackStepAllocateNothing) {
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  auto document = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / "elastic-track.json");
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

// The caches of the workspace (the projection's first guess, the elastic track's last forces) leave only
// the last bits: an evaluation after another state equals a fresh workspace's to 1e-12 of the state rate,
// and exactly once the caches are cleared (as the channel evaluation does).
TEST(WorkspaceCaches, AnEvaluationDoesNotDependOnTheOneBeforeIt) {
  for (const char* example : {"curve-bogie-irregular.json", "elastic-track.json"}) {
    const auto model = engine::Model::load(railflex::testing::sourceDir() / "examples" / example);
    const auto& system = model->system();
    engine::State state = engine::initialState(*model);
    Monitor monitor;
    engine::advance(*model, state, 0.02, monitor);  // a state away from the start (elastic track: a step open)
    const Eigen::VectorXd x = state.x, x0 = system.initialState();
    auto fresh = system.makeWorkspace(), used = system.makeWorkspace();
    Eigen::VectorXd xdot_fresh(x.size()), xdot_used(x.size());
    system.derivative(state.t, x, xdot_fresh, fresh, state.track.get());
    system.derivative(0.0, x0, xdot_used, used, state.track.get());  // another state first
    system.derivative(state.t, x, xdot_used, used, state.track.get());
    EXPECT_LE((xdot_used - xdot_fresh).lpNorm<Eigen::Infinity>(), 1e-12 * xdot_fresh.lpNorm<Eigen::Infinity>())
        << example;
    used.clearCaches();
    system.derivative(state.t, x, xdot_used, used, state.track.get());
    EXPECT_EQ(xdot_used, xdot_fresh) << example;
  }
}
