#include "core/mbs/multibody_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/LU>

#include "core/base/error.h"
#include "core/mbs/elastic_interface.h"

namespace railflex::mbs {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
const Vector3d& axisOf(int motion) {
  static const Vector3d axes[kJointMotions] = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(),
                                               Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY()};
  return axes[motion];
}
// Left Jacobian of SO(3): for R = exp(skew(theta)), dR/dt R^T = skew(J_l(theta) dtheta/dt).
Matrix3d leftJacobianSO3(const Vector3d& theta) {
  const double phi = theta.norm();
  Matrix3d K;
  K << 0, -theta.z(), theta.y(), theta.z(), 0, -theta.x(), -theta.y(), theta.x(), 0;
  if (phi < 1e-6) return Matrix3d::Identity() + 0.5 * K + K * K / 6.0;
  return Matrix3d::Identity() + (1 - std::cos(phi)) / (phi * phi) * K +
         (phi - std::sin(phi)) / (phi * phi * phi) * K * K;
}

// dJ_l/dt for the rate theta_dot, by a central difference along it (step 1e-5 rad: error ~1e-10 relative).
Matrix3d leftJacobianRate(const Vector3d& theta, const Vector3d& theta_dot) {
  const double speed = theta_dot.norm();
  if (speed == 0) return Matrix3d::Zero();
  const double h = 1e-5 / speed;
  return (leftJacobianSO3(theta + h * theta_dot) - leftJacobianSO3(theta - h * theta_dot)) / (2 * h);
}
}  // namespace

Vector3d anglesFromRotation(const Matrix3d& A) {
  // A = Rz(psi) Rx(phi) Ry(theta): A(2,1) = sin(phi), A(0,1) = -sin(psi) cos(phi), A(1,1) = cos(psi) cos(phi),
  // A(2,0) = -cos(phi) sin(theta), A(2,2) = cos(phi) cos(theta).
  const double roll = std::asin(std::clamp(A(2, 1), -1.0, 1.0));
  const double yaw = std::atan2(-A(0, 1), A(1, 1));
  const double pitch = std::atan2(-A(2, 0), A(2, 2));
  return {yaw, roll, pitch};
}

