#pragma once
// The steady rolling equilibrium of a rail vehicle as a square system of equations r(u) = 0
// (docs/methods/equilibrium.md): which state entries are unknowns, which are held, what each one's residual
// is. The solver is core/engine/equilibrium.h.
//
// Steady velocities: bodies on the ground move at the forward speed along the track with the curve's yaw
// rate kappa V, bearings on a wheelset turn at minus its spin (they do not turn with the axle), every other
// joint rate and every modal rate is zero. The unknowns: every position except the wheels' spin angles and
// one along-track position per vehicle (its heaviest body on the ground, where it is "towed"), and except a
// wheelset's lateral position and yaw when the scenario gives either (a deliberate perturbation); the
// wheels' spin rates (free rolling: no rolling moment); the modal coordinates; the force elements' states;
// the track's states. With no traction a vehicle coasts: its along-track acceleration a (the rolling and
// curving resistance over its mass) is one more unknown, whose equation is the towed body's along-track one.
//
// Residuals. The tree's equations M qddot = Q are met by the steady accelerations qddot_s: bodies on the
// ground the centripetal Omega x v plus a along the track, their yaw rate changing by kappa a, a wheel's spin
// by a / r and its bearings by minus that, everything else zero. With g = Q - M qddot_s and E the unknowns'
// directions over the tree coordinates (a body on the ground moves along the axes of its local track
// frame), the residual of a tree unknown is m_j a_j, a = (E^T M E)^-1 E^T g: its acceleration off the
// steady one with the held coordinates held (their equations are left out: whatever holds them carries
// the reaction, and they do not drive the others through the mass matrix), times its own mass (so in
// newtons; zero exactly where its generalized force E^T g vanishes). A first-order state's residual is its
// rate, an inertial rail's its acceleration.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/wheelrail/rail_vehicle_system.h"

namespace railflex::engine {

class Model;

class EquilibriumProblem {
 public:
  // coefficient x state (or state rate, or generalized force) entry.
  struct Term {
    int index = 0;
    double coefficient = 1;
  };
  struct Unknown {
    std::vector<Term> value;       // the state entries u moves: x[index] += coefficient u
    std::vector<Term> rate;        // the entries of its rate (second order: positions; the dynamic relaxation
                                   // moves them by udot), empty for a first-order unknown
    std::vector<Term> force;       // r = sum coefficient g[index], g = Q - M qddot_s over the tree coordinates
    std::vector<Term> residual;    // r = sum coefficient xdot[index] (first-order states, rails)
    double mass = 1;               // the residual per unit acceleration (relaxation, tolerance): kg, kg m^2, 1
    double tolerance = 0;          // |r| at which it counts as settled
    double step_limit = HUGE_VAL;  // largest Newton step
    int vehicle = -1;              // >= 0: this unknown is that vehicle's along-track acceleration [m/s^2]
    std::string name;              // for messages
    std::string unit;              // of the residual
  };

  // The problem at the scenario's given state `x_given` (engine::givenState) at the start time.
  EquilibriumProblem(const Model& model, const Eigen::VectorXd& x_given);

  int size() const { return static_cast<int>(unknowns_.size()); }
  const Unknown& unknown(int j) const { return unknowns_[static_cast<size_t>(j)]; }
  const std::vector<std::string>& held() const { return held_; }
  // Second order: the unknown has a rate (positions), else it is first order.
  bool secondOrder(int j) const { return !unknown(j).rate.empty(); }

  // The state vector for unknowns u (0: the start) and, for the dynamic relaxation, rates udot of the
  // second-order unknowns added to their steady rates (null: the steady rates).
  void toState(const Eigen::VectorXd& u, const Eigen::VectorXd* udot, Eigen::VectorXd& x) const;
  // r(u). False when an entry is not finite or the evaluation failed (NumericalError: the contact or the
  // track had no answer there). `run`: the track's run state (elastic track), null: none. Leaves the
  // evaluation in workspace().
  bool residual(const Eigen::VectorXd& u, const Eigen::VectorXd* udot, Eigen::VectorXd& r,
                const wheelrail::TrackRunState* run);
  // Turns a Jacobian of r into that of the generalized forces (the tree rows E^T g, whose vanishing row is a
  // coordinate nothing restrains; the held coordinates' inertia does not mix into it), with the mass matrix
  // of the last evaluation.
  void toForces(Eigen::MatrixXd& J) const;
  // The residuals of the last evaluation with the tree rows' generalized forces E^T g in place of m a.
  void toForces(Eigen::VectorXd& r) const;
  // Residuals over their tolerances: the largest absolute value (<= 1: settled).
  double worst(const Eigen::VectorXd& r) const;

  // Holds unknown j at its value u_j (folded into the start, removed from the unknowns); u loses entry j.
  void hold(int j, Eigen::VectorXd& u, const std::string& why);

  wheelrail::RailVehicleWorkspace& workspace() { return ws_; }
  long evaluations() const { return evaluations_; }

 private:
  // The vehicles: bodies connected by joints or force elements; each towed at its heaviest body on the
  // ground (its along-track position held, its along-track acceleration an unknown shared by all).
  struct Vehicles {
    std::vector<int> of;     // per body: its vehicle
    std::vector<int> towed;  // per vehicle: the towed body, -1: none on the ground
  };
  Vehicles vehicles() const;
  void addBody(int b, const Model& model, const Vehicles& vehicles, std::vector<Unknown>& coasting);
  // The effective mass along an unknown's force terms, e^T M e (M at the start).
  double massAlong(const std::vector<Term>& force) const;

  const wheelrail::RailVehicleSystem& system_;
  double t_ = 0;
  int n_ = 0;           // tree coordinates
  Eigen::VectorXd x0_;  // the start: given positions, steady rates
  std::vector<Unknown> unknowns_;
  std::vector<std::string> held_;
  Eigen::VectorXd qddot_steady_;                 // the steady accelerations without coasting
  std::vector<Eigen::VectorXd> qddot_coasting_;  // per vehicle: their change per unit along-track acceleration
  Eigen::MatrixXd M0_;                           // the tree's mass matrix at the start (tolerances)
  wheelrail::RailVehicleWorkspace ws_;
  Eigen::VectorXd x_, xdot_, qddot_s_, g_;
  std::vector<int> tree_;   // the unknowns with tree rows (force terms), in the columns of E_
  Eigen::MatrixXd E_, ME_;  // their directions over the tree coordinates and E^T M E
  Eigen::VectorXd forces_;  // E^T g
  long evaluations_ = 0;
};

}  // namespace railflex::engine
