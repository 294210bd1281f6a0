#pragma once
// The track of the 3D scene is modelled developed (x = distance s along the route, y to the left and z up
// in the local track frame at s), which is also how the body channels are given (track-relative). A
// RouteMap takes developed points and poses into the world (the inertial frame): the local track frame at
// s of the route's geometry (heading, gradient, cant). Without a route geometry it is the identity: a
// straight track along x.
#include <optional>

#include <Eigen/Core>

#include "core/track/track_frame.h"

class vtkPolyData;

namespace railflex::scene {

class RouteMap {
 public:
  RouteMap() = default;  // straight along x
  // The route of a finalized model's track; straight when the route has no geometry.
  explicit RouteMap(const track::Route& route);

  bool straight() const { return !route_; }
  // World <- local track frame at s (rotation A_inertial_local and the centre line point).
  Eigen::Matrix4d frame(double s) const;
  // A developed point (x = s) in the world.
  Eigen::Vector3d toWorld(const Eigen::Vector3d& developed) const;
  // A developed pose (its x translation is s) in the world: frame(s) * pose with the x translation removed.
  Eigen::Matrix4d poseToWorld(const Eigen::Matrix4d& developed_pose) const;
  // Maps every point (and point normal) of a developed poly data into the world, in place.
  void warp(vtkPolyData* data) const;

 private:
  std::optional<track::Route> route_;
};

}  // namespace railflex::scene
