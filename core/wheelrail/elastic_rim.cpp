#include "core/wheelrail/elastic_rim.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "core/base/error.h"

namespace railflex::wheelrail {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// The solid element under each face of a running surface: the one element holding the face's four nodes
// (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1).
std::vector<RimFaceElement> faceElements(const fe::Mesh& mesh, const std::vector<std::vector<int>>& nodes) {
  const int sections = static_cast<int>(nodes.size()), count = static_cast<int>(nodes[0].size());
  std::vector<std::vector<int>> elements_of(static_cast<size_t>(mesh.nodeCount()));
  for (int e = 0; e < static_cast<int>(mesh.elements.size()); ++e)
    for (int a = 0; a < fe::nodeCount(mesh.elements[e].type); ++a)
      elements_of[static_cast<size_t>(mesh.elements[e].nodes[a])].push_back(e);
  std::vector<RimFaceElement> faces;
  faces.reserve(static_cast<size_t>(sections * (count - 1)));
  for (int j = 0; j < sections; ++j)
    for (int i = 0; i + 1 < count; ++i) {
      const int j1 = (j + 1) % sections;
      const std::array<int, 4> corner{nodes[j][i], nodes[j][i + 1], nodes[j1][i + 1], nodes[j1][i]};
      int found = -1;
      for (int e : elements_of[static_cast<size_t>(corner[0])]) {
        const auto& el = mesh.elements[static_cast<size_t>(e)];
        const auto end = el.nodes.begin() + fe::nodeCount(el.type);
        if (std::all_of(corner.begin() + 1, corner.end(),
                        [&](int k) { return std::find(el.nodes.begin(), end, k) != end; })) {
          found = e;
          break;
        }
      }
      if (found < 0)
        throw InputError("", "revolved/profile_nodes_2d",
                         fmt::format("no element under the running surface between profile nodes {} and {} of "
                                     "section {}",
                                     i, i + 1, j));
      const auto& el = mesh.elements[static_cast<size_t>(found)];
      faces.push_back({el.type, el.nodes, fe::elementCoords(mesh, el)});
    }
  return faces;
}

}  // namespace

ElasticWheelsetRims::ElasticWheelsetRims(const fe::Mesh& mesh, const mbs::ElasticBodyData& body) {
  const auto& rs = mesh.revolved;
  const int n = mesh.nodeCount();
  if (rs.section_count < 3 || static_cast<int>(rs.section.size()) != n || static_cast<int>(rs.plane_node.size()) != n ||
      rs.profile_sizes.size() != 2)
    throw InputError("", "revolved",
                     "expected a revolved wheelset mesh (sections, plane nodes and the two running surfaces)");
  if (std::abs(rs.section_count * rs.d_alpha - 2 * std::numbers::pi) > 1e-6)
    throw InputError("", "revolved", "expected sections all around the axle (section_count * d_alpha = 2 pi)");
  if (static_cast<int>(body.rho_body.size()) != n)
    throw InputError("", "revolved", "the mesh and the modal body have different node counts");
  d_alpha_ = rs.d_alpha;
  sections_ = rs.section_count;
  std::map<std::pair<int, int>, int> node_of;  // (plane node, section) -> node
  for (int k = 0; k < n; ++k) node_of[{rs.plane_node[k], rs.section[k]}] = k;
  const Eigen::Index nm = body.H.cols();
  size_t first = 0;
  for (int w = 0; w < 2; ++w) {
    auto& rim = wheels_[w];
    const int count = rs.profile_sizes[w];
    if (count < 2 || first + static_cast<size_t>(count) > rs.profile_nodes_2d.size())
      throw InputError("", "revolved/profile_sizes", "expected at least two profile nodes per running surface");
    rim.nodes.assign(sections_, std::vector<int>(count));
    for (int j = 0; j < sections_; ++j)
      for (int i = 0; i < count; ++i) {
        const auto it = node_of.find({rs.profile_nodes_2d[first + i], j});
        if (it == node_of.end())
          throw InputError(
              "", "revolved/profile_nodes_2d",
              fmt::format("profile plane node {} has no node in section {}", rs.profile_nodes_2d[first + i], j));
        rim.nodes[j][i] = it->second;
      }
    first += static_cast<size_t>(count);
    rim.centroid.setZero();
    for (int i = 0; i < count; ++i) {
      const Vector3d& p = body.rho_body[static_cast<size_t>(rim.nodes[0][i])];
      rim.y.push_back(p.y());
      rim.r.push_back(std::hypot(p.x(), p.z()));
      rim.centroid += Eigen::Vector2d(p.y(), -rim.r.back()) / count;
    }
    // Least squares of the pose (dy, dz, dphi, dx): rows (1, 0, -(z - c_z), 0), (0, 1, y - c_y, 0) and
    // (0, 0, 0, 1) per node (axial, vertical, tangential).
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3 * count, 4);
    for (int i = 0; i < count; ++i) {
      D.row(3 * i) << 1, 0, -(-rim.r[i] - rim.centroid.y()), 0;
      D.row(3 * i + 1) << 0, 1, rim.y[i] - rim.centroid.x(), 0;
      D.row(3 * i + 2) << 0, 0, 0, 1;
    }
    const Eigen::Matrix4d DtD = D.transpose() * D;
    if (std::abs(DtD.determinant()) < 1e-18)
      throw InputError("", "revolved/profile_nodes_2d", "the running-surface nodes do not determine a profile pose");
    const Eigen::MatrixXd F = DtD.inverse() * D.transpose();  // 4 x 3 count
    rim.pose_modes.resize(sections_);
    for (int j = 0; j < sections_; ++j) {
      const double a = j * d_alpha_;
      // Section j's radial and tangential directions; turned to the bottom (the contact), they are -z and -x.
      const Vector3d e_r(std::sin(a), 0, std::cos(a)), e_t(std::cos(a), 0, -std::sin(a));
      Eigen::MatrixXd d(3 * count, nm);  // (axial, -radial, -tangential) displacement per mode
      for (int i = 0; i < count; ++i) {
        const auto Hk = body.H.middleRows(3 * static_cast<Eigen::Index>(rim.nodes[j][i]), 3);
        d.row(3 * i) = Hk.row(1);
        d.row(3 * i + 1) = -(e_r.transpose() * Hk);
        d.row(3 * i + 2) = -(e_t.transpose() * Hk);
      }
      rim.pose_modes[j] = F * d;
    }
    rim.face_elements = faceElements(mesh, rim.nodes);
  }
  // Left is +y (the track frame's convention); the mesh's own order of the running surfaces may differ.
  if (wheels_[0].centroid.x() < wheels_[1].centroid.x()) std::swap(wheels_[0], wheels_[1]);
  if (!(wheels_[0].centroid.x() > 0 && wheels_[1].centroid.x() < 0))
    throw InputError("", "revolved/profile_nodes_2d", "expected one running surface at y > 0 and one at y < 0");
}