MultibodyTree::MultibodyTree(std::vector<RigidBodyParams> bodies, std::vector<Joint> joints,
                             std::vector<ElasticTreeBody> elastic)
    : bodies_(std::move(bodies)), elastic_(std::move(elastic)) {
  const int n = static_cast<int>(bodies_.size());
  std::vector<int> jointOf(n, -1);
  for (size_t j = 0; j < joints.size(); ++j) {
    const auto& jt = joints[j];
    if (jt.child < 0 || jt.child >= n) throw InputError("", jt.name, "joint child is not a body of the vehicle");
    if (jt.parent < -1 || jt.parent >= n || jt.parent == jt.child)
      throw InputError("", jt.name, "joint parent must be another body or the ground");
    if (jointOf[jt.child] >= 0)
      throw InputError("", jt.name, fmt::format("body \"{}\" has a second joint", bodies_[jt.child].name));
    jointOf[jt.child] = static_cast<int>(j);
  }
  for (int b = 0; b < n; ++b)
    if (jointOf[b] < 0) throw InputError("", bodies_[b].name, "body has no joint (use a free joint to the ground)");
  // Parents first: repeatedly take bodies whose parent is placed.
  std::vector<bool> placed(n, false);
  while (static_cast<int>(order_.size()) < n) {
    bool progress = false;
    for (int b = 0; b < n; ++b) {
      const int p = joints[jointOf[b]].parent;
      if (!placed[b] && (p < 0 || placed[p])) {
        order_.push_back(b);
        placed[b] = true;
        progress = true;
      }
    }
    if (!progress) {
      int stuck = 0;
      while (placed[stuck]) ++stuck;
      throw InputError("", joints[jointOf[stuck]].name, "the joints form a closed loop (a tree is required)");
    }
  }
  index_.assign(n, {});
  for (int b : order_) {
    joints_.push_back(joints[jointOf[b]]);
    for (int m = 0; m < kJointMotions; ++m)
      index_[b][m] = joints_.back().kind[m] == MotionKind::Free ? coordinates_++ : -1;
  }
  // Elastic bodies: root bodies on free joints with identity frames; modal coordinates after the joints'.
  elastic_of_.assign(n, -1);
  for (size_t e = 0; e < elastic_.size(); ++e) {
    auto& eb = elastic_[e];
    if (eb.body < 0 || eb.body >= n || !eb.model)
      throw InputError("", fmt::format("elastic body {}", e), "refers to no body of the tree or has no model");
    if (elastic_of_[eb.body] >= 0) throw InputError("", bodies_[eb.body].name, "the body has two elastic models");
    const Joint& j = joints[jointOf[eb.body]];
    bool free_root = j.parent < 0 && j.p_parent.isZero(0) && j.p_child.isZero(0) && j.A_parent_joint.isIdentity(0) &&
                     j.A_child_joint.isIdentity(0);
    for (int m = 0; m < kJointMotions; ++m) free_root = free_root && j.kind[m] == MotionKind::Free;
    if (!free_root)
      throw InputError("", j.name,
                       "an elastic body must be a root body on a free joint to the ground with identity frames");
    elastic_of_[eb.body] = static_cast<int>(e);
    modal_offset_.push_back(coordinates_);
    coordinates_ += eb.model->modes();
  }
  // A body's Jacobian columns are zero except for the coordinates of the joints between it and the
  // ground (and the modal coordinates of elastic bodies on that path); the dynamics sums only over those.
  active_.assign(n, {});
  attach_interface_.assign(joints_.size(), -1);
  for (size_t ji = 0; ji < joints_.size(); ++ji) {
    const auto& j = joints_[ji];
    if (j.parent >= 0) {
      active_[j.child] = active_[j.parent];
      if (const int e = elastic_of_[j.parent]; e >= 0) {
        auto& eb = elastic_[e];
        for (int i = 0; i < eb.model->modes(); ++i) active_[j.child].push_back(modal_offset_[e] + i);
        attach_interface_[ji] = attachmentInterface(eb, j.p_parent);
      }
    }
    for (int m = 0; m < kJointMotions; ++m)
      if (index_[j.child][m] >= 0) active_[j.child].push_back(index_[j.child][m]);
  }
}

int MultibodyTree::attachmentInterface(ElasticTreeBody& eb, const Vector3d& p_body) {
  int best = -1;
  double d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < eb.interfaces.size(); ++i)
    if (const double d = (eb.interfaces[i].point_body - p_body).squaredNorm(); d < d2)
      d2 = d, best = static_cast<int>(i);
  if (best >= 0) return best;
  // No interfaces given: the nearest node, translation only.
  const auto& data = eb.model->data();
  const int k = nearestNode(data, p_body);
  ElasticInterface f;
  f.name = fmt::format("node {}", k);
  f.point_body = data.rho_body[static_cast<size_t>(k)];
  f.H_t = data.H.middleRows(3 * k, 3);
  f.H_r.setZero(3, data.H.cols());
  eb.interfaces.push_back(std::move(f));
  return static_cast<int>(eb.interfaces.size()) - 1;
}

