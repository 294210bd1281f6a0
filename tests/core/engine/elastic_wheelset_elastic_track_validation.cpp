// Elastic wheelsets on the elastic track (the paper's case): the bogie of examples/elastic-wheelset-curve.json
// (front wheelset elastic, 18 modes to 1.5 kHz, S1002/60E1) and of elastic-wheelset.json (conical treads) on a
// straight elastic track of 60 sleepers, Park's method at the track's 0.1 ms. Reference: the same bogie with
// the front wheelset rigid (of the elastic one's mass and inertia), the combination validated on its own
// (docs/track.md 9.5). At these low frequencies the elastic wheelset must carry the same loads into the same
// rail deflections: mean wheel load and mean rail deflection under the wheel within 0.5 % (measured: 0.1 %
// and less); the axle bends (the von Mises stress at the axle's mid-section follows the rotating bending).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <span>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/engine/wheelset_reduction.h"
#include "core/fe/rfmodal.h"
#include "run_samples.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;
using railflex::testing::scratchDir;
using railflex::testing::sourceDir;

namespace {

struct Run {
  std::shared_ptr<const engine::Model> model;
  engine::RunOutcome outcome;
  railflex::testing::RunSamples samples;
  double mean(const std::string& path) const {
    const int i = engine::findChannel(model->channels(), path);
    EXPECT_GE(i, 0) << path;
    double sum = 0;
    for (const auto& row : samples.rows) sum += row[static_cast<size_t>(i)];
    return sum / static_cast<double>(samples.rows.size());
  }
};

// `example` on the elastic track for `end_time` seconds; with `rigid_front` the elastic front wheelset is
// replaced by a rigid one of its mass and inertia.
std::unique_ptr<Run> runOnElasticTrack(const std::filesystem::path& dir, const std::string& example, double end_time,
                                       bool rigid_front) {
  json s = readJsonFile(sourceDir() / "examples" / (example + ".json"));
  auto& front = s["vehicle"]["wheelsets"][0];
  front["elastic"]["geometry"] = (sourceDir() / "examples" / front["elastic"]["geometry"].get<std::string>()).string();
  s["track"] = {
      {"length", 100},
      {"model", {{"type", "elastic"}, {"elastic", {{"sleepers", 60}, {"element_length", 0.15}, {"time_step", 1e-4}}}}}};
  s["simulation"]["integrator"] = "park";
  s["simulation"]["end_time"] = end_time;
  s["simulation"]["output_rate"] = 1000;
  const auto file = dir / (example + (rigid_front ? "-rigid.json" : ".json"));
  if (rigid_front) {
    // The rigid twin: the elastic body's mass and its principal inertia about the axle centre.
    std::ofstream(file) << s.dump(2);
    const auto elastic = engine::Model::load(file);
    const fe::ModalBody modal = engine::elasticWheelsetModal(elastic->scenario(), 0);
    const Eigen::Matrix3d I = modal.inertia;
    front["type"] = "rigid";
    front["mass"] = modal.mass;
    front["inertia"] = {I(0, 0), I(1, 1), I(2, 2)};
    front.erase("elastic");
  }
  std::ofstream(file) << s.dump(2);
  auto run = std::make_unique<Run>();
  run->model = engine::Model::load(file);
  run->outcome = engine::runModel(*run->model, dir / (file.stem().string() + ".h5"), run->samples);
  return run;
}

void expectSameLoadsAndDeflections(const Run& elastic, const Run& rigid) {
  ASSERT_EQ(elastic.outcome.status, engine::RunStatus::Completed) << elastic.outcome.message;
  ASSERT_EQ(rigid.outcome.status, engine::RunStatus::Completed) << rigid.outcome.message;
  for (const char* side : {"left", "right"}) {
    SCOPED_TRACE(side);
    const std::string wheel = std::string("/wheelset1/contact/") + side + "/fn";
    const std::string rail = std::string("/wheelset1/rail/") + side + "/z";
    const double fn_e = elastic.mean(wheel), fn_r = rigid.mean(wheel);
    const double z_e = elastic.mean(rail), z_r = rigid.mean(rail);
    std::printf("%s wheel: fn %.1f / %.1f N (elastic / rigid), rail z %.4g / %.4g m\n", side, fn_e, fn_r, z_e, z_r);
    ASSERT_GT(fn_r, 1e4);
    ASSERT_LT(z_r, -3e-5);  // the rail deflects under the wheel
    EXPECT_NEAR(fn_e, fn_r, 0.005 * fn_r);
    EXPECT_NEAR(z_e, z_r, 0.005 * std::abs(z_r));
  }
}

}  // namespace

// The paper's case: S1002/60E1 profile contact on the elastic rim, rolling on the elastic track.
TEST(ElasticWheelsetOnElasticTrack, ProfileContactCarriesTheRigidTwinsLoadsIntoTheRail) {
  const auto dir = scratchDir();
  const auto elastic = runOnElasticTrack(dir, "elastic-wheelset-curve", 0.03, false);
  const auto rigid = runOnElasticTrack(dir, "elastic-wheelset-curve", 0.03, true);
  expectSameLoadsAndDeflections(*elastic, *rigid);
  // The axle bends under the wheel loads: about 2 MPa at the bottom of its mid-section.
  EXPECT_GT(elastic->mean("/wheelset1/elastic/axle_mid_bottom/von_mises"), 5e5);
}

// Conical treads on the elastic rim, the same comparison.
TEST(ElasticWheelsetOnElasticTrack, ConicalContactCarriesTheRigidTwinsLoadsIntoTheRail) {
  const auto dir = scratchDir();
  const auto elastic = runOnElasticTrack(dir, "elastic-wheelset", 0.05, false);
  const auto rigid = runOnElasticTrack(dir, "elastic-wheelset", 0.05, true);
  expectSameLoadsAndDeflections(*elastic, *rigid);
}
