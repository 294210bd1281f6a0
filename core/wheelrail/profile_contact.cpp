#include "core/wheelrail/profile_contact.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/mbs/multibody_tree.h"

namespace railflex::wheelrail {

static_assert(kMaxPatchLoads >= contact::kMaxPatches);

using Eigen::Matrix3d;
using Eigen::Vector3d;

WheelContactState evaluateProfileContact(const contact::WheelsetContact& c, const WheelRailMaterial& settings,
                                         Side side, const mbs::BodyKinematics& k, const RailUnderWheel& rail,
                                         contact::ContactWorkspace& ws, mbs::Wrench& wrench_on_wheelset) {
  const Matrix3d& A = rail.A_inertial_local;
  const double r0 = c.dimensions().nominal_radius;
  const Vector3d centre_local = A.transpose() * (k.r_track - rail.origin);
  const Vector3d angles =
      mbs::anglesFromRotation(A.transpose() * k.A_track_body);  // yaw, roll, pitch in the local frame
  contact::WheelsetPose pose;
  pose.y = centre_local.y() - rail.y;
  pose.z = centre_local.z() - r0 - rail.z;
  pose.yaw = angles[0];
  pose.roll = angles[1];
  // Creep: the wheel relative to the rail material; the normal damping: relative to the rail point under
  // the moving contact (its geometric rate included).
  const Vector3d omega_local = A.transpose() * k.omega_track;
  const Vector3d v_creep = A.transpose() * (k.v_track - rail.v_material);
  const Vector3d v_normal = A.transpose() * (k.v_track - rail.v_point);
  const Vector3d axle_local = (A.transpose() * k.A_track_body).col(1);
  // The contact takes the angular velocity as spin about the (rolled, yawed) axle plus a roll rate about
  // x and a yaw rate about the vertical: omega = spin e + roll_rate x + yaw_rate z. Splitting by the y
  // components keeps the spin's own x and z parts (nonzero once the axle yaws or rolls) out of the rates.
  contact::WheelsetMotion motion;
  motion.speed = v_creep.x();
  motion.lateral_velocity = v_creep.y();
  motion.vertical_velocity = v_creep.z();
  // (A wheelset yawed or rolled far out of the track axes, e.g. derailing, falls back to the projection.)
  motion.omega = std::abs(axle_local.y()) > 0.5 ? omega_local.y() / axle_local.y() : omega_local.dot(axle_local);
  motion.roll_rate = omega_local.x() - motion.omega * axle_local.x();
  motion.yaw_rate = omega_local.z() - motion.omega * axle_local.z();

  contact::WheelResult wheel;
  c.evaluateWheel(pose, side == Side::Left ? +1 : -1, motion, ws, wheel);

  WheelContactState state;
  const Vector3d centre_contact(0.0, pose.y, r0 + pose.z);  // the wheelset centre in the contact's frame
  const Vector3d rail_shift(0.0, rail.y, rail.z);           // contact frame -> local track frame
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  double largest = -1;
  for (int i = 0; i < wheel.count; ++i) {
    const contact::PatchResult& p = wheel.patches[static_cast<size_t>(i)];
    const Vector3d lever = p.p_track - centre_contact;
    // Normal damping: -c v_n along the normal, limited so that the patch does not pull.
    const double v_n = (v_normal + omega_local.cross(lever)).dot(p.n_track);
    const double damping = std::max(-settings.normal_damping * v_n, -p.normal.normal_force);
    const Vector3d f = p.force_track() + damping * p.n_track;
    force += f;
    moment += lever.cross(f) + p.tangential.force.mz * p.n_track;
    state.normal_force += p.normal.normal_force + damping;
    state.patch_loads[static_cast<size_t>(i)] = {p.p_track + rail_shift, p.n_track, f, p.tangential.force.mz};
    if (p.normal.normal_force > largest) {
      largest = p.normal.normal_force;
      state.point_track = p.p_track + rail_shift;
      state.normal_track = p.n_track;
      state.rolling_radius = p.rolling_radius;
      state.approach = p.approach;
      state.patch.a = p.normal.a;
      state.patch.b = p.normal.b;
      state.patch.p_max = p.normal.p_max;
      state.patch.approach = p.normal.approach;
      state.patch.normal_force = p.normal.normal_force;
      state.creepage = p.creepage;
      state.creep_force = p.tangential.force;
    }
  }
  state.in_contact = wheel.count > 0;
  state.patch_count = wheel.count;
  state.force_track = force;
  wrench_on_wheelset.force += A * force;
  wrench_on_wheelset.moment += A * moment;
  return state;
}

contact::WheelsetPose restingPose(const contact::WheelsetContact& c, double y, double yaw, double wheelset_load,
                                  contact::ContactWorkspace& ws) {
  contact::WheelsetPose pose = c.rigidPose(y, yaw, ws);
  if (!(wheelset_load > 0)) return pose;
  // Secant on z for the vertical force of both wheels = the load (roll kept from the rigid contact).
  contact::WheelsetResult result;
  const contact::WheelsetMotion at_rest;
  auto excess = [&](double z) {
    pose.z = z;
    c.evaluate(pose, at_rest, ws, result);
    return result.left.force_track.z() + result.right.force_track.z() - wheelset_load;
  };
  const double z_rigid = pose.z;
  double z0 = z_rigid - 2e-5, f0 = excess(z0);
  double z1 = z_rigid - 1e-4, f1 = excess(z1);
  for (int iteration = 0; iteration < 60 && std::abs(f1) > 1e-6 * wheelset_load; ++iteration) {
    if (f1 == f0) break;
    const double z2 = std::clamp(z1 - f1 * (z1 - z0) / (f1 - f0), z_rigid - 5e-3, z_rigid);
    z0 = z1, f0 = f1;
    z1 = z2, f1 = excess(z1);
  }
  if (!(std::abs(f1) <= 1e-3 * wheelset_load)) {
    throw NumericalError(0.0, "wheel-rail profile contact",
                         "no resting position found for the wheel load (do the wheel and rail profiles meet?)");
  }
  pose.z = z1;
  return pose;
}

}  // namespace railflex::wheelrail
