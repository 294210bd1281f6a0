#pragma once
// The vocabulary of the wheel-rail layer (docs/conventions.md, "Frames"): which wheel, the rail under it,
// the state of its contact, the rail's motion and load there. Frame suffixes: _inertial (the ground frame
// the bodies move in, x y horizontal, z up), _track / _local (the local track frame at the wheelset's s:
// x along the track, y left in the canted track plane, z normal to it), _body (body axes).
#include <array>

#include <Eigen/Core>

#include "core/contact/hertz.h"
#include "core/contact/kalker_linear.h"

namespace railflex::wheelrail {

// Left and right as seen in the direction of travel (c = 2 i + side numbers the wheels of wheelset i).
enum class Side : int { Left = 0, Right = 1 };
inline double sideSign(Side side) {
  return side == Side::Left ? 1.0 : -1.0;
}
inline int wheelIndex(int wheelset, Side side) {
  return 2 * wheelset + static_cast<int>(side);
}

// The rail under one wheel. Local track frame: origin on the track centre line at the wheelset's s, x
// along the track, y to the left in the (canted) track plane, z normal to it; A_inertial_local turns
// local into inertial axes. The rail crown nominally lies at (0, +-s, 0); (y, z) is its offset.
struct RailUnderWheel {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();                // [m], inertial
  Eigen::Matrix3d A_inertial_local = Eigen::Matrix3d::Identity();  // local -> inertial axes
  double y = 0, z = 0;                                             // crown offset, local axes [m]
  Eigen::Vector3d v_material = Eigen::Vector3d::Zero();            // rail material velocity [m/s], inertial
  // Velocity of the crown point under the moving contact: material velocity plus the geometric rate of
  // the rail position as the contact runs along s (irregularities, cant ramps) [m/s], inertial.
  Eigen::Vector3d v_point = Eigen::Vector3d::Zero();
};

// One contact patch's load on the wheel: its force (normal damping included) at the patch point and the
// spin creep moment about its normal. Local track frame, as WheelContactState.
struct PatchLoad {
  Eigen::Vector3d point_track = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_track = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d force_track = Eigen::Vector3d::Zero();
  double spin_moment = 0;  // [N m] about normal_track
};
inline constexpr int kMaxPatchLoads = 4;  // per wheel (contact::kMaxPatches)

// Everything known about one wheel's contact at one instant (also the output channels).
struct WheelContactState {
  bool in_contact = false;
  Eigen::Vector3d point_track = Eigen::Vector3d::Zero();    // contact point on the wheel, local track frame
  Eigen::Vector3d normal_track = Eigen::Vector3d::UnitZ();  // unit normal, rail -> wheel, local track frame
  Eigen::Vector3d force_track = Eigen::Vector3d::Zero();    // total force of the rail on the wheel, local axes [N]
  double rolling_radius = 0;                                // [m]
  double approach = 0;                                      // penetration along the normal [m]
  double normal_force = 0;                                  // [N]
  contact::HertzContact patch;
  contact::Creepage creepage;
  contact::CreepForce creep_force;  // in the contact frame (x rolling, y lateral, z normal)
  // Every patch's load (an elastic wheel takes them onto its mesh patch by patch).
  std::array<PatchLoad, kMaxPatchLoads> patch_loads;
  int patch_count = 0;
};

// What every wheel-rail contact model of a run shares: the elastic material of wheel and rail and the
// normal damping of the contact (contact::ContactSettings holds the profile contact's own settings).
struct WheelRailMaterial {
  contact::ElasticMaterial material;
  double normal_damping = 1e5;  // [N s/m], dissipates the contact's vertical vibration
};

// The rail state under one wheel (output channels): displacement by the track model, force on the rail.
struct RailPointState {
  double y = 0, z = 0;          // rail displacement by the track model, local axes [m]
  double vy = 0, vz = 0;        // [m/s]
  double dy_ds = 0, dz_ds = 0;  // slope of the displacement along the track under the moving contact [-]
  Eigen::Vector3d force_local = Eigen::Vector3d::Zero();  // force of the wheel on the rail, local axes [N]
};

}  // namespace railflex::wheelrail
