#include "core/wheelrail/control_point.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/error.h"
#include "core/fe/assembly.h"
#include "core/mbs/elastic_interface.h"
#include "core/mbs/rigid_body.h"

namespace railflex::wheelrail {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Rotation by a about the axle (+y): section 0's axes into those of the section at angle a.
Matrix3d turnAboutAxle(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Matrix3d tensorOf(const Eigen::Matrix<double, 6, 1>& v) {  // Voigt xx yy zz xy yz zx
  Matrix3d S;
  S << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
  return S;
}

// The node of plane node `plane` in every section.
std::vector<int> sectionNodes(const fe::RevolvedStructure& rs, int plane) {
  std::vector<int> nodes(static_cast<size_t>(rs.section_count), -1);
  for (size_t k = 0; k < rs.section.size(); ++k)
    if (rs.plane_node[k] == plane && rs.section[k] >= 0)
      nodes[static_cast<size_t>(rs.section[k])] = static_cast<int>(k);
  for (int n : nodes)
    if (n < 0) throw InputError("", "point", "the mesh's plane node has no node in every section");
  return nodes;
}

bool isRevolved(const fe::Mesh& mesh) {
  const auto& rs = mesh.revolved;
  return rs.section_count >= 3 && static_cast<int>(rs.section.size()) == mesh.nodeCount() &&
         static_cast<int>(rs.plane_node.size()) == mesh.nodeCount();
}

}  // namespace

ElasticControlPoint makeControlPoint(const std::string& name, ControlFrame frame, const Vector3d& point,
                                     const fe::Mesh& mesh, const mbs::ElasticBodyData& body,
                                     const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6>>& stress_modes) {
  ElasticControlPoint p;
  p.name = name;
  p.frame = frame;
  const bool revolved = isRevolved(mesh);
  const auto& rs = mesh.revolved;
  if (frame == ControlFrame::Fixed) {
    if (!revolved)
      throw InputError("", "frame", "a fixed control point needs a revolved wheelset mesh (sections about the axle)");
    // The nearest node of section 0 (or of the axis) in the section plane (axial position, radius).
    const double y = point.y(), r = std::hypot(point.x(), point.z());
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < mesh.nodeCount(); ++k) {
      if (rs.section[k] > 0) continue;
      const Vector3d& rho = body.rho_body[static_cast<size_t>(k)];
      const double d = std::hypot(rho.y() - y, std::hypot(rho.x(), rho.z()) - r);
      if (d < best) best = d, p.node = k;
    }
    p.angle = std::atan2(point.x(), point.z());
  } else {
    p.node = mbs::nearestNode(body, point);
    p.angle = revolved ? rs.angle(p.node) : 0.0;
  }
  if (revolved && rs.section[p.node] >= 0) {
    p.section_nodes = sectionNodes(rs, rs.plane_node[p.node]);
    p.d_alpha = rs.d_alpha;
  }
  const int nm = static_cast<int>(body.H.cols());
  if (!stress_modes.empty() && static_cast<int>(stress_modes.size()) >= nm) {
    const std::vector<int> nodes = p.section_nodes.empty() ? std::vector<int>{p.node} : p.section_nodes;
    for (int k : nodes) {
      Eigen::Matrix<double, 6, Eigen::Dynamic> s(6, nm);
      for (int m = 0; m < nm; ++m) s.col(m) = stress_modes[static_cast<size_t>(m)].row(k).transpose();
      p.stress.push_back(std::move(s));
    }
  }
  return p;
}

ControlPointValues evaluateControlPoint(const ElasticControlPoint& point, const mbs::ElasticBodyModel& model,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& qdot,
                                        const Eigen::Ref<const Eigen::VectorXd>& qddot, double turn) {
  const int nm = model.modes();
  const Vector3d angles = q.segment<3>(3), rates = qdot.segment<3>(3);
  const Matrix3d A = mbs::rotationFromAngles(angles), G = mbs::angularVelocityMatrix(angles);
  const Vector3d omega = G * rates;
  const Vector3d alpha = G * qddot.segment<3>(3) + mbs::angularAccelerationFromRates(angles, rates);
  const Vector3d a_origin = A.transpose() * qddot.head<3>();
  const auto w = q.tail(nm), wdot = qdot.tail(nm), wddot = qddot.tail(nm);
  const auto& data = model.data();
  // Elastic displacement and absolute acceleration of node k, body axes.
  auto nodeValues = [&](int k, Vector3d& u, Vector3d& a) {
    const auto Hk = data.H.middleRows<3>(3 * static_cast<Eigen::Index>(k));
    u = Hk * w;
    const Vector3d r = data.rho_body[static_cast<size_t>(k)] + u;
    a = a_origin + alpha.cross(r) + omega.cross(omega.cross(r)) + 2 * omega.cross(Hk * wdot) + Hk * wddot;
  };
  ControlPointValues v;
  if (point.section_nodes.empty()) {  // a node on the axis, or a mesh without sections: the node itself
    Vector3d u, a;
    nodeValues(point.node, u, a);
    const Matrix3d to_output = turnAboutAxle(point.frame == ControlFrame::Rotating ? -turn : q[5]);
    v.displacement = to_output * u;
    v.acceleration = to_output * a;
    const Vector3d& rho = data.rho_body[static_cast<size_t>(point.node)];
    const Vector3d e_r = Vector3d(rho.x(), 0, rho.z()).normalized();
    if (e_r.allFinite()) v.radial = e_r.dot(u), v.radial_acceleration = e_r.dot(a);
    if (!point.stress.empty()) v.von_mises = fe::vonMises((point.stress[0] * w).transpose());
    return v;
  }
  // The mesh angle of the point and the two sections around it.
  const double mesh_angle = point.frame == ControlFrame::Rotating ? point.angle + turn : point.angle - q[5];
  const int sections = static_cast<int>(point.section_nodes.size());
  double u_sections = std::fmod(mesh_angle / point.d_alpha, sections);
  if (u_sections < 0) u_sections += sections;
  const int j0 = static_cast<int>(std::floor(u_sections)) % sections, j1 = (j0 + 1) % sections;
  const double t = u_sections - std::floor(u_sections);
  Vector3d u_local = Vector3d::Zero(), a_local = Vector3d::Zero();
  Matrix3d s_local = Matrix3d::Zero();
  for (const auto& [j, weight] : {std::pair{j0, 1 - t}, std::pair{j1, t}}) {
    const Matrix3d R = turnAboutAxle(j * point.d_alpha);
    Vector3d u, a;
    nodeValues(point.section_nodes[static_cast<size_t>(j)], u, a);
    u_local += weight * (R.transpose() * u);
    a_local += weight * (R.transpose() * a);
    if (!point.stress.empty())
      s_local += weight * (R.transpose() * tensorOf(point.stress[static_cast<size_t>(j)] * w) * R);
  }
  // Local axes to the output axes: the material's at its angle (rotating) or the frame's at the point (fixed).
  const Matrix3d to_output = turnAboutAxle(point.angle);
  v.displacement = to_output * u_local;
  v.acceleration = to_output * a_local;
  v.radial = u_local.z();
  v.radial_acceleration = a_local.z();
  if (!point.stress.empty()) {
    Eigen::Matrix<double, 1, 6> s;
    s << s_local(0, 0), s_local(1, 1), s_local(2, 2), s_local(0, 1), s_local(1, 2), s_local(2, 0);
    v.von_mises = fe::vonMises(s);
  }
  return v;
}

}  // namespace railflex::wheelrail