TreeWorkspace MultibodyTree::makeWorkspace() const {
  TreeWorkspace ws;
  const int n = bodyCount();
  ws.bodies.resize(n);
  ws.Jv.assign(n, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, coordinates_));
  ws.Jw.assign(n, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, coordinates_));
  ws.bias_v.assign(n, Vector3d::Zero());
  ws.bias_w.assign(n, Vector3d::Zero());
  ws.M.resize(coordinates_, coordinates_);
  ws.rhs.resize(coordinates_);
  ws.ldlt = Eigen::LDLT<Eigen::MatrixXd>(coordinates_);
  ws.elastic.reserve(elastic_.size());
  for (size_t e = 0; e < elastic_.size(); ++e) {
    const auto& eb = elastic_[e];
    auto& ew = ws.elastic.emplace_back(*eb.model);
    const int dofs = eb.model->dofs();
    for (int m = 0; m < kJointMotions; ++m) ew.coordinates.push_back(index_[eb.body][m]);
    for (int i = 0; i < eb.model->modes(); ++i) ew.coordinates.push_back(modal_offset_[e] + i);
    ew.q.setZero(dofs);
    ew.qdot.setZero(dofs);
    ew.M.setZero(dofs, dofs);
    ew.Q.setZero(dofs);
    ew.Q_applied.setZero(dofs);
  }
  return ws;
}

void MultibodyTree::initialState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const {
  for (const auto& j : joints_)
    for (int m = 0; m < kJointMotions; ++m)
      if (const int k = index_[j.child][m]; k >= 0) {
        q[k] = j.initial_position[m];
        qdot[k] = j.initial_velocity[m];
      }
}

void MultibodyTree::kinematics(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qdot, TreeWorkspace& ws) const {
  for (size_t ji = 0; ji < joints_.size(); ++ji) {
    JointFrame f;
    jointFrameOnParent(ji, q, qdot, ws, f);
    JointMotions m;
    jointMotions(joints_[ji], t, q, qdot, m);
    childKinematics(joints_[ji], f, m, ws);
  }
  elasticCoordinates(q, qdot, ws);
}

// The joint frame on the parent: origin o, axes B, its velocity, angular velocity, bias accelerations (at
// qddot = 0) and the child's Jacobians inherited from the parent (Jv, Jw of o and of the frame; the lever arm
// to the child follows in childKinematics).
void MultibodyTree::jointFrameOnParent(size_t ji, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdot, TreeWorkspace& ws,
                                       JointFrame& f) const {
  const auto& j = joints_[ji];
  const int b = j.child, p = j.parent;
  auto& Jv = ws.Jv[b];
  auto& Jw = ws.Jw[b];
  f.o = j.p_parent;
  f.v_o = f.w_o = f.a_o = f.alpha_o = Vector3d::Zero();
  f.B = j.A_parent_joint;
  if (p >= 0) {
    const auto& kp = ws.bodies[p];
    const Matrix3d& A_p = kp.A_track_body;
    Vector3d p_body = j.p_parent;
    Matrix3d A_attach = A_p;
    const int iface = attach_interface_[ji];
    if (iface >= 0) {  // elastic parent: the interface moves and turns with the modal coordinates
      const int e = elastic_of_[p];
      const auto& face = elastic_[e].interfaces[static_cast<size_t>(iface)];
      const int nm = elastic_[e].model->modes();
      const auto w = q.segment(modal_offset_[e], nm);
      const auto wd = qdot.segment(modal_offset_[e], nm);
      Vector3d u, theta, u_dot, theta_dot;
      u.noalias() = face.H_t * w;
      theta.noalias() = face.H_r * w;
      u_dot.noalias() = face.H_t * wd;
      theta_dot.noalias() = face.H_r * wd;
      p_body += u;
      // The interface turns by R = exp(skew(theta)); its angular velocity (parent axes) is J_l(theta)
      // theta_dot with the left Jacobian J_l of SO(3), whose rate enters the bias acceleration.
      if (theta.squaredNorm() > 0)
        A_attach = A_p * Eigen::AngleAxisd(theta.norm(), theta.normalized()).toRotationMatrix();
      const Matrix3d Jl = leftJacobianSO3(theta);
      const Vector3d u_rate = A_p * u_dot, theta_rate = A_p * (Jl * theta_dot);
      f.v_o += u_rate;
      f.w_o += theta_rate;
      f.a_o += 2.0 * kp.omega_track.cross(u_rate);  // Coriolis of the interface's elastic velocity
      f.alpha_o += kp.omega_track.cross(theta_rate) + A_p * (leftJacobianRate(theta, theta_dot) * theta_dot);
      Jv = ws.Jv[p];
      Jw = ws.Jw[p];
      Jv.middleCols(modal_offset_[e], nm).noalias() = A_p * face.H_t;
      Jw.middleCols(modal_offset_[e], nm).noalias() = (A_p * Jl) * face.H_r;
    } else {
      Jv = ws.Jv[p];
      Jw = ws.Jw[p];
    }
    const Vector3d lever = A_p * p_body;
    f.o = kp.r_track + lever;
    f.B = A_attach * j.A_parent_joint;
    f.v_o += kp.v_track + kp.omega_track.cross(lever);
    f.w_o += kp.omega_track;
    f.a_o += ws.bias_v[p] + ws.bias_w[p].cross(lever) + kp.omega_track.cross(kp.omega_track.cross(lever));
    f.alpha_o += ws.bias_w[p];
    for (int c : active_[p]) Jv.col(c) += Vector3d(ws.Jw[p].col(c)).cross(lever);
  } else {
    Jv.setZero();
    Jw.setZero();
  }
}

