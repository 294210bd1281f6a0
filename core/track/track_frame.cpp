#include "core/track/track_frame.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace railflex::track {

using Eigen::Vector3d;

TrackFrame Route::frameAt(double s) const {
  TrackFrame f;
  f.s = s;
  f.gauge = nominal_gauge;
  if (!geometry) {
    f.origin = Vector3d(s, 0, 0);
    return f;
  }
  const auto& alignment = geometry->alignment;
  const double clamped = std::clamp(s, 0.0, alignment.length());
  const auto p = alignment.evaluate(clamped);
  f.origin = Vector3d(p.x, p.y, p.z);
  f.heading = p.heading;
  f.gradient = p.gradient;
  f.cant_angle = p.cant_angle;
  f.gauge = p.gauge;
  if (clamped == s) {
    f.curvature = p.curvature;
    f.dcant_angle = p.dcant_angle;
    f.dgauge = p.dgauge;
  } else {  // straight continuation beyond the ends
    f.origin += (s - clamped) * Vector3d(std::cos(p.heading), std::sin(p.heading), p.gradient);
  }
  f.A_inertial_local =
      (Eigen::AngleAxisd(f.heading, Vector3d::UnitZ()) * Eigen::AngleAxisd(-std::atan(f.gradient), Vector3d::UnitY()) *
       Eigen::AngleAxisd(f.cant_angle, Vector3d::UnitX()))
          .toRotationMatrix();
  return f;
}

double Route::project(const Vector3d& p, double s) const {
  if (!geometry) return p.x();
  // Newton on e(s) = (p - o(s)) . t(s) = 0 in plan; e'(s) = -(1 - curvature d), d the lateral offset.
  for (int iteration = 0; iteration < 30; ++iteration) {
    const auto f = frameAt(s);
    const Eigen::Vector2d t(std::cos(f.heading), std::sin(f.heading)), n(-t.y(), t.x());
    const Eigen::Vector2d d = p.head<2>() - f.origin.head<2>();
    // Far from the solution (1 - curvature d small or negative) a plain step still converges on curves.
    const double denominator = 1.0 - f.curvature * d.dot(n);
    const double step = d.dot(t) / (denominator > 0.5 ? denominator : 1.0);
    s += step;
    if (std::abs(step) < 1e-10) break;
  }
  return s;
}

}  // namespace railflex::track
