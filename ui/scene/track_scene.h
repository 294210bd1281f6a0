#pragma once
// The 3D scene of a scenario: track (rails, sleepers, ballast, ground) and every wheelset, posed
// from the output channels of a run. Pure VTK (no Qt): the Qt view, the offscreen snapshot and the
// render tests all draw this same scene.
#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/engine/channel.h"
#include "core/engine/model.h"
#include "core/model/scenario.h"
#include "ui/scene/route_map.h"
#include "ui/scene/vehicle_glyphs.h"

class vtkActor;
class vtkAssembly;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace railflex::scene {

enum class CameraPreset { Perspective, Front, Side, Top };

// Pose of one wheelset in the track frame: position of the axle centre and the angles of
// A_track_wheelset = Rz(yaw) Rx(roll) Ry(pitch).
struct WheelsetPose {
  double x = 0, y = 0, z = 0;
  double yaw = 0, roll = 0, pitch = 0;
};

class TrackScene {
 public:
  TrackScene();
  ~TrackScene();
  TrackScene(const TrackScene&) = delete;
  TrackScene& operator=(const TrackScene&) = delete;

  // Rebuilds every actor for `scenario`; the wheelsets take their initial pose. `channels` (the
  // model's output channels) tell setPose() where each wheelset's x, y, z, yaw, roll, pitch are;
  // when empty, the standard paths "/NAME/x" ... are assumed in the model's order.
  // The track is drawn straight (the developed view: the body channels are track-relative).
  void build(const model::Scenario& scenario, const std::vector<engine::Channel>& channels = {});
  // Builds for a finalized model and poses every object at the model's initial state (bodies placed
  // by joints get their true initial pose, which the scenario alone does not give). The track follows
  // the model's route (curves, transitions, cant) and the objects are posed on it.
  void build(const engine::Model& model);

  // Poses the wheelsets from one output sample (values in `channels` order) at time t.
  void setPose(double t, std::span<const double> values);
  void setWheelsetPose(size_t wheelset, const WheelsetPose& pose);
  const WheelsetPose& wheelsetPose(size_t wheelset) const { return poses_.at(wheelset); }
  size_t wheelsetCount() const { return wheelset_count_; }
  size_t objectCount() const { return poses_.size(); }  // wheelsets, then the other bodies

  // Displacements (lateral, vertical) and yaw / roll from each object's reference pose (wheelsets:
  // the track centre line; other bodies: their initial position) are drawn multiplied by this
  // factor, since millimetre motions are invisible at true scale; x and pitch stay true.
  void setDisplacementScale(double scale);
  double displacementScale() const { return displacement_scale_; }

  // The camera moves along x with the first wheelset.
  void setFollow(bool follow) { follow_ = follow; }
  void setCameraPreset(CameraPreset preset);

  // Highlights the scenario object at `pointer` (a wheelset, body, joint or force element, or a field
  // inside one, e.g. "/vehicle/bodies/1/mass"); any other pointer clears the highlight.
  void highlight(const std::string& pointer);
  // The pointer of the highlighted object, or "".
  std::string highlighted() const;
  // The pointer of the object drawn at display pixel (x, y) (VTK display coordinates: origin bottom
  // left), or "" when the pixel shows the track, the ground or nothing. Needs a rendered window.
  std::string pick(int x, int y) const;
  // Joints and force elements drawn.
  size_t connectionCount() const { return connections_.size(); }
  // Problems met while building (e.g. a visual mesh that could not be read: the body is drawn as its box).
  const std::vector<std::string>& warnings() const { return warnings_; }

  vtkRenderer* renderer() const { return renderer_; }
  // Developed track coordinates to the world of the drawing (identity for a straight track).
  const RouteMap& route() const { return route_; }
  // The drawn (magnified) world pose of object i (wheelsets first).
  const Eigen::Matrix4d& shownPose(size_t i) const { return shown_.at(i); }

 private:
  // A posed object: a wheelset (the first wheelsetCount() entries) or another vehicle body.
  struct WheelsetActors {
    vtkSmartPointer<vtkAssembly> assembly;
    WheelsetPose reference;  // displacements are magnified from here
    int channel_x = -1;      // first of x, y, z, yaw, roll, pitch; -1 if the channels lack them
  };
  // A joint or force element, drawn between points fixed in two objects (index -1: the ground).
  struct Connection {
    GlyphShape shape = GlyphShape::Ball;
    int object_a = -1, object_b = -1;
    Eigen::Vector3d point_a = Eigen::Vector3d::Zero(), point_b = Eigen::Vector3d::Zero();
    vtkSmartPointer<vtkPolyData> line;  // line glyphs only
    vtkSmartPointer<vtkActor> actor;
  };
  // What highlight() can pick: the actors of one scenario object and their own colours.
  struct Pickable {
    std::string pointer;
    std::vector<vtkActor*> actors;
    std::vector<std::array<double, 3>> colors;
  };
  void buildScene(const model::Scenario& scenario, const std::vector<engine::Channel>& channels);
  void buildTrack(const model::Scenario& scenario);
  void buildConnections(const model::Scenario& scenario);
  void addPickable(std::string pointer, std::vector<vtkActor*> actors);
  void updateConnections();
  Eigen::Vector3d shownPoint(int object, const Eigen::Vector3d& point) const;
  int poseChannel(const std::vector<engine::Channel>& channels, const std::string& name) const;
  void applyPose(size_t i);
  void updateCaption();
  void clear();

  RouteMap route_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkTextActor> title_;
  vtkNew<vtkTextActor> caption_;
  std::vector<vtkSmartPointer<vtkActor>> track_actors_;
  std::vector<WheelsetActors> wheelsets_;
  std::vector<Eigen::Matrix4d> shown_;  // drawn pose (with magnified displacements) of each object
  std::vector<Connection> connections_;
  std::vector<Pickable> pickables_;
  int highlighted_ = -1;
  std::vector<std::string> warnings_;
  std::vector<WheelsetPose> poses_;
  std::vector<int> pose_channels_;
  size_t wheelset_count_ = 0;
  double displacement_scale_ = 1.0;
  double time_ = 0;
  bool follow_ = true;
  double camera_anchor_x_ = 0;  // s of the first wheelset when the camera was last placed
  CameraPreset preset_ = CameraPreset::Perspective;
};

}  // namespace railflex::scene
