#include "ui/scene/track_scene.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkAssemblyNode.h>
#include <vtkAssemblyPath.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropPicker.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "core/base/error.h"
#include "core/engine/state.h"
#include "ui/scene/scene_look.h"
#include "ui/scene/track_geometry.h"
#include "ui/scene/visual_mesh.h"
#include "ui/scene/wheelset_geometry.h"

namespace railflex::scene {

namespace {

constexpr double kRoutePieceLength = 2.0;  // rails and ballast bend in pieces this long on a route [m]

struct Look {
  double r, g, b;
  double specular = 0.1;
  double specular_power = 10;
};

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, const Look& look) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  auto* p = actor->GetProperty();
  p->SetColor(look.r, look.g, look.b);
  p->SetAmbient(0.12);
  p->SetDiffuse(0.85);
  p->SetSpecular(look.specular);
  p->SetSpecularPower(look.specular_power);
  return actor;
}

vtkSmartPointer<vtkPolyData> box(double x0, double x1, double y0, double y1, double z0, double z1) {
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(x0, x1, y0, y1, z0, z1);
  cube->Update();
  return cube->GetOutput();
}

void matrixFromPose(const WheelsetPose& p, vtkMatrix4x4* m) {
  // A = Rz(yaw) Rx(roll) Ry(pitch)
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw);
  const double cr = std::cos(p.roll), sr = std::sin(p.roll);
  const double cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double Rz[3][3] = {{cy, -sy, 0}, {sy, cy, 0}, {0, 0, 1}};
  const double Rx[3][3] = {{1, 0, 0}, {0, cr, -sr}, {0, sr, cr}};
  const double Ry[3][3] = {{cp, 0, sp}, {0, 1, 0}, {-sp, 0, cp}};
  double RzRx[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) RzRx[i][j] += Rz[i][k] * Rx[k][j];
  m->Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double a = 0;
      for (int k = 0; k < 3; ++k) a += RzRx[i][k] * Ry[k][j];
      m->SetElement(i, j, a);
    }
  m->SetElement(0, 3, p.x);
  m->SetElement(1, 3, p.y);
  m->SetElement(2, 3, p.z);
}

}  // namespace

TrackScene::TrackScene() {
  // A key light from the front left above, a weaker fill from the right, and the headlight.
  applySceneLook(renderer_, {30, 25, 40}, {-10, -30, 15});
  addTitleAndCaption(renderer_, title_, caption_);
}

TrackScene::~TrackScene() = default;

void TrackScene::clear() {
  for (auto& a : track_actors_) renderer_->RemoveActor(a);
  for (auto& w : wheelsets_) renderer_->RemoveViewProp(w.assembly);
  for (auto& c : connections_) renderer_->RemoveActor(c.actor);
  track_actors_.clear();
  wheelsets_.clear();
  shown_.clear();
  connections_.clear();
  pickables_.clear();
  highlighted_ = -1;
  warnings_.clear();
  poses_.clear();
  wheelset_count_ = 0;
}

void TrackScene::build(const model::Scenario& scenario, const std::vector<engine::Channel>& channels) {
  route_ = RouteMap();
  buildScene(scenario, channels);
}

void TrackScene::buildTrack(const model::Scenario& scenario) {
  const double half_gauge = scenario.wheelsets.empty() ? 0.75 : 0.5 * scenario.wheelsets.front().contact_distance;
  double first = 0, last = scenario.track.length;
  for (const auto& w : scenario.wheelsets) {
    first = std::min(first, w.position);
    last = std::max(last, w.position);
  }
  const double x0 = first - 12.0, x1 = last + 12.0;

  const Look steel{0.56, 0.57, 0.60, 0.5, 30};
  const Look concrete{0.74, 0.73, 0.70, 0.05, 5};
  const Look ballast{0.50, 0.47, 0.44, 0.0, 1};
  const Look ground{0.56, 0.60, 0.50, 0.0, 1};
  const Look pad{0.12, 0.12, 0.13, 0.1, 5};
  // On a route the rails and the ballast bend at stations this far apart.
  const double piece = route_.straight() ? x1 - x0 : kRoutePieceLength;
  std::vector<double> stations;
  for (double x = x0; x < x1 - 1e-9; x += piece) stations.push_back(x);
  stations.push_back(x1);
  auto warped = [&](vtkSmartPointer<vtkPolyData> data) {
    route_.warp(data);
    return data;
  };
  for (const double side : {-1.0, 1.0})
    track_actors_.push_back(makeActor(warped(railSurface(stations, side * half_gauge)), steel));
  track_actors_.push_back(makeActor(warped(sleepers(x0, x1, scenario.track.sleeper_spacing)), concrete));
  track_actors_.push_back(makeActor(warped(railPads(x0, x1, scenario.track.sleeper_spacing, half_gauge)), pad));
  track_actors_.push_back(makeActor(warped(ballastBed(stations, 1.65, 2.45)), ballast));
  // The ground: a plane under the whole route with a margin.
  Eigen::AlignedBox2d plan;
  for (double x = x0; x <= x1 + piece; x += piece)
    plan.extend(route_.toWorld(Eigen::Vector3d(std::min(x, x1), 0.0, 0.0)).head<2>());
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(plan.min().x() - 40, plan.min().y() - 45, kBallastBottom);
  plane->SetPoint1(plan.max().x() + 40, plan.min().y() - 45, kBallastBottom);
  plane->SetPoint2(plan.min().x() - 40, plan.max().y() + 45, kBallastBottom);
  plane->Update();
  track_actors_.push_back(makeActor(plane->GetOutput(), ground));
  for (auto& a : track_actors_) renderer_->AddActor(a);
}

