#pragma once
// Elastic body in the floating frame of reference (DESIGN.md section 6; Shabana, "Dynamics of
// Multibody Systems", 3rd ed. 2005, ch. 5). Node k of the lumped-mass FE model is at
//   r_k = r + A (rho_k + H_k w)                                         (track frame)
// with r the origin of the body frame, A = A_track_body = Rz(yaw) Rx(roll) Ry(pitch) (rigid_body.h),
// rho_k the undeformed node position and H_k the node's 3 rows of the modal matrix (body frame).
// Generalized coordinates q = [r(3), yaw roll pitch(3), w(nm)], speeds qdot = dq/dt. Lagrange's
// equations with the full inertia coupling give M(q) qddot = Q(q, qdot): the mass matrix depends on
// the angles and on w, Q holds the quadratic velocity vector (centrifugal, Coriolis, gyroscopic),
// modal stiffness and damping, gravity and the nodal forces. The node sums are precomputed into the
// inertia invariants, so one evaluation costs O(nm^2) (plus O(nm) per applied nodal force).
// Geometric (centrifugal) stiffening is included only when the modal data carry it (K_geometric_spin);
// docs/methods/elastic-body.md quantifies the error of leaving it out.
#include <span>
#include <vector>

#include <Eigen/Core>

namespace railflex::mbs {

// The inputs of an elastic body: a lumped-mass FE model reduced to nm modes.
struct ElasticBodyData {
  std::vector<Eigen::Vector3d> rho_body;  // undeformed node positions in the body frame [m]
  Eigen::VectorXd node_mass;              // lumped mass of each node [kg]
  Eigen::MatrixXd H;                      // 3 N x nm modal matrix; rows 3k..3k+2 = node k (x, y, z) [m]
  Eigen::VectorXd omega;                  // natural angular frequency of each mode [rad/s]
  Eigen::VectorXd damping_ratio;          // modal damping, fraction of critical [-]
  // Optional geometric (centrifugal) stiffening: the modal geometric stiffness of the prestress that a
  // unit spin rate about `spin_axis_body` causes (nm x nm, symmetric; empty = not included). The
  // equations then add -(omega . spin_axis)^2 K_geometric_spin w to the modal forces (Wallrapp &
  // Schwertassek 1991: the centrifugal load case only). See docs/methods/elastic-body.md.
  Eigen::MatrixXd K_geometric_spin;
  Eigen::Vector3d spin_axis_body = Eigen::Vector3d::UnitY();  // unit vector (the axle of a wheelset)
};

// Precomputed inertia invariants (all in the body frame). With H_a the row a (= x, y, z) of H_k:
//   m = sum m_k,  I1 = sum m_k rho_k,  I2 = sum m_k H_k  (Shabana's S-bar),
//   I7 = sum m_k rho_k rho_k^T,  P_ab = sum m_k rho_ka H_kb  (1 x nm),
//   S_ab = sum m_k H_ka^T H_kb  (nm x nm, Shabana's S-bar_kl), S_ba = S_ab^T.
// Every node sum in the equations of motion is a combination of these.
struct ElasticBodyInvariants {
  double mass = 0;
  Eigen::Vector3d I1 = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, Eigen::Dynamic> I2;
  Eigen::Matrix3d I7 = Eigen::Matrix3d::Zero();
  Eigen::MatrixXd P;  // 9 x nm, row 3a + b = P_ab
  // Index c = x, y, z names the pair (a, b) = (c+1, c+2) cyclic: (y, z), (z, x), (x, y).
  Eigen::MatrixXd S_diag[3];                    // S_xx, S_yy, S_zz
  Eigen::MatrixXd S_sym[3];                     // S_ab + S_ba: S_yz + S_zy, S_zx + S_xz, S_xy + S_yx
  Eigen::MatrixXd D[3];                         // S_ab - S_ba (skew): S_yz - S_zy, S_zx - S_xz, S_xy - S_yx
  Eigen::Matrix<double, 3, Eigen::Dynamic> I4;  // sum m_k skew(rho_k) H_k (rows a: P_bc - P_cb, cyclic)
  Eigen::MatrixXd M_ff;                         // sum m_k H_k^T H_k = S_xx + S_yy + S_zz
  // The same data laid out for few, large matrix-vector products per evaluation.
  Eigen::MatrixXd S_stack;  // 9 nm x nm: S_diag[0..2], S_sym[0..2], D[0..2]
  Eigen::MatrixXd D_stack;  // 3 nm x nm: D[0..2]
};

// A force applied at node `node`, in track axes [N].
struct NodalForce {
  int node = 0;
  Eigen::Vector3d force_track = Eigen::Vector3d::Zero();
};

struct ElasticBodyLoads {
  Eigen::Vector3d gravity_track = Eigen::Vector3d::Zero();  // uniform field acting on all nodes [m/s^2]
  std::span<const NodalForce> nodal_forces;
};

class ElasticBodyWorkspace;

// Immutable elastic body: invariants, modal stiffness and damping. Throws InputError for
// inconsistent data (sizes, non-positive masses, modes that are not M-orthogonal, ...).
class ElasticBodyModel {
 public:
  explicit ElasticBodyModel(ElasticBodyData data);

