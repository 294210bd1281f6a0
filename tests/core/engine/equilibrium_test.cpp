// Unit tests of the start in equilibrium (core/engine/equilibrium.*, equilibrium_problem.*): the scenario
// field, what is held, the steady rates, every track model, the fallback, cancel and the result file.
#include <cmath>
#include <fstream>
#include <span>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/base/json_file.h"
#include "core/engine/equilibrium.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/engine/single_wheelset_scenario.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "core/results/result_file.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;

namespace {

std::shared_ptr<const engine::Model> load(const json& doc, const std::string& name = "case.json") {
  const auto file = railflex::testing::scratchDir() / name;
  std::ofstream(file) << doc.dump(2);
  return engine::Model::load(file);
}

json example(const std::string& name) {
  return railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / (name + ".json"));
}

json singleWheelset(const json& track = {{"length", 100}}) {
  json doc = railflex::testing::singleWheelsetScenario(track, 20.0, 0.02);
  doc["vehicle"]["wheelsets"][0]["position"] = 10.0;
  return doc;
}

double channel(const engine::Model& model, const engine::State& state, const std::string& path) {
  Eigen::VectorXd values(static_cast<Eigen::Index>(model.channels().size()));
  model.evaluateChannels(state.t, state.x, values, state.track.get());
  const int i = engine::findChannel(model.channels(), path);
  EXPECT_GE(i, 0) << path;
  return i >= 0 ? values[i] : NAN;
}

class Stopper final : public engine::RunObserver {
 public:
  bool stopRequested() const override { return true; }
};

class ProgressLog final : public engine::RunObserver {
 public:
  void onProgress(const Progress& p) override {
    if (p.phase == RunPhase::Equilibrium) ++equilibrium, last_residual = p.equilibrium_residual;
  }
  int equilibrium = 0;
  double last_residual = -1;
};

}  // namespace

TEST(Equilibrium, IsTheDefaultAndRoundTrips) {
  const auto scenario = model::scenarioFromJson(singleWheelset());
  EXPECT_EQ(scenario.simulation.initial_state, "equilibrium");
  EXPECT_EQ(model::toJson(scenario)["simulation"]["initial_state"], "equilibrium");
  json given = singleWheelset();
  given["simulation"]["initial_state"] = "given";
  EXPECT_EQ(model::scenarioFromJson(given).simulation.initial_state, "given");
  json bad = singleWheelset();
  bad["simulation"]["initial_state"] = "settled";
  EXPECT_THROW(model::scenarioFromJson(bad), InputError);
}

TEST(Equilibrium, GivenStartsFromTheScenarioState) {
  json doc = example("bogie");
  doc["simulation"]["initial_state"] = "given";
  const auto model = load(doc);
  const auto state = engine::initialState(*model);
  EXPECT_EQ(state.x, model->system().initialState());
}