void TrackScene::buildScene(const model::Scenario& scenario, const std::vector<engine::Channel>& channels) {
  clear();
  buildTrack(scenario);

  const Look wheel_look{0.42, 0.44, 0.48, 0.6, 40};
  const Look axle_look{0.62, 0.24, 0.18, 0.3, 20};
  const Look mark_look{0.95, 0.75, 0.10, 0.2, 10};
  for (size_t i = 0; i < scenario.wheelsets.size(); ++i) {
    const auto& spec = scenario.wheelsets[i];
    const double half = 0.5 * spec.contact_distance;
    WheelsetActors w;
    w.assembly = vtkSmartPointer<vtkAssembly>::New();
    std::vector<vtkActor*> parts;
    auto add = [&](vtkSmartPointer<vtkActor> actor) {
      parts.push_back(actor);
      w.assembly->AddPart(actor);
    };
    add(makeActor(wheelSurface(spec.radius, spec.conicity, half, true), wheel_look));
    add(makeActor(wheelSurface(spec.radius, spec.conicity, half, false), wheel_look));
    add(makeActor(axleSurface(2.0 * half + 0.36), axle_look));
    // Paint marks on the outer faces of the wheels make the spin visible.
    for (const double side : {-1.0, 1.0}) {
      const double y = side * (half + 0.047);
      add(makeActor(box(-0.03, 0.03, y - 0.004, y + 0.004, 0.5 * spec.radius - 0.10, 0.5 * spec.radius + 0.10),
                    mark_look));
    }
    addPickable(fmt::format("/vehicle/wheelsets/{}", i), parts);
    w.channel_x = poseChannel(channels, spec.name);
    w.reference = {0.0, 0.0, spec.radius, 0.0, 0.0, 0.0};
    renderer_->AddViewProp(w.assembly);
    wheelsets_.push_back(w);
    shown_.push_back(Eigen::Matrix4d::Identity());

    WheelsetPose pose;
    pose.x = spec.position;
    pose.y = spec.initial.y;
    pose.z = spec.radius;
    pose.yaw = spec.initial.yaw;
    pose.roll = std::atan(spec.conicity * spec.initial.y / half);
    poses_.push_back(pose);
    applyPose(i);
  }
  wheelset_count_ = wheelsets_.size();

  // Other bodies (axle boxes, frames, car bodies): their visual mesh, or a box of their drawn size.
  const Look body_look{0.28, 0.42, 0.62, 0.3, 20};
  for (size_t j = 0; j < scenario.bodies.size(); ++j) {
    const auto& spec = scenario.bodies[j];
    WheelsetActors b;
    b.assembly = vtkSmartPointer<vtkAssembly>::New();
    vtkSmartPointer<vtkActor> shape;
    if (!spec.visual.empty()) {
      std::filesystem::path file = spec.visual;
      if (file.is_relative() && !scenario.file.empty()) file = scenario.file.parent_path() / file;
      try {
        shape = makeActor(readVisualMesh(file), body_look);
      } catch (const InputError& e) {
        warnings_.push_back(fmt::format("body {}: {} (drawn as its box)", spec.name, e.what()));
      }
    }
    if (!shape) {
      const Eigen::Vector3d h = 0.5 * spec.box;
      shape = makeActor(box(-h.x(), h.x(), -h.y(), h.y(), -h.z(), h.z()), body_look);
    }
    b.assembly->AddPart(shape);
    addPickable(fmt::format("/vehicle/bodies/{}", j), {shape});
    b.channel_x = poseChannel(channels, spec.name);
    b.reference = {spec.position.x(), spec.position.y(), spec.position.z(), 0.0, 0.0, 0.0};
    renderer_->AddViewProp(b.assembly);
    wheelsets_.push_back(b);
    shown_.push_back(Eigen::Matrix4d::Identity());
    poses_.push_back(b.reference);
    applyPose(wheelsets_.size() - 1);
  }
  buildConnections(scenario);
  updateConnections();
  title_->SetInput(scenario.name.empty() ? "RailFlex" : scenario.name.c_str());
  time_ = 0;
  camera_anchor_x_ = poses_.empty() ? 0.0 : poses_.front().x;
  setCameraPreset(preset_);
  updateCaption();
}

