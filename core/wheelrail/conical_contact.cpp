#include "core/wheelrail/conical_contact.h"

#include <algorithm>
#include <cmath>

namespace railflex::wheelrail {

using Eigen::Vector3d;

namespace {
// Curvature sums for Hertz: wheel rolling radius along x, rail crown radius across (cone: flat).
double curvatureA(double rolling_radius) {
  return 0.5 / rolling_radius;
}
double curvatureB(const ConicalWheelsetGeometry& g) {
  return 0.5 / g.rail_head_radius;
}
}  // namespace

double staticApproach(const ConicalWheelsetGeometry& g, const WheelRailMaterial& settings, double wheel_load) {
  const double cone = std::atan(g.conicity);
  const double normal = wheel_load / std::cos(cone);
  return contact::hertzFromForce(curvatureA(g.radius), curvatureB(g), normal, settings.material).approach;
}

WheelContactState evaluateConicalContact(const ConicalWheelsetGeometry& g, const WheelRailMaterial& settings, Side side,
                                         const mbs::BodyKinematics& k, const RailUnderWheel& rail,
                                         mbs::Wrench& wrench) {
  WheelContactState c;
  const double sigma = sideSign(side);
  const double cone = std::atan(g.conicity);
  const Eigen::Matrix3d& A = rail.A_inertial_local;

  // Wheelset centre and non-spinning axle in the local track frame; the direction to the lowest point of
  // a wheel circle (towards the track plane).
  const Vector3d r = A.transpose() * (k.r_track - rail.origin);
  const Vector3d axle = A.transpose() * mbs::rotationYawRoll(k.angles[0], k.angles[1]).col(1);
  Vector3d down = -(Vector3d::UnitZ() - axle.z() * axle);
  down.normalize();
  // The rail is a knife edge at y = sigma s + rail.y: find the axle coordinate eta whose lowest circle
  // point lies above it, y(eta) = r_y + eta a_y + r(eta) d_y, with r(eta) = r0 - lambda (sigma eta - s).
  const double lambda = g.conicity, s0 = g.contact_half_distance;
  const double eta =
      (sigma * s0 + rail.y - r.y() - (g.radius + lambda * s0) * down.y()) / (axle.y() - lambda * sigma * down.y());
  c.rolling_radius = g.radius - lambda * (sigma * eta - s0);
  const Vector3d centre = r + eta * axle;
  c.point_track = centre + c.rolling_radius * down;
  c.normal_track = -std::cos(cone) * down - sigma * std::sin(cone) * axle;
  const double vertical_gap = c.point_track.z() - rail.z;
  c.approach = -vertical_gap * std::cos(cone);
  if (c.approach <= 0) return c;

  // Velocity of the wheel material at the contact point (inertial), seen against the rail material
  // (creepages) and against the rail crown point running with the contact (approach rate).
  const Vector3d p_inertial = rail.origin + A * c.point_track;
  const Vector3d v_wheel = k.v_track + k.omega_track.cross(p_inertial - k.r_track);
  const Vector3d v_slip = A.transpose() * (v_wheel - rail.v_material);
  const Vector3d t_x = axle.cross(c.normal_track).normalized();
  const Vector3d t_y = c.normal_track.cross(t_x);
  const double approach_rate = -(A.transpose() * (v_wheel - rail.v_point)).dot(c.normal_track);

  c.patch = contact::hertzFromApproach(curvatureA(c.rolling_radius), curvatureB(g), c.approach, settings.material);
  c.normal_force = std::max(0.0, c.patch.normal_force + settings.normal_damping * approach_rate);
  if (c.normal_force <= 0) return c;
  c.in_contact = true;

  const double v_ref = std::max(std::abs((A.transpose() * k.v_track).x()), 1e-3);
  c.creepage.longitudinal = v_slip.dot(t_x) / v_ref;
  c.creepage.lateral = v_slip.dot(t_y) / v_ref;
  c.creepage.spin = (A.transpose() * k.omega_track).dot(c.normal_track) / v_ref;
  c.creep_force = contact::kalkerLinearForce(c.patch, c.creepage, settings.material);

  c.force_track = c.normal_force * c.normal_track + c.creep_force.fx * t_x + c.creep_force.fy * t_y;
  wrench.addForceAt(A * c.force_track, p_inertial, k.r_track);
  wrench.moment += c.creep_force.mz * (A * c.normal_track);
  c.patch_loads[0] = {c.point_track, c.normal_track, c.force_track, c.creep_force.mz};
  c.patch_count = 1;
  return c;
}

WheelContactState evaluateConicalContact(const ConicalWheelsetGeometry& g, const WheelRailMaterial& settings, Side side,
                                         const mbs::BodyKinematics& k, mbs::Wrench& wrench) {
  return evaluateConicalContact(g, settings, side, k, RailUnderWheel{}, wrench);
}

}  // namespace railflex::wheelrail
