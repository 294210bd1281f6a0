#pragma once
// A tree of rigid bodies in joint coordinates. Generalized coordinates q are the free motions of all
// joints; the generalized speeds are their time derivatives. For every body the tree gives its
// position, orientation, velocities, the Jacobians J_v (3 x n) and J_w (3 x n) with v = J_v qdot,
// w = J_w qdot, and the bias accelerations (dJ/dt qdot plus the prescribed motions' contribution),
// from one recursive pass from the root to the leaves. The equations of motion follow from the
// principle of virtual power (Kane / Lagrange form):
//   M(q) qddot = sum_i J_v,i^T (F_i - m_i a_bias,i) + J_w,i^T (T_i - J_i alpha_bias,i - w_i x J_i w_i),
//   M(q) = sum_i m_i J_v,i^T J_v,i + J_w,i^T J_i J_w,i,
// with F_i, T_i the applied force and moment about the centre of mass in track axes.
// References: T.R. Kane, D.A. Levinson, Dynamics: Theory and Applications (1985), ch. 6;
// R. Featherstone, Rigid Body Dynamics Algorithms (2008), ch. 4 (the same quantities by recursion).
//
// Elastic bodies (floating frame, elastic_body.h): a body may carry an ElasticBodyModel. It must be a
// root body on a free joint with identity frames, so that its six joint coordinates are exactly the
// model's [r, yaw roll pitch]; its nm modal coordinates w are appended to q after all joint
// coordinates. Its mass matrix and quadratic velocity vector come from the model (full coupling);
// its wrench acts at the frame origin (moment on the rigid rotation only) and elastic loads enter as
// generalized forces (ElasticTreeWorkspace::Q_applied, nodal forces). A joint whose parent is elastic
// attaches at an interface of the parent: its frame origin moves with the interface translation
// H_t w and turns with its rotation H_r w (both body axes), so journal deflection moves the child and
// the joint's reaction bends the body. docs/methods/elastic-body.md section "Elastic bodies in the tree".
#include <memory>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/mbs/elastic_body.h"
#include "core/mbs/joint.h"
#include "core/mbs/rigid_body.h"

namespace railflex::mbs {

// An interface of an elastic body: a point of the body and the rigid motion of its node set per unit
// modal coordinate (mass-weighted least-squares fit, elastic_interface.h).
struct ElasticInterface {
  std::string name;
  Eigen::Vector3d point_body = Eigen::Vector3d::Zero();  // [m]
  Eigen::Matrix<double, 3, Eigen::Dynamic> H_t;          // translation per mode [m], body axes
  Eigen::Matrix<double, 3, Eigen::Dynamic> H_r;          // small rotation per mode [rad], body axes
};

// An elastic body of the tree: tree body `body` is moved by `model`.
struct ElasticTreeBody {
  int body = 0;
  std::shared_ptr<const ElasticBodyModel> model;
  std::vector<ElasticInterface> interfaces;  // joints on this body attach at the nearest one
};

// Per elastic body: its coordinates in q, its M and Q and the applied generalized forces.
struct ElasticTreeWorkspace {
  explicit ElasticTreeWorkspace(const ElasticBodyModel& model) : body(model) {}
  ElasticBodyWorkspace body;
  std::vector<int> coordinates;  // index in q of [r, yaw roll pitch, w]
  Eigen::VectorXd q, qdot;       // the model's coordinates and speeds
  Eigen::MatrixXd M;
  Eigen::VectorXd Q;
  Eigen::VectorXd Q_applied;  // generalized applied forces (nodal forces), added by the caller each evaluation
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity(), G = Eigen::Matrix3d::Identity();  // at q
};

// Scratch and results of one evaluation; allocate once per run (makeWorkspace), reuse every step.
struct TreeWorkspace {
  std::vector<BodyKinematics> bodies;
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jv, Jw;
  std::vector<Eigen::Vector3d> bias_v, bias_w;  // accelerations at qddot = 0 (track axes)
  Eigen::MatrixXd M;
  Eigen::VectorXd rhs;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  std::vector<ElasticTreeWorkspace> elastic;                // one per elastic body, in tree order
  Eigen::Vector3d gravity_track = Eigen::Vector3d::Zero();  // acts on every node of the elastic bodies
};

class MultibodyTree {
 public:
  // `joints` holds one joint per body (joint.child); parents must form a tree rooted at the ground.
  // Throws InputError (location: the joint name) for a body without a joint, a cycle, or a bad parent.
  MultibodyTree(std::vector<RigidBodyParams> bodies, std::vector<Joint> joints,
                std::vector<ElasticTreeBody> elastic = {});

  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  int coordinateCount() const { return coordinates_; }
  const std::vector<RigidBodyParams>& bodies() const { return bodies_; }
  const std::vector<Joint>& joints() const { return joints_; }  // in the order of the bodies
  // Index in q of joint `body`'s elementary motion m, or -1 when it is not free.
  int coordinateIndex(int body, JointMotion m) const { return index_[body][m]; }
  const std::vector<ElasticTreeBody>& elasticBodies() const { return elastic_; }
  // Index into elasticBodies() of tree body `body`, or -1 for a rigid body.
  int elasticIndex(int body) const { return elastic_of_[body]; }
  // First index in q of the modal coordinates of elastic body e.
  int modalOffset(int e) const { return modal_offset_[e]; }

