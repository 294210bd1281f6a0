// The elastic track in the engine: bad input named by its field, a run's result file with the track's
// statistics and deformation samples read back through core/results.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/scenario.h"
#include "core/results/result_file.h"
#include "core/track/elastic_track.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;

namespace {
json scenario(const json& elastic, double end_time = 0.02) {
  return {{"format", "railflex-scenario"},
          {"version", 1},
          {"vehicle",
           {{"wheelsets",
             {{{"name", "ws"}, {"mass", 1500}, {"inertia", {800, 120, 800}}, {"conicity", 0.1}, {"position", 5.0}}}}}},
          {"track", {{"model", {{"type", "elastic"}, {"elastic", elastic}}}}},
          {"simulation", {{"speed", 20.0}, {"end_time", end_time}, {"output_rate", 1000}}}};
}

bool has(const std::vector<Issue>& issues, const std::string& location, const std::string& text) {
  for (const auto& i : issues)
    if (i.location == location && i.message.find(text) != std::string::npos) return true;
  return false;
}

std::vector<Issue> check(const json& doc) {
  return engine::checkScenarioDocument(doc, "case.json");
}
}  // namespace

TEST(ElasticTrackEngine, BadInputNamesTheField) {
  EXPECT_TRUE(check(scenario({{"sleepers", 40}})).empty());
  EXPECT_TRUE(has(check(scenario({{"time_step", 0}})), "/track/model/elastic/time_step", "> 0"));
  EXPECT_TRUE(has(check(scenario({{"time_step", 5e-3}})), "/track/model/elastic/time_step", "<= 0.001"));
  EXPECT_TRUE(has(check(scenario({{"sleepers", 10}})), "/track/model/elastic/sleepers", "too short for the wheelsets"));
  EXPECT_TRUE(
      has(check(scenario({{"element_length", 0.25}})), "/track/model/elastic/element_length", "whole multiple"));
  EXPECT_TRUE(
      has(check(scenario({{"deformation_output_rate", -1}})), "/track/model/elastic/deformation_output_rate", ">= 0"));
  // A pad table far from its linearization at the preload: the static state is not found, said so.
  const json stiffening = {
      {"table_deflection", {0.0, 2e-5, 1e-3}}, {"table_force", {0.0, 2000.0, 3e6}}, {"preload", 1000.0}};
  EXPECT_TRUE(has(check(scenario({{"pad", stiffening}})), "/track/model/elastic/pad/table_force", "does not converge"));
  EXPECT_TRUE(has(check(scenario({{"pad", {{"vertical_stiffness", -1}}}})),
                  "/track/model/elastic/pad/vertical_stiffness", "> 0"));
}

// A fixed section the wheelset runs off: the run fails with a message that says so (no crash, no clamping).
TEST(ElasticTrackEngine, LeavingAFixedSectionFailsClearly) {
  const auto model = engine::Model::finalize(
      model::scenarioFromJson(scenario({{"sleepers", 16}, {"moving_section", false}}, 0.3), "case.json"));
  const auto file = railflex::testing::scratchDir() / "left_section.h5";
  engine::RunObserver observer;
  const auto outcome = engine::runModel(*model, file, observer);
  EXPECT_EQ(outcome.status, engine::RunStatus::Failed);
  EXPECT_NE(outcome.message.find("left the track section"), std::string::npos) << outcome.message;
}

TEST(ElasticTrackEngine, ResultFileHoldsTrackStatisticsAndDeformation) {
  const auto model = engine::Model::finalize(
      model::scenarioFromJson(scenario({{"sleepers", 20}, {"deformation_output_rate", 1000}}, 0.02), "case.json"));
  const auto file = railflex::testing::scratchDir() / "elastic_track.h5";
  engine::RunObserver observer;
  const auto outcome = engine::runModel(*model, file, observer);
  ASSERT_EQ(outcome.status, engine::RunStatus::Completed) << outcome.message;
  const results::ResultFile results(file);
  EXPECT_EQ(results.read("/track_solver/steps")[0], 199);       // 200 steps of 0.1 ms, the last one open
  EXPECT_EQ(results.read("/track_solver/solves")[0], 200 * 3);  // prediction + 2 columns per wheelset
  ASSERT_TRUE(results.hasTrackDeformation());
  ASSERT_EQ(results.trackDeformationSamples(), 20);  // t = 0, 1, ..., 19 ms
  const auto times = results.trackDeformationTimes();
  EXPECT_NEAR(times[5], 5e-3, 1e-9);

  // Sample 0 is the static deflection under the wheelset's weight, in the layout's numbering (the start in
  // equilibrium's: under the solved wheel forces, which carry the weight to the solve's tolerance, 1e-6).
  track::ElasticTrackSpec spec;
  spec.sleepers = 20;
  const track::ElasticTrack t(spec, 1.5);
  const auto first = results.readTrackDeformation(0);
  ASSERT_EQ(static_cast<int>(first.q.size()), t.dofs());
  const double origin = 5.0 - 0.5 * t.length();
  EXPECT_NEAR(first.origin, origin, 1e-12);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(t.dofs());
  for (int rail : {0, 1}) t.addPointLoad(t.shapeAt(rail, 5.0 - origin), 0, -0.5 * 1500 * 9.81, 0, f);
  const Eigen::VectorXd q = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(t.stiffness()).solve(f);
  const auto layout = results.trackDeformationLayout();
  ASSERT_EQ(static_cast<int>(layout.node_x.size()), t.railNodes());
  ASSERT_EQ(static_cast<int>(layout.sleeper_z.size()), spec.sleepers);
  const int middle = t.railNodes() / 2;
  EXPECT_EQ(layout.rail_w[0][middle], t.railDof(0, middle, track::kRailW));
  EXPECT_NEAR(first.q[layout.rail_w[0][middle]], q[t.railDof(0, middle, track::kRailW)],
              1e-6 * std::abs(q[t.railDof(0, middle, track::kRailW)]));
  EXPECT_LT(first.q[layout.rail_w[1][middle]], -1e-5);  // pressed down under the wheel
  EXPECT_EQ(layout.rail_w[0][0], -1);                   // clamped end
  EXPECT_THROW(results.readTrackDeformation(20), InputError);
}
