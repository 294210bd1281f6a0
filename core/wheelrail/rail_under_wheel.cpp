#include "core/wheelrail/rail_under_wheel.h"

#include <cmath>

#include <Eigen/Geometry>

namespace railflex::wheelrail {

using Eigen::Matrix3d;
using Eigen::Vector3d;

RailUnderWheel railUnderWheel(const track::Route& route, const track::TrackFrame& f, double contact_half_distance,
                              Side side, double s_rate, const RailPointState& rail) {
  RailUnderWheel r;
  r.origin = f.origin;
  r.A_inertial_local = f.A_inertial_local;
  const double sigma = sideSign(side);
  double y_irr = 0, z_irr = 0, dy_irr = 0, dz_irr = 0;
  if (route.geometry && !route.geometry->irregularities.empty()) {
    const auto& irr = route.geometry->irregularities;
    const auto q = irr.evaluate(f.s);
    const double end = irr.start() + irr.ds() * static_cast<double>(irr.samples(track::kChannels[0]).size() - 1);
    const bool inside = f.s >= irr.start() && f.s <= end;
    y_irr = q.value[1] + 0.5 * sigma * q.value[3];
    z_irr = q.value[0] + 0.5 * sigma * q.value[2];
    if (inside) {
      dy_irr = q.slope[1] + 0.5 * sigma * q.slope[3];
      dz_irr = q.slope[0] + 0.5 * sigma * q.slope[2];
    }
  }
  const double widening = f.gauge - route.nominal_gauge;
  r.y = 0.5 * sigma * widening + y_irr + rail.y;
  r.z = z_irr + rail.z;
  const Matrix3d& A = f.A_inertial_local;
  r.v_material = A * Vector3d(0, rail.vy, rail.vz);
  // Rate of the crown point P(s) = o(s) + A(s) u(s) as the contact runs along s: dA/ds = A [Omega]x with
  // Omega = (cant angle', curvature sin(cant), curvature cos(cant)) in local axes (gradient changes neglected).
  const Vector3d u(0, sigma * contact_half_distance + r.y, r.z);
  const Vector3d du(0, 0.5 * sigma * f.dgauge + dy_irr + rail.dy_ds, dz_irr + rail.dz_ds);
  const Vector3d omega(f.dcant_angle, f.curvature * std::sin(f.cant_angle), f.curvature * std::cos(f.cant_angle));
  const Vector3d dP = A.col(0) * std::sqrt(1 + f.gradient * f.gradient) + A * (omega.cross(u) + du);
  r.v_point = r.v_material + s_rate * dP;
  return r;
}

}  // namespace railflex::wheelrail