ElasticWheelsetRims::SectionPair ElasticWheelsetRims::contactSections(double pitch) const {
  double a = std::fmod(std::numbers::pi - pitch, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;
  const double u = a / d_alpha_;
  SectionPair s;
  const double base = std::floor(u);
  s.t = u - base;
  s.j0 = static_cast<int>(base) % sections_;
  s.j1 = (s.j0 + 1) % sections_;
  return s;
}

WheelPose wheelPose(const ElasticWheelsetRims& rims, Side side, double pitch,
                    const Eigen::Ref<const Eigen::VectorXd>& w, const Eigen::Ref<const Eigen::VectorXd>& wdot) {
  WheelPose p;
  p.sections = rims.contactSections(pitch);
  if (w.size() == 0) return p;
  const auto& rim = rims.wheel(side);
  const auto& P0 = rim.pose_modes[static_cast<size_t>(p.sections.j0)];
  const auto& P1 = rim.pose_modes[static_cast<size_t>(p.sections.j1)];
  const double t = p.sections.t;
  Eigen::Vector4d a, b;
  a.noalias() = P0 * w;
  b.noalias() = P1 * w;
  p.pose = (1 - t) * a + t * b;
  a.noalias() = P0 * wdot;
  b.noalias() = P1 * wdot;
  p.pose_rate = (1 - t) * a + t * b;
  return p;
}

mbs::BodyKinematics posedWheelKinematics(const mbs::BodyKinematics& k, const ElasticWheelRim& rim, const WheelPose& p) {
  const Matrix3d A_ns = mbs::rotationYawRoll(k.angles[0], k.angles[1]);
  const Vector3d d0 = poseOffset(rim, p.pose), d0_rate = poseOffset(rim, p.pose_rate);
  mbs::BodyKinematics e = k;
  const Vector3d offset = A_ns * d0;
  e.r_track = k.r_track + offset;
  e.angles[1] = k.angles[1] + p.pose[2];
  e.A_track_body = mbs::rotationFromAngles(e.angles);
  e.omega_track = k.omega_track + A_ns.col(0) * p.pose_rate[2];
  e.omega_body = e.A_track_body.transpose() * e.omega_track;
  e.v_track = k.v_track + k.omega_track.cross(offset) + A_ns * d0_rate;
  return e;
}

Vector3d poseOffset(const ElasticWheelRim& rim, const Eigen::Vector4d& pose) {
  const double cy = rim.centroid.x(), cz = rim.centroid.y();
  return {pose[3], pose[0] + pose[2] * cz, pose[1] - pose[2] * cy};
}

Vector3d undoPose(const ElasticWheelRim& rim, const Eigen::Vector4d& pose, const Vector3d& p_posed) {
  return Eigen::AngleAxisd(-pose[2], Vector3d::UnitX()) * (p_posed - poseOffset(rim, pose));
}

}  // namespace railflex::wheelrail
