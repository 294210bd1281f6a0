#pragma once
// Output points of an elastic wheelset (docs/results.md "Control points"): a point that turns with the wheel
// (`Rotating`: the material point at the mesh node nearest to the given point at the start) or one that stays
// put in the non-spinning wheelset frame (`Fixed`: e.g. the bottom of the rim, the material flowing through
// it). Either sits at an angle on the revolved mesh that moves: a rotating point's mesh angle is its node's
// angle plus the Euler approach's turn (zero for Lagrange, euler_remap.h), a fixed point's is its angle in the
// non-spinning frame minus the frame's pitch. Its values are interpolated linearly between the point's plane
// node in the two sections around that angle, each in its section's own cylindrical axes (as the contact's
// profile pose is, elastic_rim.h): elastic displacement, von Mises stress and absolute acceleration of the
// material there. Components: a rotating point's in the wheel's material axes (the body axes of the Lagrange
// approach), a fixed point's in the non-spinning wheelset frame (x forward, y along the axle, z up).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/mesh.h"
#include "core/mbs/elastic_body.h"

namespace railflex::wheelrail {

enum class ControlFrame { Rotating, Fixed };

struct ElasticControlPoint {
  std::string name;
  ControlFrame frame = ControlFrame::Rotating;
  int node = 0;      // the nearest mesh node (of section 0 for a fixed point)
  double angle = 0;  // rotating: the node's section angle; fixed: the point's angle about the axle [rad]
  double d_alpha = 0;
  std::vector<int> section_nodes;  // the point's plane node in every section; empty: a node on the axis
  // Stress per unit modal coordinate (Voigt xx yy zz xy yz zx, body axes) of each entry of section_nodes
  // (or of `node` alone on the axis); empty when the modal data hold no stress modes.
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> stress;
};

// Builds the point `point` (rotating: body frame at the start; fixed: non-spinning wheelset frame) on the
// revolved mesh of `body`; `stress_modes` (per mode, nodes x 6) may be empty. Throws InputError (location
// "frame") for a fixed point on a mesh that is not revolved.
ElasticControlPoint makeControlPoint(const std::string& name, ControlFrame frame, const Eigen::Vector3d& point,
                                     const fe::Mesh& mesh, const mbs::ElasticBodyData& body,
                                     const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6>>& stress_modes);

struct ControlPointValues {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  // elastic [m]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // absolute, of the material there [m/s^2]
  double radial = 0, radial_acceleration = 0;              // along the point's outward radius
  double von_mises = 0;                                    // [Pa]; 0 without stress modes
};

// The point's values for the elastic body's coordinates q = [r, yaw roll pitch, w], their rates and their
// second rates (track axes for r), and the Euler turn (0 for Lagrange).
ControlPointValues evaluateControlPoint(const ElasticControlPoint& point, const mbs::ElasticBodyModel& model,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& qdot,
                                        const Eigen::Ref<const Eigen::VectorXd>& qddot, double turn);

}  // namespace railflex::wheelrail
