#pragma once
// Wheel-rail contact of an elastic wheelset (DESIGN.md section 6, the methods paper). Per wheel and instant:
//  1. the rim section at the contact: the lowest point of the wheel is at section angle
//     a_c = pi - pitch (section j lies at j d_alpha about +y); the two neighbouring sections j0, j1 and
//     the interpolation weight t = a_c / d_alpha - j0;
//  2. the elastic pose of the wheel profile there (the paper's fit): shift (dx, dy, dz) and roll dphi about
//     the tangential axis (x of the non-spinning frame at the bottom), fitted by least squares to the
//     elastic displacements of the section's profile nodes,
//       min sum_i |d_i - (dx, dy, dz) - dphi e_x x (p_i - c)|^2,  p_i = (0, y_i, -r_i), c their centroid,
//     interpolated linearly between j0 and j1. The fit is linear in w, so it is precomputed per section
//     as a 4 x nm matrix ("pose modes"). Its rate is the material rate (from wdot): the wheel particles at
//     the contact, whose velocity the creepages need;
//  3. the wheel-rail contact model (contact_model.h) is evaluated for the wheel's frame displaced by
//     that pose: origin r + A_ns (dx, dy + dphi c_z, dz - dphi c_y), roll + dphi, its velocity from wdot;
//  4. the contact forces go to the rim's nodes by one of the rules of rim_loads.h (the paper's shape
//     functions of the element under each patch by default); the whole contact wrench acts on the frame as
//     for a rigid wheelset.
// The same for both approaches: in the Lagrange one the contact section travels round the rim with the pitch;
// in the Euler one (euler_remap.h) the frame is turned back before every step, so it stays at the bottom.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/element.h"
#include "core/fe/mesh.h"
#include "core/mbs/elastic_body.h"
#include "core/mbs/rigid_body.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

// The solid element under a face of the running surface and its undeformed node positions.
struct RimFaceElement {
  fe::ElementType type = fe::ElementType::Hex8;
  std::array<int, 8> nodes{};
  fe::ElementCoords X;  // body frame [m]
};

struct ElasticWheelRim {
  std::vector<double> y, r;                 // profile node coordinates in the section plane [m] (axial, radial)
  Eigen::Vector2d centroid;                 // of (y, -r)
  std::vector<std::vector<int>> nodes;      // per section: the 3D node of each profile node
  std::vector<Eigen::MatrixXd> pose_modes;  // per section: 4 x nm, (dy, dz, dphi, dx) per unit w
  // The element under the face between profile nodes i, i + 1 and sections j, j + 1: [j * (count - 1) + i].
  std::vector<RimFaceElement> face_elements;
  // The inverse-distance rule's weights of the face corners and the faces' order along the profile are
  // those of this structure: corners (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1).
  int segments() const { return static_cast<int>(y.size()) - 1; }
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

// The profile pose of one wheel at the contact section (non-spinning frame at the bottom).
struct WheelPose {
  Eigen::Vector4d pose = Eigen::Vector4d::Zero();       // dy, dz [m], dphi [rad], dx [m]
  Eigen::Vector4d pose_rate = Eigen::Vector4d::Zero();  // its material rate from wdot
  ElasticWheelsetRims::SectionPair sections;
};

WheelPose wheelPose(const ElasticWheelsetRims& rims, Side side, double pitch,
                    const Eigen::Ref<const Eigen::VectorXd>& w, const Eigen::Ref<const Eigen::VectorXd>& wdot);

// Kinematics of the frame that carries the posed wheel (input of the conical contact).
mbs::BodyKinematics posedWheelKinematics(const mbs::BodyKinematics& k, const ElasticWheelRim& rim,
                                         const WheelPose& pose);

// The posed profile's rigid map (non-spinning frame, wheelset centre origin): a point p0 of the undeformed
// profile is at d0 + R_x(dphi) p0 on the posed one. undoPose maps a point of the posed profile back.
Eigen::Vector3d poseOffset(const ElasticWheelRim& rim, const Eigen::Vector4d& pose);
Eigen::Vector3d undoPose(const ElasticWheelRim& rim, const Eigen::Vector4d& pose, const Eigen::Vector3d& p_posed);

}  // namespace railflex::wheelrail