void TrackScene::build(const engine::Model& model) {
  route_ = RouteMap(model.system().track().route);
  buildScene(model.scenario(), model.channels());
  // The scenario as it stands (no static solve: this draws on the GUI thread on every edit).
  const engine::State state = engine::givenState(model);
  Eigen::VectorXd values(static_cast<Eigen::Index>(model.channels().size()));
  model.evaluateChannels(state.t, state.x, values);
  setPose(state.t, std::span<const double>(values.data(), static_cast<size_t>(values.size())));
  for (size_t i = wheelset_count_; i < wheelsets_.size(); ++i) {
    wheelsets_[i].reference = poses_[i];
    applyPose(i);
  }
  updateConnections();
}

int TrackScene::poseChannel(const std::vector<engine::Channel>& channels, const std::string& name) const {
  const std::string stem = "/" + name + "/";
  const int ix = engine::findChannel(channels, stem + "x");
  int k = ix;
  for (const char* c : {"y", "z", "yaw", "roll", "pitch"})
    if (ix < 0 || engine::findChannel(channels, stem + c) != ++k) return -1;
  return ix;
}

void TrackScene::setPose(double t, std::span<const double> values) {
  time_ = t;
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const int k = wheelsets_[i].channel_x;
    if (k < 0 || static_cast<size_t>(k) + 6 > values.size()) continue;
    const auto u = static_cast<size_t>(k);
    poses_[i] = {values[u], values[u + 1], values[u + 2], values[u + 3], values[u + 4], values[u + 5]};
    applyPose(i);
  }
  if (follow_ && !poses_.empty()) {
    // The camera keeps its place relative to the track frame at the first wheelset (wherever the user
    // turned it): world <- frame(s_new) <- frame(s_old)^-1 <- world.
    auto* camera = renderer_->GetActiveCamera();
    const Eigen::Matrix4d move = route_.frame(poses_.front().x) * route_.frame(camera_anchor_x_).inverse();
    auto moved = [&](const double* p) { return (move * Eigen::Vector4d(p[0], p[1], p[2], 1.0)).head<3>().eval(); };
    const Eigen::Vector3d position = moved(camera->GetPosition()), focus = moved(camera->GetFocalPoint());
    double up[3];
    camera->GetViewUp(up);
    const Eigen::Vector3d view_up = move.topLeftCorner<3, 3>() * Eigen::Vector3d(up[0], up[1], up[2]);
    camera->SetPosition(position.data());
    camera->SetFocalPoint(focus.data());
    camera->SetViewUp(view_up.data());
    camera_anchor_x_ = poses_.front().x;
  }
  updateConnections();
  updateCaption();
}

void TrackScene::setWheelsetPose(size_t wheelset, const WheelsetPose& pose) {
  poses_.at(wheelset) = pose;
  applyPose(wheelset);
  updateConnections();
  updateCaption();
}

void TrackScene::setDisplacementScale(double scale) {
  displacement_scale_ = scale > 0 ? scale : 1.0;
  for (size_t i = 0; i < wheelsets_.size(); ++i) applyPose(i);
  updateConnections();
  updateCaption();
}

void TrackScene::applyPose(size_t i) {
  const WheelsetPose& p = poses_[i];
  const WheelsetPose& r = wheelsets_[i].reference;
  const double k = displacement_scale_;
  WheelsetPose shown = p;
  shown.y = r.y + k * (p.y - r.y);
  shown.z = r.z + k * (p.z - r.z);
  shown.yaw = r.yaw + k * (p.yaw - r.yaw);
  shown.roll = r.roll + k * (p.roll - r.roll);
  vtkNew<vtkMatrix4x4> m;
  matrixFromPose(shown, m);
  Eigen::Matrix4d developed;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) developed(row, col) = m->GetElement(row, col);
  shown_[i] = route_.poseToWorld(developed);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m->SetElement(row, col, shown_[i](row, col));
  wheelsets_[i].assembly->SetUserMatrix(m);
}

