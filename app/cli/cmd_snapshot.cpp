// railflex snapshot SCENARIO --out PNG [--size WxH] [--time T]: renders the 3D scene offscreen.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/cli/command.h"
#include "app/cli/image_size.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "ui/scene/snapshot.h"
#include "ui/scene/track_scene.h"

namespace railflex::cli {
namespace {

struct Options {
  std::string scenario;
  std::string out;
  std::string size = "1280x720";
  double time = 0;
  double scale = 1;
  std::string camera = "perspective";
};

scene::CameraPreset parseCamera(const std::string& name) {
  if (name == "perspective") return scene::CameraPreset::Perspective;
  if (name == "front") return scene::CameraPreset::Front;
  if (name == "side") return scene::CameraPreset::Side;
  if (name == "top") return scene::CameraPreset::Top;
  throw InputError("", "--camera", "expected one of perspective, front, side, top, got \"" + name + "\"");
}

int run(const Options& o) {
  const auto [width, height] = parseImageSize(o.size);
  const auto preset = parseCamera(o.camera);
  if (!(o.scale > 0)) throw InputError("", "--scale", "expected a positive factor");
  const std::filesystem::path out(o.out);
  const auto folder = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder))
    throw InputError(o.out, "--out", "the folder " + folder.string() + " does not exist");

  const model::Scenario scenario = model::loadScenario(o.scenario);
  const auto model = engine::Model::finalize(scenario);
  if (o.time < 0 || o.time > model->endTime())
    throw InputError(o.scenario, "--time",
                     fmt::format("expected a time within the run, 0 .. {} s, got {} s", model->endTime(), o.time));
  scene::requireDisplay();  // before any VTK rendering object is made

  scene::TrackScene view;
  view.build(*model);
  view.setDisplacementScale(o.scale);
  view.setCameraPreset(preset);
  if (o.time > 0 || scenario.simulation.initial_state == "equilibrium") {  // the state a run has at o.time
    engine::State state = engine::initialState(*model);
    Monitor plain;
    if (o.time > 0) engine::advance(*model, state, o.time, plain);
    Eigen::VectorXd values(static_cast<Eigen::Index>(model->channels().size()));
    model->evaluateChannels(state.t, state.x, values, state.track.get());
    view.setPose(state.t, std::span<const double>(values.data(), static_cast<size_t>(values.size())));
  }
  scene::renderPng(view.renderer(), width, height, out);
  fmt::print("snapshot: {}\n", std::filesystem::absolute(out).lexically_normal().string());
  return kOk;
}

const RegisterCommand registration{
    "snapshot", "Render the 3D scene of a scenario offscreen to a PNG (needs an X display, e.g. xvfb-run)",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("SCENARIO", o->scenario, "Scenario file (.json)")->required();
      app.add_option("--out", o->out, "PNG file to write")->required();
      app.add_option("--size", o->size, "Image size WIDTHxHEIGHT [pixels] (default 1280x720)");
      app.add_option("--time", o->time, "Simulate up to this time and show the pose then [s] (default 0)");
      app.add_option("--scale", o->scale, "Draw displacements, yaw and roll magnified by this factor (default 1)");
      app.add_option("--camera", o->camera, "Camera: perspective, front, side or top (default perspective)");
      app.footer(
          "Headless: xvfb-run -a -s \"-screen 0 1280x1024x24\" railflex snapshot ...  Exit codes: 0 success, 1 no "
          "display or unwritable file, 2 invalid input, 3 numerical failure.");
      return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