  TreeWorkspace makeWorkspace() const;
  void initialState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const;

  // Positions, velocities, Jacobians and bias accelerations of every body.
  void kinematics(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot,
                  TreeWorkspace& ws) const;
  // qddot for the applied wrenches (one per body, track axes, moments about the centre of mass).
  // Requires kinematics() on the same workspace first.
  void accelerations(const std::vector<Wrench>& wrenches, TreeWorkspace& ws, Eigen::Ref<Eigen::VectorXd> qddot) const;

  // Kinetic energy and momenta (for conservation checks); with elastic bodies they need accelerations()
  // on the same workspace first (their mass matrix).
  double kineticEnergy(const TreeWorkspace& ws) const;
  Eigen::Vector3d linearMomentum(const TreeWorkspace& ws) const;
  Eigen::Vector3d angularMomentum(const TreeWorkspace& ws) const;  // about the track origin

 private:
  // kinematics() by phase, joint by joint from the root (multibody_tree.cpp).
  struct JointFrame {                           // the joint frame on the parent (track axes)
    Eigen::Vector3d o, v_o, w_o, a_o, alpha_o;  // origin, its velocity, angular velocity, bias accelerations
    Eigen::Matrix3d B;                          // axes
  };
  struct JointMotions {  // the six elementary motions
    double value[kJointMotions], rate[kJointMotions], acceleration[kJointMotions];
  };
  void jointFrameOnParent(size_t joint, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& qdot, TreeWorkspace& ws, JointFrame& f) const;
  void jointMotions(const Joint& j, double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qdot, JointMotions& motions) const;
  void childKinematics(const Joint& j, const JointFrame& f, const JointMotions& motions, TreeWorkspace& ws) const;
  void elasticCoordinates(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot,
                          TreeWorkspace& ws) const;
  void addElasticBody(int e, const Wrench& wrench, TreeWorkspace& ws) const;
  static int attachmentInterface(ElasticTreeBody& eb, const Eigen::Vector3d& p_body);

  std::vector<RigidBodyParams> bodies_;
  std::vector<Joint> joints_;  // joints_[i] moves body order_[i]
  std::vector<int> order_;     // bodies sorted parents first
  std::vector<std::array<int, kJointMotions>> index_;
  std::vector<std::vector<int>> active_;  // per body: the coordinates that move it (its path to the root)
  int coordinates_ = 0;
  std::vector<ElasticTreeBody> elastic_;
  std::vector<int> elastic_of_;    // per body: index into elastic_ or -1
  std::vector<int> modal_offset_;  // per elastic body
  // Per joint (in joints_ order) on an elastic parent: the interface it attaches at (-1: rigid parent).
  std::vector<int> attach_interface_;
};

// Cardan angles (yaw, roll, pitch) of a rotation A = Rz Rx Ry.
Eigen::Vector3d anglesFromRotation(const Eigen::Matrix3d& A);

}  // namespace railflex::mbs