void TrackScene::addPickable(std::string pointer, std::vector<vtkActor*> actors) {
  Pickable p{std::move(pointer), std::move(actors), {}};
  for (auto* a : p.actors) {
    std::array<double, 3> color{};
    a->GetProperty()->GetColor(color.data());
    p.colors.push_back(color);
  }
  pickables_.push_back(std::move(p));
}

void TrackScene::buildConnections(const model::Scenario& scenario) {
  auto objectIndex = [&](const std::string& name) {
    for (size_t i = 0; i < scenario.wheelsets.size(); ++i)
      if (scenario.wheelsets[i].name == name) return static_cast<int>(i);
    for (size_t j = 0; j < scenario.bodies.size(); ++j)
      if (scenario.bodies[j].name == name) return static_cast<int>(scenario.wheelsets.size() + j);
    return -1;  // the ground (or a name the validation reports)
  };
  auto point = [](const nlohmann::json& e, const char* key) {
    const auto& v = e.contains(key) ? e[key] : nlohmann::json();
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      return Eigen::Vector3d::Zero().eval();
    return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  };
  auto text = [](const nlohmann::json& e, const char* key, const char* fallback) {
    return e.contains(key) && e[key].is_string() ? e[key].get<std::string>() : std::string(fallback);
  };
  auto number = [](const nlohmann::json& e, const char* key) {
    return e.contains(key) && e[key].is_number() ? e[key].get<double>() : 0.0;
  };
  auto add = [&](Connection c, const Look& look, const std::string& pointer) {
    if (isLineGlyph(c.shape)) {
      c.line = makeLineGlyph(c.shape);
      c.actor = makeActor(c.line, look);
      c.actor->GetProperty()->SetLineWidth(c.shape == GlyphShape::Damper ? 7.0f : 3.5f);
      c.actor->GetProperty()->SetRenderLinesAsTubes(true);
    } else {
      c.actor = makeActor(makeMarkerGlyph(c.shape), look);
    }
    renderer_->AddActor(c.actor);
    addPickable(pointer, {c.actor.Get()});
    connections_.push_back(std::move(c));
  };

  const Look spring{0.86, 0.70, 0.16, 0.5, 30};
  const Look damper{0.16, 0.17, 0.19, 0.4, 20};
  const Look rubber{0.08, 0.08, 0.08, 0.1, 5};
  const Look friction{0.62, 0.36, 0.16, 0.2, 10};
  const Look joint{0.93, 0.93, 0.96, 0.6, 40};
  for (size_t k = 0; k < scenario.force_elements.size(); ++k) {
    const auto& e = scenario.force_elements[k];
    if (!e.is_object()) continue;
    Connection c;
    c.shape = forceElementShape(text(e, "type", ""), number(e, "stiffness"), number(e, "damping"));
    c.object_a = objectIndex(text(e, "body_a", "ground"));
    c.object_b = objectIndex(text(e, "body_b", "ground"));
    c.point_a = point(e, "point_a");
    c.point_b = point(e, "point_b");
    const Look& look = c.shape == GlyphShape::Coil || c.shape == GlyphShape::CoilAndDamper ? spring
                       : c.shape == GlyphShape::Damper                                     ? damper
                       : c.shape == GlyphShape::Cube                                       ? rubber
                                                                                           : friction;
    add(std::move(c), look, fmt::format("/vehicle/force_elements/{}", k));
  }
  for (size_t k = 0; k < scenario.joints.size(); ++k) {
    const auto& j = scenario.joints[k];
    Connection c;
    c.shape = GlyphShape::Ball;
    c.object_a = j.parent == "ground" ? -1 : objectIndex(j.parent);
    c.object_b = c.object_a;
    c.point_a = c.point_b = j.position_parent;
    add(std::move(c), joint, fmt::format("/vehicle/joints/{}", k));
  }
}

Eigen::Vector3d TrackScene::shownPoint(int object, const Eigen::Vector3d& point) const {
  if (object < 0 || static_cast<size_t>(object) >= shown_.size())
    return point;  // ground: inertial coordinates, the world of the drawing
  return (shown_[static_cast<size_t>(object)] * point.homogeneous()).head<3>();
}

