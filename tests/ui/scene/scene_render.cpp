// Render tests of the 3D scene and the result plots: offscreen snapshots at a fixed size compared
// with the baselines in tests/baselines/ (run under xvfb-run; see docs/gui.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "ui/image_compare.h"
#include "ui/scene/result_plot.h"
#include "ui/scene/snapshot.h"
#include "ui/scene/track_scene.h"

namespace railflex {
namespace {

const std::string kExample = std::string(RAILFLEX_SOURCE_DIR) + "/examples/wheelset-klingel.json";
constexpr int kWidth = 640, kHeight = 360;

std::vector<double> valuesAt(const engine::Model& model, engine::State& state, double t) {
  Monitor plain;
  if (t > state.t) engine::advance(model, state, t, plain);
  Eigen::VectorXd v(static_cast<Eigen::Index>(model.channels().size()));
  model.evaluateChannels(state.t, state.x, v);
  return {v.data(), v.data() + v.size()};
}

TEST(SceneRender, ExampleAtStartMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto scenario = model::loadScenario(kExample);
  const auto model = engine::Model::finalize(scenario);
  scene::TrackScene view;
  view.build(*model);
  auto image = scene::renderImage(view.renderer(), kWidth, kHeight);
  const std::string problem = test::checkAgainstBaseline(image, "scene_klingel_start");
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(SceneRender, PosedWheelsetFromChannelsMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto scenario = model::loadScenario(kExample);
  const auto model = engine::Model::finalize(scenario);
  engine::State state = engine::initialState(*model);
  const auto values = valuesAt(*model, state, 1.5);
  scene::TrackScene view;
  view.build(*model);
  view.setDisplacementScale(20);
  view.setCameraPreset(scene::CameraPreset::Front);
  view.setPose(state.t, values);
  // The pose follows the channels: x moved on by speed * t.
  EXPECT_NEAR(view.wheelsetPose(0).x, scenario.simulation.speed * 1.5, 1e-3);
  auto image = scene::renderImage(view.renderer(), kWidth, kHeight);
  const std::string problem = test::checkAgainstBaseline(image, "scene_klingel_front_t1.5");
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(SceneRender, BogieExampleWithBodiesMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto scenario = model::loadScenario(std::string(RAILFLEX_SOURCE_DIR) + "/examples/bogie.json");
  const auto model = engine::Model::finalize(scenario);
  scene::TrackScene view;
  view.build(*model);
  EXPECT_EQ(view.wheelsetCount(), scenario.wheelsets.size());
  ASSERT_EQ(view.objectCount(), scenario.wheelsets.size() + scenario.bodies.size());
  // The axle boxes sit on the journals, placed by their joints: 1.0 m either side of the axle.
  const size_t box1_left = scenario.wheelsets.size();
  EXPECT_NEAR(view.wheelsetPose(box1_left).y, 1.0, 0.01);
  EXPECT_NEAR(view.wheelsetPose(box1_left).x, scenario.wheelsets[0].position, 0.01);
  auto image = scene::renderImage(view.renderer(), kWidth, kHeight);
  const std::string problem = test::checkAgainstBaseline(image, "scene_bogie_start");
  EXPECT_TRUE(problem.empty()) << problem;
}

// The scene is modelled developed (x = s) and bent onto the route: on a left curve of radius R from the
// origin (heading 0, no cant) the developed point (s, y, z) is at ((R - y) sin(s/R), R - (R - y) cos(s/R), z)
// (circle geometry), and a wheelset is posed at its track-relative channels on it.
TEST(SceneRender, CurvedRouteIsDrawnAlongItsCircle) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  nlohmann::json document = railflex::readJsonFile(kExample);
  const double R = 100.0;
  document["track"] = {
      {"length", 200.0},
      {"route", {{"elements", {{{"type", "curve"}, {"length", 200.0}, {"radius", R}, {"direction", "left"}}}}}}};
  const auto model = engine::Model::finalize(model::scenarioFromJson(document, kExample));
  scene::TrackScene view;
  view.build(*model);
  ASSERT_FALSE(view.route().straight());
  for (const double s : {0.0, 10.0, 57.3, 150.0})
    for (const double y : {-0.75, 0.0, 0.75}) {
      const Eigen::Vector3d p = view.route().toWorld({s, y, 0.172});
      EXPECT_NEAR(p.x(), (R - y) * std::sin(s / R), 1e-6) << "s " << s << " y " << y;
      EXPECT_NEAR(p.y(), R - (R - y) * std::cos(s / R), 1e-6) << "s " << s << " y " << y;
      EXPECT_NEAR(p.z(), 0.172, 1e-9);
    }
  const auto& pose = view.wheelsetPose(0);
  const Eigen::Vector3d centre = view.shownPose(0).topRightCorner<3, 1>();
  EXPECT_NEAR(centre.x(), (R - pose.y) * std::sin(pose.x / R), 1e-6);
  EXPECT_NEAR(centre.y(), R - (R - pose.y) * std::cos(pose.x / R), 1e-6);
  EXPECT_NEAR(centre.z(), pose.z, 1e-9);
  // The axle (body y axis) points to the curve centre: heading s/R.
  const Eigen::Vector3d axle = view.shownPose(0).block<3, 1>(0, 1);
  EXPECT_NEAR(std::atan2(-axle.x(), axle.y()), pose.x / R + pose.yaw, 1e-6);
  // A look from above for the reader (not a baseline): the rails bend out of the picture.
  view.setCameraPreset(scene::CameraPreset::Top);
  auto* camera = view.renderer()->GetActiveCamera();
  camera->SetFocalPoint(25.0, 3.0, 0.0);
  camera->SetPosition(25.0, 3.0, 70.0);
  auto image = scene::renderImage(view.renderer(), kWidth, kHeight);
  const auto folder = std::filesystem::path(RAILFLEX_BINARY_DIR) / "screenshots";
  std::filesystem::create_directories(folder);
  scene::writePng(image, folder / "scene_curve_top.png");
}

TEST(SceneRender, ResultPlotOfShortRunMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto scenario = model::loadScenario(kExample);
  const auto model = engine::Model::finalize(scenario);
  scene::ResultPlot plot;
  plot.configure(scene::standardPanels(model->channels(), {"wheelset1"}), 4.0);
  engine::State state = engine::initialState(*model);
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.02 * i;
    const auto v = valuesAt(*model, state, t);
    plot.append(state.t, v);
  }
  plot.refresh();
  plot.setTimeMarker(2.0);
  EXPECT_EQ(plot.sampleCount(), 201u);
  auto image = scene::renderImage(plot.renderer(), 900, 300);
  const std::string problem = test::checkAgainstBaseline(image, "plot_klingel_4s");
  EXPECT_TRUE(problem.empty()) << problem;
}

}  // namespace
}  // namespace railflex