// The curve bogie: its front wheelset's 2 mm (a deliberate perturbation) is held, the along-track positions
// of the towed frame and the spin angles stay, the axle boxes turn at minus the spin (the example's bearing
// rates were for 5 m/s), the rest settles.
TEST(Equilibrium, HoldsThePerturbationTheSpinAnglesAndTheTowedBody) {
  json doc = example("curve-bogie");
  for (auto& j : doc["vehicle"]["joints"]) j["initial_velocity"][5] = -10.869565;  // 5 m/s at 20 m/s
  const auto model = load(doc);
  const auto given = engine::givenState(*model);
  engine::EquilibriumReport report;
  Monitor none;
  const auto state = engine::initialState(*model, none, &report);
  ASSERT_TRUE(report.solved);
  EXPECT_NEAR(channel(*model, state, "/wheelset1/y"), 0.002, 1e-12);
  EXPECT_NEAR(channel(*model, state, "/wheelset1/yaw"), 0.0, 1e-12);
  EXPECT_NE(channel(*model, state, "/wheelset2/y"), channel(*model, given, "/wheelset2/y"));
  EXPECT_NEAR(channel(*model, state, "/frame/x"), channel(*model, given, "/frame/x"), 1e-12);
  const auto& tree = model->system().tree();
  const int n = tree.coordinateCount();
  for (const auto& w : model->system().wheelsets()) {
    const int pitch = tree.coordinateIndex(w.body, mbs::kRy);
    EXPECT_EQ(state.x[pitch], given.x[pitch]);
    for (const auto& j : tree.joints()) {
      if (j.parent == w.body) {
        EXPECT_DOUBLE_EQ(state.x[n + tree.coordinateIndex(j.child, mbs::kRy)], -state.x[n + pitch]);
      }
    }
  }
  auto held = [&](const std::string& what) {
    return std::any_of(report.held.begin(), report.held.end(),
                       [&](const std::string& h) { return h.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(held("wheelset1 lateral position"));
  EXPECT_TRUE(held("wheelset1 rz"));
  EXPECT_TRUE(held("frame along-track position"));
  EXPECT_TRUE(held("wheelset2 ry: spin angle"));
  EXPECT_FALSE(held("wheelset2 lateral position"));
  std::printf("%s\n", report.summary().c_str());
}

// A stuck friction damper carries any load up to mu N: its bristle is held (with no load, as given), the
// equilibrium the frictionless one. Reference: the body's weight on the spring alone, m g / k. (The lump
// rides on an axle box, which does not spin.)
TEST(Equilibrium, HoldsAFrictionDampersBristle) {
  json doc = singleWheelset();
  doc["vehicle"]["bodies"] = {
      {{"name", "box"}, {"mass", 50.0}, {"inertia", {2.0, 2.0, 2.0}}},
      {{"name", "lump"}, {"mass", 500.0}, {"inertia", {50.0, 50.0, 50.0}}, {"position", {10, 0, 1.0}}}};
  doc["vehicle"]["joints"] = {
      {{"name", "bearing"}, {"type", "revolute"}, {"axis", "y"}, {"parent", "ws"}, {"child", "box"}}};
  doc["vehicle"]["force_elements"] = {{{"type", "point_to_point"},
                                       {"name", "spring"},
                                       {"body_a", "box"},
                                       {"body_b", "lump"},
                                       {"free_length", 0.54},
                                       {"stiffness", 1e6}},
                                      {{"type", "bushing"},
                                       {"name", "guide"},
                                       {"body_a", "box"},
                                       {"point_a", {0, 0, 0.54}},
                                       {"body_b", "lump"},
                                       {"stiffness", {1e6, 1e6, 0, 1e5, 1e5, 1e5}}},
                                      {{"type", "friction_damper"},
                                       {"name", "wedge"},
                                       {"body_a", "box"},
                                       {"point_a", {0, 0, 0.54}},
                                       {"body_b", "lump"},
                                       {"direction", {0, 0, 1}},
                                       {"mu_static", 0.3},
                                       {"stick_stiffness", 1e7},
                                       {"normal_force", 2000.0}}};
  const auto model = load(doc);
  engine::EquilibriumReport report;
  Monitor none;
  const auto state = engine::initialState(*model, none, &report);
  ASSERT_TRUE(report.solved);
  EXPECT_TRUE(std::any_of(report.held.begin(), report.held.end(),
                          [](const std::string& h) { return h.find("wedge state 1") != std::string::npos; }));
  EXPECT_NEAR(-channel(*model, state, "/spring/elongation"), 500 * 9.81 / 1e6, 1e-6 * 500 * 9.81 / 1e6);
}

// Every track model composes. Rigid: nothing to solve on the track. Massless and inertial: the rail
// displacement under each wheel is its load over the rail's stiffness (u = F / k, Hooke; measured 1e-8, 2e-9). Elastic:
// the track's static deflection under the equilibrium's wheel forces (its run state), the weight carried.
TEST(Equilibrium, ComposesWithEveryTrackModel) {
  const double k = 1e8;
  for (const char* type : {"rigid", "massless", "inertial", "elastic"}) {
    json track = {{"length", 100}, {"model", {{"type", type}}}};
    if (std::string(type) == "massless") track["model"]["massless"] = {{"vertical_stiffness", k}};
    if (std::string(type) == "inertial") track["model"]["inertial"] = {{"vertical_stiffness", k}};
    if (std::string(type) == "elastic") track["model"]["elastic"] = {{"sleepers", 40}, {"element_length", 0.15}};
    const auto model = load(singleWheelset(track));
    engine::EquilibriumReport report;
    Monitor none;
    const auto state = engine::initialState(*model, none, &report);
    ASSERT_TRUE(report.solved) << type;
    const double fz = channel(*model, state, "/ws/rail/left/fz"), z = channel(*model, state, "/ws/rail/left/z");
    const double load = -(fz + channel(*model, state, "/ws/rail/right/fz"));
    std::printf("%s: rail z %.6e m, fz %.3f N, load / weight - 1 = %.2e; %s\n", type, z, fz, load / (1500 * 9.81) - 1,
                report.summary().c_str());
    EXPECT_NEAR(load / (1500 * 9.81), 1.0, 1e-6) << type;
    if (std::string(type) == "massless" || std::string(type) == "inertial") {
      // (to the solve's tolerance: 1e-9 m/s of the massless rail's rate is 1e-8 of the load through its
      // damper, 1e-5 m/s^2 of the inertial rail's acceleration 3e-7 through its 200 kg)
      EXPECT_NEAR(z, fz / k, 1e-6 * std::abs(fz / k));
    }
    if (std::string(type) == "rigid") {
      EXPECT_EQ(z, 0.0);
    }
    if (std::string(type) == "elastic") {
      EXPECT_GE(report.track_updates, 1);
      EXPECT_LT(z, -1e-5);  // the deflected rail under the wheel (~7e-5 m)
      ASSERT_TRUE(state.track);
    }
  }
}

// The dynamic relaxation alone (Newton off) settles to the same equilibrium as Newton.
TEST(Equilibrium, RelaxationAloneReachesNewtonsEquilibrium) {
  json doc = example("bogie");
  for (auto& w : doc["vehicle"]["wheelsets"]) w["initial"]["y"] = 0.0;
  const auto model = load(doc);
  Monitor none;
  engine::State newton = engine::givenState(*model), relaxed = engine::givenState(*model);
  const auto a = engine::solveEquilibrium(*model, newton, none);
  engine::EquilibriumOptions off;
  off.newton_iterations = 0;
  off.relaxation_newton_iterations = 0;
  off.relaxation_time = 30;
  const auto b = engine::solveEquilibrium(*model, relaxed, none, off);
  std::printf("newton: %s\nrelaxation: %s\n", a.summary().c_str(), b.summary().c_str());
  ASSERT_TRUE(b.solved);
  EXPECT_GT(b.relaxation_time, 0);
  const int n = model->system().tree().coordinateCount();
  EXPECT_LT((newton.x.head(n) - relaxed.x.head(n)).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(Equilibrium, StopDuringTheSolveCancelsTheRun) {
  const auto model = load(example("bogie"));
  Stopper stop;
  const auto outcome = engine::runModel(*model, railflex::testing::scratchDir() / "r.h5", stop);
  EXPECT_EQ(outcome.status, engine::RunStatus::Cancelled);
  EXPECT_TRUE(outcome.equilibrium.cancelled);
  EXPECT_EQ(outcome.samples, 0);
}

TEST(Equilibrium, ReportsProgressAndWritesItsStatistics) {
  json doc = example("bogie");
  doc["simulation"]["end_time"] = 0.01;
  const auto model = load(doc);
  ProgressLog log;
  const auto file = railflex::testing::scratchDir() / "r.h5";
  const auto outcome = engine::runModel(*model, file, log);
  ASSERT_EQ(outcome.status, engine::RunStatus::Completed) << outcome.message;
  EXPECT_GT(log.equilibrium, 0);
  EXPECT_LE(log.last_residual, 1.0);
  const results::ResultFile results(file);
  EXPECT_EQ(results.read("/equilibrium/unknowns").at(0), outcome.equilibrium.unknowns);
  EXPECT_EQ(results.read("/equilibrium/newton_iterations").at(0), outcome.equilibrium.newton_iterations);
  EXPECT_LE(results.read("/equilibrium/residual").at(0), 1.0);
}