// Values, rates and accelerations of the six elementary motions of joint j at t.
void MultibodyTree::jointMotions(const Joint& j, double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdot, JointMotions& motions) const {
  const int b = j.child;
  double* val = motions.value;
  double* rate = motions.rate;
  double* acc = motions.acceleration;
  for (int m = 0; m < kJointMotions; ++m) {
    const int k = index_[b][m];
    switch (j.kind[m]) {
      case MotionKind::Free:
        val[m] = q[k], rate[m] = qdot[k], acc[m] = 0;
        break;
      case MotionKind::Prescribed:
        val[m] = j.prescribed[m].value(t), rate[m] = j.prescribed[m].velocity(t);
        acc[m] = j.prescribed[m].acceleration(t);
        break;
      case MotionKind::Locked:
        val[m] = rate[m] = acc[m] = 0;
        break;
    }
  }
}

// The child body of joint j: its pose, velocities, Jacobian columns and bias accelerations.
void MultibodyTree::childKinematics(const Joint& j, const JointFrame& f, const JointMotions& motions,
                                    TreeWorkspace& ws) const {
  const int b = j.child, p = j.parent;
  auto& Jv = ws.Jv[b];
  auto& Jw = ws.Jw[b];
  const double* val = motions.value;
  const double* rate = motions.rate;
  const double* acc = motions.acceleration;
  // Translations along the joint frame axes.
  const Vector3d tr(val[kTx], val[kTy], val[kTz]);
  const Vector3d tr_rate = f.B * Vector3d(rate[kTx], rate[kTy], rate[kTz]);
  const Vector3d tr_acc = f.B * Vector3d(acc[kTx], acc[kTy], acc[kTz]);
  const Vector3d o_t = f.o + f.B * tr;  // centre of the rotations
  // Rotations z, x, y: world axis of each and the frame's angular velocity before it.
  Matrix3d R = f.B;
  Vector3d w_frame = f.w_o, alpha_frame = f.alpha_o;
  Vector3d rot_axis[3];
  const int rot_motions[3] = {kRz, kRx, kRy};
  Vector3d axis_dot_bias[3];
  for (int i = 0; i < 3; ++i) {
    const int m = rot_motions[i];
    const Vector3d e = R * axisOf(m);
    rot_axis[i] = e;
    axis_dot_bias[i] = w_frame.cross(e);  // de/dt = (angular velocity of the frame carrying e) x e
    alpha_frame += axis_dot_bias[i] * rate[m] + e * acc[m];
    w_frame += e * rate[m];
    R = R * Eigen::AngleAxisd(val[m], axisOf(m)).toRotationMatrix();
  }
  auto& k = ws.bodies[b];
  k.A_track_body = R * j.A_child_joint.transpose();
  k.r_track = o_t - k.A_track_body * j.p_child;
  k.omega_track = w_frame;
  k.omega_body = k.A_track_body.transpose() * w_frame;
  k.angles = anglesFromRotation(k.A_track_body);

  const Vector3d lever_o = k.r_track - f.o;    // from the joint frame origin on the parent
  const Vector3d lever_rot = k.r_track - o_t;  // from the rotation centre
  // Velocity: v = v_o + w_o x (r - o) + B tdot + sum e_k x (r - o_t) qdot_k.
  Vector3d v = f.v_o + f.w_o.cross(lever_o) + tr_rate;
  for (int i = 0; i < 3; ++i) v += rot_axis[i].cross(lever_rot) * rate[rot_motions[i]];
  k.v_track = v;

  // Jacobian columns: inherited ones get the lever arm; own free motions add theirs.
  if (p >= 0) {
    for (int c : active_[b]) Jv.col(c) += Vector3d(Jw.col(c)).cross(lever_o);  // own columns are still zero
  }
  for (int m = kTx; m <= kTz; ++m)
    if (const int c = index_[b][m]; c >= 0) Jv.col(c) = f.B.col(m);
  for (int i = 0; i < 3; ++i)
    if (const int c = index_[b][rot_motions[i]]; c >= 0) {
      Jw.col(c) = rot_axis[i];
      Jv.col(c) = rot_axis[i].cross(lever_rot);
    }

  // Bias accelerations (all free qddot = 0; prescribed accelerations included).
  const Vector3d v_ot = f.v_o + f.w_o.cross(o_t - f.o) + tr_rate;
  Vector3d a = f.a_o + f.alpha_o.cross(lever_o) + f.w_o.cross(v - f.v_o) + f.w_o.cross(tr_rate) + tr_acc;
  for (int i = 0; i < 3; ++i) {
    const int m = rot_motions[i];
    a += (axis_dot_bias[i].cross(lever_rot) + rot_axis[i].cross(v - v_ot)) * rate[m] +
         rot_axis[i].cross(lever_rot) * acc[m];
  }
  ws.bias_v[b] = a;
  ws.bias_w[b] = alpha_frame;
}

