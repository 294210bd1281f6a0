#include "core/wheelrail/rim_loads.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "core/fe/point_in_element.h"

namespace railflex::wheelrail {

using Eigen::Matrix3d;
using Eigen::Vector3d;

std::optional<RimLoadRule> rimLoadRuleFromName(std::string_view name) {
  if (name == "shape_functions") return RimLoadRule::ShapeFunctions;
  if (name == "inverse_distance") return RimLoadRule::InverseDistance;
  if (name == "pose_transpose") return RimLoadRule::PoseTranspose;
  return std::nullopt;
}

namespace {

// The face of the running surface under p0 (body frame): section j (the face spans j, j + 1) from the
// point's angle about the axle, profile segment i the nearest in the section plane (y, -r).
std::pair<int, int> faceUnder(const ElasticWheelRim& rim, double d_alpha, const Vector3d& p0) {
  double a = std::atan2(p0.x(), p0.z());
  if (a < 0) a += 2 * std::numbers::pi;
  const int sections = static_cast<int>(rim.nodes.size());
  const int j = static_cast<int>(std::floor(a / d_alpha)) % sections;
  const Eigen::Vector2d q(p0.y(), -std::hypot(p0.x(), p0.z()));
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rim.segments(); ++i) {
    const Eigen::Vector2d a0(rim.y[i], -rim.r[i]), a1(rim.y[i + 1], -rim.r[i + 1]);
    const Eigen::Vector2d e = a1 - a0;
    const double u = std::clamp((q - a0).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const double d = (a0 + u * e - q).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return {j, best};
}

// Position of node `node` among the element's nodes (-1 if absent).
int localIndex(const RimFaceElement& el, int node) {
  for (int a = 0; a < fe::nodeCount(el.type); ++a)
    if (el.nodes[static_cast<size_t>(a)] == node) return a;
  return -1;
}

// Splits F between two points in inverse proportion to the distance of `foot` from each.
std::pair<double, double> inverseDistanceWeights(double d0, double d1) {
  const double sum = d0 + d1;
  if (!(sum > 0)) return {0.5, 0.5};
  return {d1 / sum, d0 / sum};
}

}  // namespace

void patchNodalLoads(RimLoadRule rule, const ElasticWheelRim& rim, double d_alpha, const Vector3d& p0,
                     const Vector3d& force, const Vector3d& moment, NodalLoads& out) {
  const auto [j, i] = faceUnder(rim, d_alpha, p0);
  const int sections = static_cast<int>(rim.nodes.size());
  const int j1 = (j + 1) % sections;
  const RimFaceElement& el = rim.face_elements[static_cast<size_t>(j * rim.segments() + i)];
  const int n = fe::nodeCount(el.type);
  out.count = n;
  for (int a = 0; a < n; ++a) out.loads[static_cast<size_t>(a)] = {el.nodes[static_cast<size_t>(a)], Vector3d::Zero()};
  // The face's corners (i, j), (i + 1, j), (i + 1, j1), (i, j1) as element nodes.
  const std::array<int, 4> corner{localIndex(el, rim.nodes[j][i]), localIndex(el, rim.nodes[j][i + 1]),
                                  localIndex(el, rim.nodes[j1][i + 1]), localIndex(el, rim.nodes[j1][i])};
  auto position = [&](int c) { return Vector3d(el.X.row(corner[static_cast<size_t>(c)]).transpose()); };
  if (rule == RimLoadRule::ShapeFunctions) {
    const auto at = fe::locatePointInElement(el.type, el.X, p0);
    for (int a = 0; a < n; ++a) out.loads[static_cast<size_t>(a)].force_body = at.N[a] * force;
  } else {
    // Stage 1: between the section edges (corners 0-1 at j, 3-2 at j1); stage 2: along each edge.
    auto onEdge = [&](int c0, int c1, double share) {
      const Vector3d x0 = position(c0), e = position(c1) - x0;
      const double u = std::clamp((p0 - x0).dot(e) / e.squaredNorm(), 0.0, 1.0);
      const auto [w0, w1] = inverseDistanceWeights(u, 1 - u);
      out.loads[static_cast<size_t>(corner[static_cast<size_t>(c0)])].force_body += share * w0 * force;
      out.loads[static_cast<size_t>(corner[static_cast<size_t>(c1)])].force_body += share * w1 * force;
    };
    auto distanceToEdge = [&](int c0, int c1) {
      const Vector3d x0 = position(c0), e = (position(c1) - x0).normalized();
      return ((p0 - x0) - (p0 - x0).dot(e) * e).norm();
    };
    const auto [w_j, w_j1] = inverseDistanceWeights(distanceToEdge(0, 1), distanceToEdge(3, 2));
    onEdge(0, 1, w_j);
    onEdge(3, 2, w_j1);
  }
  if (moment.squaredNorm() > 0) {
    // The moment as a couple on the corners: f_c = theta x r_c (r_c from their centroid), sum f_c = 0,
    // sum r_c x f_c = J theta = M with J = sum (|r_c|^2 I - r_c r_c^T).
    Vector3d centre = Vector3d::Zero();
    for (int c = 0; c < 4; ++c) centre += 0.25 * position(c);
    Matrix3d J = Matrix3d::Zero();
    for (int c = 0; c < 4; ++c) {
      const Vector3d r = position(c) - centre;
      J += r.squaredNorm() * Matrix3d::Identity() - r * r.transpose();
    }
    const Vector3d theta = J.ldlt().solve(moment);
    for (int c = 0; c < 4; ++c)
      out.loads[static_cast<size_t>(corner[static_cast<size_t>(c)])].force_body += theta.cross(position(c) - centre);
  }
}

void addRimContactLoads(RimLoadRule rule, const ElasticWheelsetRims& rims, const Eigen::MatrixXd& H, Side side,
                        const WheelPose& pose, const WheelContactState& contact, const RailUnderWheel& rail,
                        const mbs::BodyKinematics& k, Eigen::Ref<Eigen::VectorXd> Q_modal) {
  if (!contact.in_contact || Q_modal.size() == 0) return;
  const auto& rim = rims.wheel(side);
  const Matrix3d& A = rail.A_inertial_local;
  const Matrix3d A_ns = mbs::rotationYawRoll(k.angles[0], k.angles[1]);
  const Matrix3d ns_to_body = k.A_track_body.transpose() * A_ns;
  for (int p = 0; p < contact.patch_count; ++p) {
    const PatchLoad& load = contact.patch_loads[static_cast<size_t>(p)];
    const Vector3d F = A_ns.transpose() * (A * load.force_track);
    const Vector3d M = A_ns.transpose() * (load.spin_moment * (A * load.normal_track));
    const Vector3d p_ns = A_ns.transpose() * (rail.origin + A * load.point_track - k.r_track);
    if (rule == RimLoadRule::PoseTranspose) {
      // g = (F_y, F_z, moment about the posed profile centroid along x, F_x), the pose's conjugate force.
      const double cy = rim.centroid.x() + pose.pose[0], cz = rim.centroid.y() + pose.pose[1];
      const Eigen::Vector4d g(F.y(), F.z(), (p_ns.y() - cy) * F.z() - (p_ns.z() - cz) * F.y() + M.x(), F.x());
      const double t = pose.sections.t;
      Q_modal.noalias() += (1 - t) * (rim.pose_modes[static_cast<size_t>(pose.sections.j0)].transpose() * g);
      Q_modal.noalias() += t * (rim.pose_modes[static_cast<size_t>(pose.sections.j1)].transpose() * g);
      continue;
    }
    // The patch point mapped back through the pose onto the undeformed rim; forces in body axes.
    const Vector3d p0 = ns_to_body * undoPose(rim, pose.pose, p_ns);
    NodalLoads nodal;
    patchNodalLoads(rule, rim, rims.dAlpha(), p0, ns_to_body * F, ns_to_body * M, nodal);
    for (int a = 0; a < nodal.count; ++a) {
      const auto& l = nodal.loads[static_cast<size_t>(a)];
      Q_modal.noalias() += H.middleRows(3 * static_cast<Eigen::Index>(l.node), 3).transpose() * l.force_body;
    }
  }
}

}  // namespace railflex::wheelrail