void TrackScene::updateConnections() {
  for (auto& c : connections_) {
    const Eigen::Vector3d a = shownPoint(c.object_a, c.point_a);
    if (c.line) {
      poseLineGlyph(c.shape, a, shownPoint(c.object_b, c.point_b), c.line);
    } else {
      c.actor->SetPosition(a.x(), a.y(), a.z());
    }
  }
}

void TrackScene::highlight(const std::string& pointer) {
  int pick = -1;
  for (size_t i = 0; i < pickables_.size(); ++i) {
    const std::string& p = pickables_[i].pointer;
    if (pointer == p || pointer.rfind(p + "/", 0) == 0) pick = static_cast<int>(i);
  }
  if (pick == highlighted_) return;
  if (highlighted_ >= 0) {
    const auto& old = pickables_[static_cast<size_t>(highlighted_)];
    for (size_t i = 0; i < old.actors.size(); ++i) {
      const auto& c = old.colors[i];
      old.actors[i]->GetProperty()->SetColor(c[0], c[1], c[2]);
      old.actors[i]->GetProperty()->SetAmbient(0.12);
    }
  }
  highlighted_ = pick;
  if (pick >= 0)
    for (auto* a : pickables_[static_cast<size_t>(pick)].actors) {
      a->GetProperty()->SetColor(1.0, 0.42, 0.08);
      a->GetProperty()->SetAmbient(0.45);
    }
}

std::string TrackScene::pick(int x, int y) const {
  vtkNew<vtkPropPicker> picker;
  if (!picker->Pick(x, y, 0.0, renderer_)) return {};
  // A wheelset is an assembly: the picked part is the path's last node.
  vtkAssemblyPath* path = picker->GetPath();
  vtkProp* part = path && path->GetLastNode() ? path->GetLastNode()->GetViewProp() : picker->GetViewProp();
  for (const auto& p : pickables_)
    for (vtkActor* a : p.actors)
      if (a == part) return p.pointer;
  return {};
}

std::string TrackScene::highlighted() const {
  return highlighted_ >= 0 ? pickables_[static_cast<size_t>(highlighted_)].pointer : std::string();
}

void TrackScene::updateCaption() {
  std::string text = fmt::format("t = {:.3f} s", time_);
  if (!poses_.empty()) {
    const auto& p = poses_.front();
    // Values that print as zero print as +0.00, not -0.00.
    auto shown = [](double v) { return std::abs(v) < 0.005 ? 0.0 : v; };
    text += fmt::format("    s = {:.2f} m    y = {:+.2f} mm    yaw = {:+.2f} mrad", p.x, shown(1e3 * p.y),
                        shown(1e3 * p.yaw));
  }
  if (displacement_scale_ != 1.0) text += fmt::format("    (displacements drawn x{:g})", displacement_scale_);
  caption_->SetInput(text.c_str());
}

void TrackScene::setCameraPreset(CameraPreset preset) {
  preset_ = preset;
  const double x = poses_.empty() ? 0.0 : poses_.front().x;
  camera_anchor_x_ = x;
  auto* camera = renderer_->GetActiveCamera();
  camera->SetViewAngle(30.0);
  // Placed in the local track frame at the first wheelset (developed coordinates), then into the world.
  Eigen::Vector3d focus(x, 0.0, 0.35), position, up(0, 0, 1);
  switch (preset) {
    case CameraPreset::Perspective:
      focus = {x - 0.25, 0.0, 0.05};
      position = {x + 3.8, 3.3, 2.7};
      break;
    case CameraPreset::Front:
      position = {x + 5.5, 0.0, 0.55};
      break;
    case CameraPreset::Side:
      position = {x, 6.0, 0.7};
      break;
    case CameraPreset::Top:
      focus = {x, 0.0, 0.0};
      position = {x, 0.0, 6.5};
      up = {1, 0, 0};
      break;
  }
  const Eigen::Matrix3d A = route_.frame(x).topLeftCorner<3, 3>();
  const Eigen::Vector3d world_focus = route_.toWorld(focus), world_position = route_.toWorld(position);
  const Eigen::Vector3d world_up = A * up;
  camera->SetFocalPoint(world_focus.data());
  camera->SetPosition(world_position.data());
  camera->SetViewUp(world_up.data());
  renderer_->ResetCameraClippingRange();
  // Clipping must also cover the far end of the track and the ground.
  camera->SetClippingRange(0.05, 400.0);
}

}  // namespace railflex::scene
