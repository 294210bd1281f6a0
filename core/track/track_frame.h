#pragma once
// The route as local track frames along s, and the projection of a point onto the centre line. Every
// track model, the engine's placement of bodies and the route drawings use these (docs/track.md).
#include <memory>

#include <Eigen/Core>

#include "core/track/track_geometry.h"

namespace railflex::track {

// The local track frame at one s (extrapolated straight beyond the route's ends).
struct TrackFrame {
  double s = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();                    // centre line point [m], inertial
  Eigen::Matrix3d A_inertial_local = Eigen::Matrix3d::Identity();      // Rz(heading) Ry(-gradient) Rx(cant angle)
  double heading = 0, curvature = 0, cant_angle = 0, dcant_angle = 0;  // [rad], [1/m], [rad], [rad/m]
  double gauge = 1.435, dgauge = 0;                                    // [m], [-]
  double gradient = 0;
};

// The route the vehicle runs on: its geometry (null: straight along the inertial x axis) and the gauge the
// wheels' contact distance is set for.
struct Route {
  std::shared_ptr<const TrackGeometry> geometry;
  double nominal_gauge = 1.435;  // [m]

  TrackFrame frameAt(double s) const;
  // The s of the centre line point nearest to p (in plan), by Newton from s_guess.
  double project(const Eigen::Vector3d& p_inertial, double s_guess) const;
};

}  // namespace railflex::track