  int dofs() const { return 6 + modes(); }
  int modes() const { return static_cast<int>(data_.H.cols()); }
  int nodes() const { return static_cast<int>(data_.rho_body.size()); }
  const ElasticBodyData& data() const { return data_; }
  const ElasticBodyInvariants& invariants() const { return inv_; }
  const Eigen::VectorXd& modalStiffness() const { return k_modal_; }  // omega_i^2 mu_i (mu_i: modal mass)
  const Eigen::VectorXd& modalDamping() const { return d_modal_; }    // 2 zeta_i omega_i mu_i

  // Mass matrix M(q) and right-hand side Q(q, qdot) of M qddot = Q. M and Q must be sized dofs().
  // No allocation: all temporaries live in the workspace.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot,
                const ElasticBodyLoads& loads, ElasticBodyWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> M,
                Eigen::Ref<Eigen::VectorXd> Q) const;

  // Generalized force of a force f (track axes) at node k, added to Q (O(nm)).
  void addNodalForce(const Eigen::Ref<const Eigen::VectorXd>& q, int node, const Eigen::Vector3d& f_track,
                     Eigen::Ref<Eigen::VectorXd> Q) const;
  // The same with A = A_track_body and G = angularVelocityMatrix(angles) already at hand; w = q.tail(modes()).
  void addNodalForce(const Eigen::Matrix3d& A, const Eigen::Matrix3d& G, const Eigen::Ref<const Eigen::VectorXd>& w,
                     int node, const Eigen::Vector3d& f_track, Eigen::Ref<Eigen::VectorXd> Q) const {
    applyNodalForce(A, G, w, node, f_track, Q);
  }

  // Energies for output and checks: kinetic 1/2 qdot^T M qdot needs M; strain energy 1/2 w^T K w.
  double strainEnergy(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  void applyNodalForce(const Eigen::Matrix3d& A, const Eigen::Matrix3d& G, const Eigen::Ref<const Eigen::VectorXd>& w,
                       int node, const Eigen::Vector3d& f_track, Eigen::Ref<Eigen::VectorXd> Q) const;

  ElasticBodyData data_;
  ElasticBodyInvariants inv_;
  Eigen::VectorXd k_modal_;
  Eigen::VectorXd d_modal_;
};

// Preallocated temporaries of one evaluation (one per thread).
class ElasticBodyWorkspace {
 public:
  explicit ElasticBodyWorkspace(const ElasticBodyModel& model);

 private:
  friend class ElasticBodyModel;
  Eigen::VectorXd S_w;                                 // S_stack w: S_aa w, S_sym w, D w (9 nm)
  Eigen::VectorXd D_wd;                                // D_stack wdot (3 nm)
  Eigen::Matrix<double, 9, 1> P_w;                     // P_ab w
  Eigen::Matrix<double, 9, 1> P_wd;                    // P_ab wdot
  Eigen::Matrix<double, 3, Eigen::Dynamic> I_theta_f;  // sum m_k skew(u_k) H_k at the current w
};

// Kinematics of one node for output.
struct NodeKinematics {
  Eigen::Vector3d position_track;             // r_k [m]
  Eigen::Vector3d velocity_track;             // dr_k/dt [m/s]
  Eigen::Vector3d elastic_displacement_body;  // H_k w [m]
};

NodeKinematics nodeKinematics(const ElasticBodyModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qdot, int node);

// Body-frame angular velocity omega = G(angles) * angle rates, and the velocity-dependent part of the
// angular acceleration, dG/dt * angle rates (Cardan sequence of rigid_body.h).
Eigen::Matrix3d angularVelocityMatrix(const Eigen::Vector3d& yaw_roll_pitch);
Eigen::Vector3d angularAccelerationFromRates(const Eigen::Vector3d& yaw_roll_pitch, const Eigen::Vector3d& rates);

}  // namespace railflex::mbs
