#pragma once
// Wheel-rail contact of an elastic wheelset, Lagrange approach (the mesh rotates with the wheel;
// DESIGN.md section 6, the methods paper). Per wheel and instant:
//  1. the rim section at the contact: the lowest point of the wheel is at section angle
//     a_c = pi - pitch (section j lies at j d_alpha about +y); the two neighbouring sections j0, j1 and
//     the interpolation weight t = a_c / d_alpha - j0;
//  2. the elastic pose of the wheel profile there: shift (dy, dz) in the section plane and roll dphi
//     about the tangential axis (x of the non-spinning frame at the bottom), fitted by least squares to
//     the axial and radial elastic displacements of the section's profile nodes,
//       min sum_i |d_i - (dy, dz) - dphi e_x x (p_i - c)|^2,  p_i = (y_i, -r_i), c their centroid,
//     interpolated linearly between j0 and j1. The fit is linear in w, so it is precomputed per section
//     as a 3 x nm matrix ("pose modes");
//  3. the wheel-rail contact model (contact_model.h) is evaluated for the wheel's frame displaced by
//     that pose: origin r + A_ns (0, dy + dphi c_z, dz - dphi c_y), roll + dphi, its velocity from wdot;
//  4. the contact force goes back onto the rim through the transpose of the same map (virtual work of
//     the posed profile): the in-plane force and the moment about the profile centroid, weighted
//     (1 - t) and t on the two sections, spread over the section's profile nodes by the least-squares
//     weights D (D^T D)^-1 (they sum to that force and moment); the whole contact wrench acts on the
//     frame as for a rigid wheelset. Kinematics and forces are then one consistent (conservative) map;
//     spreading onto the few nodes next to the contact point instead makes the coupling stiffness
//     non-symmetric, and the coarse wheelset fluttered (lifted off its rails) that way.
// The Euler (non-rotating mesh) approach is not implemented.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/mesh.h"
#include "core/mbs/elastic_body.h"
#include "core/mbs/rigid_body.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

struct ElasticWheelRim {
  std::vector<double> y, r;                 // profile node coordinates in the section plane [m] (axial, radial)
  Eigen::Vector2d centroid;                 // of (y, -r)
  std::vector<std::vector<int>> nodes;      // per section: the 3D node of each profile node
  std::vector<Eigen::MatrixXd> pose_modes;  // per section: 3 x nm, (dy, dz, dphi) per unit w
};

// The rim structure of an elastic wheelset (immutable).
class ElasticWheelsetRims {
 public:
  // From the revolved mesh structure (plane nodes, sections, running-surface nodes) and the modes.
  // Throws InputError (location "revolved") when the mesh is not a revolved wheelset mesh.
  ElasticWheelsetRims(const fe::Mesh& mesh, const mbs::ElasticBodyData& body);

  int sections() const { return sections_; }
  double dAlpha() const { return d_alpha_; }
  const ElasticWheelRim& wheel(Side side) const { return wheels_[static_cast<int>(side)]; }

  // Section pair and weight of the contact section for the pitch angle.
  struct SectionPair {
    int j0 = 0, j1 = 0;
    double t = 0;
  };
  SectionPair contactSections(double pitch) const;

 private:
  double d_alpha_ = 0;
  int sections_ = 0;
  std::array<ElasticWheelRim, 2> wheels_;
};

// An output point of an elastic wheelset: a node and its stress per unit modal coordinate (Voigt xx yy
// zz xy yz zx, body axes; no columns when the modal data hold no stress modes).
struct ElasticControlNode {
  std::string name;
  int node = 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> stress;
};

// The profile pose of one wheel at the contact section (non-spinning frame at the bottom).
struct WheelPose {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();       // dy, dz [m], dphi [rad]
  Eigen::Vector3d pose_rate = Eigen::Vector3d::Zero();  // its material rate from wdot
  ElasticWheelsetRims::SectionPair sections;
};

WheelPose wheelPose(const ElasticWheelsetRims& rims, Side side, double pitch,
                    const Eigen::Ref<const Eigen::VectorXd>& w, const Eigen::Ref<const Eigen::VectorXd>& wdot);

// Kinematics of the frame that carries the posed wheel (input of the conical contact).
mbs::BodyKinematics posedWheelKinematics(const mbs::BodyKinematics& k, const ElasticWheelRim& rim,
                                         const WheelPose& pose);

// Modal generalized force of the contact (force and point in local track axes, as WheelContactState),
// the transpose of the pose kinematics: Q_w += P(pitch)^T g with g = (F_y, F_z, moment about the posed
// profile centroid along x) in the non-spinning frame; k: the wheelset frame's kinematics. Equivalent to
// nodal forces f = D (D^T D)^-1 g on the section's profile nodes (they sum to g's force and moment). The
// rigid part of the contact wrench acts on the frame as for a rigid wheelset.
void addContactModalForce(const ElasticWheelsetRims& rims, Side side, const WheelPose& pose, const WheelContactState& c,
                          const Eigen::Matrix3d& A_inertial_local, const Eigen::Vector3d& origin_inertial,
                          const mbs::BodyKinematics& k, Eigen::Ref<Eigen::VectorXd> Q_modal);

}  // namespace railflex::wheelrail