void MultibodyTree::elasticCoordinates(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdot, TreeWorkspace& ws) const {
  // Elastic bodies: their model coordinates (root free joints: the joint coordinates themselves).
  for (size_t e = 0; e < elastic_.size(); ++e) {
    auto& ew = ws.elastic[e];
    for (size_t i = 0; i < ew.coordinates.size(); ++i) {
      ew.q[static_cast<Eigen::Index>(i)] = q[ew.coordinates[i]];
      ew.qdot[static_cast<Eigen::Index>(i)] = qdot[ew.coordinates[i]];
    }
    ew.A = ws.bodies[elastic_[e].body].A_track_body;
    ew.G = angularVelocityMatrix(ew.q.segment<3>(3));
    ew.Q_applied.setZero();
  }
}

void MultibodyTree::accelerations(const std::vector<Wrench>& wrenches, TreeWorkspace& ws,
                                  Eigen::Ref<Eigen::VectorXd> qddot) const {
  ws.M.setZero();
  ws.rhs.setZero();
  for (size_t e = 0; e < elastic_.size(); ++e) addElasticBody(static_cast<int>(e), wrenches[elastic_[e].body], ws);
  for (int b = 0; b < bodyCount(); ++b) {
    if (elastic_of_[b] >= 0) continue;
    const auto& body = bodies_[b];
    const auto& k = ws.bodies[b];
    const Matrix3d J_track = k.A_track_body * body.inertia.asDiagonal() * k.A_track_body.transpose();
    const auto& Jv = ws.Jv[b];
    const auto& Jw = ws.Jw[b];
    const Vector3d f = wrenches[b].force - body.mass * ws.bias_v[b];
    const Vector3d t = wrenches[b].moment - J_track * ws.bias_w[b] - k.omega_track.cross(J_track * k.omega_track);
    const auto& cols = active_[b];
    for (size_t i = 0; i < cols.size(); ++i) {
      const int ci = cols[i];
      const Vector3d vi = Jv.col(ci), wi = Jw.col(ci);
      const Vector3d Jwi = J_track * wi;
      for (size_t l = i; l < cols.size(); ++l) {
        const int ck = cols[l];
        const double mik = body.mass * vi.dot(Jv.col(ck)) + Jwi.dot(Jw.col(ck));
        ws.M(ci, ck) += mik;
        if (ck != ci) ws.M(ck, ci) += mik;
      }
      ws.rhs[ci] += vi.dot(f) + wi.dot(t);
    }
  }
  ws.ldlt.compute(ws.M);
  qddot = ws.ldlt.solve(ws.rhs);
}

