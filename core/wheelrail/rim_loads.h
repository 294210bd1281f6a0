#pragma once
// How the wheel-rail contact forces of an elastic wheel reach its mesh and its modal coordinates
// (DESIGN.md section 6, docs/methods/elastic-body.md section 9.3). Each contact patch's force acts at its
// point on the wheel; mapped back through the profile pose onto the undeformed rim, that point lies on
// one face of the running surface, between profile nodes i, i + 1 and sections j, j + 1. The rules:
//  - ShapeFunctions (the paper's second algorithm, default): the natural coordinates of the point in the
//    solid element under the face, by Newton iteration, and f_a = N_a F on the element's nodes;
//  - InverseDistance (the paper's first, simplified algorithm): in two stages, F is split between the
//    face's two section edges in inverse proportion to the point's distance from each, then on each edge
//    between its two nodes in inverse proportion to the distance from the point's foot on the edge;
//  - PoseTranspose (RailFlex's earlier rule): the transpose of the profile pose fit, i.e. the in-plane
//    force, the tangential force and the moment about the posed profile centroid spread over the two
//    sections' whole profile lines by the least-squares weights.
// All three carry the three force components; the first two also the patch's spin moment (as a couple on
// the face's corners). Modal force Q_w = sum_k H_k^T f_k (body axes).
#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "core/mbs/rigid_body.h"
#include "core/wheelrail/elastic_rim.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

enum class RimLoadRule { ShapeFunctions, InverseDistance, PoseTranspose };

// "shape_functions", "inverse_distance", "pose_transpose" (the scenario's names); nullopt otherwise.
std::optional<RimLoadRule> rimLoadRuleFromName(std::string_view name);

// Nodal forces of one patch (body axes), at most the 8 nodes of the element under it.
struct NodalLoads {
  struct Load {
    int node = 0;
    Eigen::Vector3d force_body = Eigen::Vector3d::Zero();
  };
  std::array<Load, 8> loads;
  int count = 0;
};

// The nodal forces of a force F and a moment M (about the point; body axes) at point p0 of the undeformed
// rim of `rim` (body frame), by ShapeFunctions or InverseDistance. The face is the one nearest p0.
void patchNodalLoads(RimLoadRule rule, const ElasticWheelRim& rim, double d_alpha, const Eigen::Vector3d& p0_body,
                     const Eigen::Vector3d& force_body, const Eigen::Vector3d& moment_body, NodalLoads& out);

// Adds the modal generalized force of every patch of wheel `side`'s contact to Q_modal (H: the body's
// modal matrix; k: the wheelset frame's kinematics).
void addRimContactLoads(RimLoadRule rule, const ElasticWheelsetRims& rims, const Eigen::MatrixXd& H, Side side,
                        const WheelPose& pose, const WheelContactState& contact, const RailUnderWheel& rail,
                        const mbs::BodyKinematics& k, Eigen::Ref<Eigen::VectorXd> Q_modal);

}  // namespace railflex::wheelrail