void MultibodyTree::addElasticBody(int e, const Wrench& wrench, TreeWorkspace& ws) const {
  const auto& eb = elastic_[e];
  auto& ew = ws.elastic[e];
  ElasticBodyLoads loads;
  loads.gravity_track = ws.gravity_track;
  eb.model->evaluate(ew.q, ew.qdot, loads, ew.body, ew.M, ew.Q);
  // The wrench acts at the frame origin (the body's r_track); its moment turns the frame only.
  ew.Q.head<3>() += wrench.force;
  ew.Q.segment<3>(3) += ew.G.transpose() * (ew.A.transpose() * wrench.moment);
  ew.Q += ew.Q_applied;
  const int n = eb.model->dofs();
  for (int i = 0; i < n; ++i) {
    const int ci = ew.coordinates[static_cast<size_t>(i)];
    ws.rhs[ci] += ew.Q[i];
    for (int l = 0; l < n; ++l) ws.M(ci, ew.coordinates[static_cast<size_t>(l)]) += ew.M(i, l);
  }
}

double MultibodyTree::kineticEnergy(const TreeWorkspace& ws) const {
  double e = 0;
  for (const auto& ew : ws.elastic) e += 0.5 * ew.qdot.dot(ew.M * ew.qdot);
  for (int b = 0; b < bodyCount(); ++b) {
    if (elastic_of_[b] >= 0) continue;
    const auto& k = ws.bodies[b];
    e += 0.5 * bodies_[b].mass * k.v_track.squaredNorm() +
         0.5 * k.omega_body.dot(bodies_[b].inertia.cwiseProduct(k.omega_body));
  }
  return e;
}

Vector3d MultibodyTree::linearMomentum(const TreeWorkspace& ws) const {
  Vector3d p = Vector3d::Zero();
  for (const auto& ew : ws.elastic) p += ew.M.topRows<3>() * ew.qdot;
  for (int b = 0; b < bodyCount(); ++b)
    if (elastic_of_[b] < 0) p += bodies_[b].mass * ws.bodies[b].v_track;
  return p;
}

Vector3d MultibodyTree::angularMomentum(const TreeWorkspace& ws) const {
  Vector3d h = Vector3d::Zero();
  // Elastic body: M's rotation rows are G^T A^T (A S_t x v + A (J omega + I_theta_f wdot)), the angular
  // momentum about the frame origin less r x p (elastic_body.cpp); needs M from accelerations().
  for (const auto& ew : ws.elastic) {
    const Vector3d p = ew.M.topRows<3>() * ew.qdot;
    const Vector3d rows = ew.M.middleRows<3>(3) * ew.qdot;
    h += ew.q.head<3>().cross(p) + ew.A * ew.G.transpose().partialPivLu().solve(rows);
  }
  for (int b = 0; b < bodyCount(); ++b) {
    if (elastic_of_[b] >= 0) continue;
    const auto& k = ws.bodies[b];
    h += k.r_track.cross(bodies_[b].mass * k.v_track) + k.A_track_body * bodies_[b].inertia.cwiseProduct(k.omega_body);
  }
  return h;
}

}  // namespace railflex::mbs
