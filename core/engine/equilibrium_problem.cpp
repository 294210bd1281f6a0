#include "core/engine/equilibrium_problem.h"

#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/engine/model.h"

namespace railflex::engine {

namespace {

// When a residual counts as settled (docs/methods/equilibrium.md): a generalized force of 1e-5 m/s^2 times
// the coordinate's mass (0.015 N on a 1.5 t wheelset, 2e-5 N m on an axle box about its axle), a first-order
// rate of 1e-9 m/s (1e-4 N in a 1e5 N s/m damper).
constexpr double kAccelerationTolerance = 1e-5;  // [m/s^2, rad/s^2, modal]
constexpr double kRateTolerance = 1e-9;          // [state units / s]
// Largest Newton step of a position [m, rad], a spin rate [rad/s] and a coasting acceleration [m/s^2]: the
// contact approaches are ~0.1 mm, a suspension settles by millimetres to centimetres; longer ways take
// several iterations.
constexpr double kPositionStepLimit = 0.02;
constexpr double kSpinStepLimit = 1.0;
constexpr double kAccelerationStepLimit = 1.0;

bool isIdentity(const Eigen::Matrix3d& A) {
  return (A - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12;
}

const mbs::Joint& jointOf(const mbs::MultibodyTree& tree, int b) {
  for (const auto& j : tree.joints())
    if (j.child == b) return j;
  throw SystemError(fmt::format("equilibrium: body {} has no joint", b));
}

// A body on a free joint to the ground with the ground's axes: it moves in the local track frame.
bool onGround(const mbs::MultibodyTree& tree, int b) {
  const auto& j = jointOf(tree, b);
  if (j.parent >= 0 || !isIdentity(j.A_parent_joint)) return false;
  for (int m = 0; m < mbs::kJointMotions; ++m)
    if (tree.coordinateIndex(b, static_cast<mbs::JointMotion>(m)) < 0) return false;
  return true;
}

int wheelsetOf(const wheelrail::RailVehicleSystem& system, int b) {
  for (size_t i = 0; i < system.wheelsets().size(); ++i)
    if (system.wheelsets()[i].body == b) return static_cast<int>(i);
  return -1;
}

}  // namespace

EquilibriumProblem::EquilibriumProblem(const Model& model, const Eigen::VectorXd& x_given)
    : system_(model.system()),
      t_(model.startTime()),
      n_(model.system().tree().coordinateCount()),
      x0_(x_given),
      ws_(model.system().makeWorkspace()) {
  xdot_ = Eigen::VectorXd::Zero(system_.stateSize());
  // The bodies' places and the mass matrix at the given state.
  system_.derivative(t_, x0_, xdot_, ws_);
  M0_ = ws_.mbs.tree.M;
  qddot_steady_ = Eigen::VectorXd::Zero(n_);
  const auto& tree = system_.tree();
  const auto vehicles = this->vehicles();
  qddot_coasting_.assign(vehicles.towed.size(), Eigen::VectorXd::Zero(n_));
  std::vector<Unknown> coasting(vehicles.towed.size());
  // Parents before children: a bearing's steady rate is its wheelset's spin.
  std::vector<bool> done(static_cast<size_t>(tree.bodyCount()), false);
  for (int pass = 0; pass < tree.bodyCount(); ++pass)
    for (const auto& j : tree.joints())
      if (!done[static_cast<size_t>(j.child)] && (j.parent < 0 || done[static_cast<size_t>(j.parent)])) {
        addBody(j.child, model, vehicles, coasting);
        done[static_cast<size_t>(j.child)] = true;
      }
  for (size_t v = 0; v < vehicles.towed.size(); ++v)
    if (vehicles.towed[v] >= 0) {
      Unknown& a = coasting[v];
      a.vehicle = static_cast<int>(v);
      a.mass = massAlong(a.force);
      a.tolerance = kAccelerationTolerance * a.mass;
      a.step_limit = kAccelerationStepLimit;
      a.name = fmt::format("along-track acceleration of the vehicle of {} (coasting)",
                           tree.bodies()[static_cast<size_t>(vehicles.towed[v])].name);
      a.unit = "N";
      unknowns_.push_back(a);
    }
  for (size_t e = 0; e < tree.elasticBodies().size(); ++e) {
    const int offset = tree.modalOffset(static_cast<int>(e));
    for (int k = 0; k < tree.elasticBodies()[e].model->modes(); ++k) {
      const int i = offset + k;
      x0_[n_ + i] = 0;
      Unknown u;
      u.value = {{i, 1.0}};
      u.rate = {{n_ + i, 1.0}};
      u.force = {{i, 1.0}};
      u.mass = massAlong(u.force);
      u.tolerance = kAccelerationTolerance * u.mass;
      u.name = model.stateEntryName(i);
      u.unit = "(modal force)";
      unknowns_.push_back(u);
    }
  }
  auto firstOrder = [&](int i, double step_limit, std::string unit) {
    Unknown u;
    u.value = {{i, 1.0}};
    u.residual = {{i, 1.0}};
    u.tolerance = kRateTolerance;
    u.step_limit = step_limit;
    u.name = model.stateEntryName(i);
    u.unit = std::move(unit);
    unknowns_.push_back(u);
  };
  for (const auto& slot : system_.forceElements())
    for (int k = 0; k < slot.element->stateSize(); ++k) firstOrder(slot.state_offset + k, HUGE_VAL, "/s");
  const int offset = system_.trackStateOffset(), states = system_.trackModel().stateSize();
  if (system_.trackModel().secondOrderStates()) {  // [displacements, rates]: the displacements for no acceleration
    for (int k = 0; k < states / 2; ++k) {
      const int i = offset + k, rate = offset + states / 2 + k;
      x0_[rate] = 0;
      Unknown u;
      u.value = {{i, 1.0}};
      u.rate = {{rate, 1.0}};
      u.residual = {{rate, 1.0}};
      u.tolerance = kAccelerationTolerance;
      u.step_limit = kPositionStepLimit;
      u.name = model.stateEntryName(i);
      u.unit = "m/s^2";
      unknowns_.push_back(u);
    }
  } else {  // first order (the massless rail): no rate
    for (int k = 0; k < states; ++k) firstOrder(offset + k, kPositionStepLimit, "m/s");
  }
  x_ = x0_;
}

double EquilibriumProblem::massAlong(const std::vector<Term>& force) const {
  double m = 0;
  for (const auto& a : force)
    for (const auto& b : force) m += a.coefficient * b.coefficient * M0_(a.index, b.index);
  return m > 0 ? m : 1.0;
}

// Vehicles: bodies connected by joints or force elements (union-find); each is towed at its heaviest body on
// the ground.
EquilibriumProblem::Vehicles EquilibriumProblem::vehicles() const {
  const auto& tree = system_.tree();
  const int count = tree.bodyCount();
  std::vector<int> root(static_cast<size_t>(count));
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int b) {
    while (root[static_cast<size_t>(b)] != b) b = root[static_cast<size_t>(b)];
    return b;
  };
  auto join = [&](int a, int b) {
    if (a >= 0 && b >= 0) root[static_cast<size_t>(find(a))] = find(b);
  };
  for (const auto& j : tree.joints()) join(j.child, j.parent);
  for (const auto& slot : system_.forceElements()) join(slot.body_a, slot.body_b);
  Vehicles v;
  std::vector<int> number(static_cast<size_t>(count), -1);
  for (int b = 0; b < count; ++b) {
    int& k = number[static_cast<size_t>(find(b))];
    if (k < 0) {
      k = static_cast<int>(v.towed.size());
      v.towed.push_back(-1);
    }
    v.of.push_back(k);
  }
  for (int b = 0; b < count; ++b) {
    if (!onGround(tree, b)) continue;
    int& h = v.towed[static_cast<size_t>(v.of[static_cast<size_t>(b)])];
    if (h < 0 || tree.bodies()[static_cast<size_t>(b)].mass > tree.bodies()[static_cast<size_t>(h)].mass) h = b;
  }
  return v;
}

void EquilibriumProblem::addBody(int b, const Model& model, const Vehicles& vehicles, std::vector<Unknown>& coasting) {
  const auto& tree = system_.tree();
  const int n = n_;
  const mbs::Joint& joint = jointOf(tree, b);
  const std::string& name = tree.bodies()[static_cast<size_t>(b)].name;
  const int wheelset = wheelsetOf(system_, b);
  const int vehicle = vehicles.of[static_cast<size_t>(b)];
  Eigen::VectorXd& coast = qddot_coasting_[static_cast<size_t>(vehicle)];
  const bool towed = vehicles.towed[static_cast<size_t>(vehicle)] == b;
  auto index = [&](mbs::JointMotion m) { return tree.coordinateIndex(b, m); };
  auto push = [&](Unknown u, double step_limit, std::string unknown_name, std::string unit) {
    u.mass = massAlong(u.force);
    u.tolerance = kAccelerationTolerance * u.mass;
    u.step_limit = step_limit;
    u.name = std::move(unknown_name);
    u.unit = std::move(unit);
    unknowns_.push_back(std::move(u));
  };
  auto coordinate = [&](mbs::JointMotion m) {
    const int k = index(m);
    if (k < 0) return;
    Unknown u;
    u.value = {{k, 1.0}};
    u.rate = {{n + k, 1.0}};
    u.force = {{k, 1.0}};
    push(u, kPositionStepLimit, model.stateEntryName(k), m <= mbs::kTz ? "N" : "N m");
  };
  auto hold = [&](mbs::JointMotion m, const std::string& why) {
    if (index(m) >= 0) held_.push_back(fmt::format("{}: {}", model.stateEntryName(index(m)), why));
  };

  if (onGround(tree, b)) {
    // Moves in its local track frame at its s.
    const auto& k = ws_.mbs.tree.bodies[static_cast<size_t>(b)];
    double guess = wheelset >= 0 ? system_.wheelsets()[static_cast<size_t>(wheelset)].s0 : k.r_track.x();
    if (wheelset < 0) {  // the nearest wheelset's s (a vehicle's bodies are within metres of its wheelsets)
      double best = HUGE_VAL;
      for (size_t i = 0; i < system_.wheelsets().size(); ++i) {
        const auto& w = ws_.mbs.tree.bodies[static_cast<size_t>(system_.wheelsets()[i].body)];
        const double d = (w.r_track - k.r_track).head<2>().norm();
        if (d < best) best = d, guess = ws_.frames[i].frame.s;
      }
    }
    const auto frame = system_.trackFrame(system_.project(k.r_track, guess));
    const int t[3] = {index(mbs::kTx), index(mbs::kTy), index(mbs::kTz)};
    const double speed = model.scenario().simulation.speed;
    if (wheelset < 0) {
      // Steady: forward speed along the track, the curve's yaw rate, nothing else. (A wheelset keeps the
      // builder's rates: forward speed, its initial vy and yaw rate, the pure-rolling spin as the first guess.)
      const Eigen::Vector3d v = frame.A_inertial_local * Eigen::Vector3d(speed, 0, 0);
      for (int a = 0; a < 3; ++a) x0_[n + t[a]] = v[a];
      x0_[n + index(mbs::kRz)] = frame.curvature * speed;
      x0_[n + index(mbs::kRx)] = 0;
      x0_[n + index(mbs::kRy)] = 0;
    }
    // Steady accelerations: centripetal, and the coasting vehicle's a along the track, its yaw rate kappa V
    // slowing with V.
    const Eigen::Vector3d v(x0_[n + t[0]], x0_[n + t[1]], x0_[n + t[2]]);
    const Eigen::Vector3d centripetal = Eigen::Vector3d(0, 0, frame.curvature * speed).cross(v);
    const Eigen::Vector3d along = frame.A_inertial_local.col(0);
    for (int a = 0; a < 3; ++a) {
      qddot_steady_[t[a]] = centripetal[a];
      coast[t[a]] = along[a];
    }
    coast[index(mbs::kRz)] = frame.curvature;
    bool perturbed = false;
    if (wheelset >= 0) {
      const auto& initial = model.scenario().wheelsets[static_cast<size_t>(wheelset)].initial;
      perturbed = initial.y != 0 || initial.yaw != 0;
    }
    static constexpr const char* kAxes[] = {"along-track", "lateral", "vertical"};
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d e = frame.A_inertial_local.col(axis);
      Unknown u;
      for (int a = 0; a < 3; ++a) {
        u.value.push_back({t[a], e[a]});
        u.rate.push_back({n + t[a], e[a]});
        u.force.push_back({t[a], e[a]});
      }
      if (axis == 0 && towed) {
        // Held; its along-track equation is the residual of the vehicle's coasting acceleration.
        held_.push_back(fmt::format("{} along-track position: the vehicle is towed there", name));
        coasting[static_cast<size_t>(vehicle)].force = u.force;
        continue;
      }
      if (axis == 1 && perturbed) {
        held_.push_back(fmt::format("{} lateral position: the scenario's initial y / yaw", name));
        continue;
      }
      push(u, kPositionStepLimit, fmt::format("{} {} position (track axes)", name, kAxes[axis]), "N");
    }
    if (perturbed)
      hold(mbs::kRz, "the scenario's initial y / yaw");
    else
      coordinate(mbs::kRz);
    coordinate(mbs::kRx);
    if (wheelset < 0) {
      coordinate(mbs::kRy);
      return;
    }
    // A wheelset: its spin angle is held, its spin rate solved (free rolling: no rolling moment), the
    // bearings on it following at minus the spin.
    const int pitch = index(mbs::kRy);
    hold(mbs::kRy, "spin angle");
    const double rolling_radius = speed / x0_[n + pitch];  // the builder's pure-rolling spin
    if (std::isfinite(rolling_radius)) coast[pitch] = 1.0 / rolling_radius;
    Unknown spin;
    spin.value.push_back({n + pitch, 1.0});
    for (const auto& j : tree.joints()) {
      const int bearing = tree.coordinateIndex(j.child, mbs::kRy);
      if (j.parent == b && bearing >= 0 && isIdentity(j.A_parent_joint)) spin.value.push_back({n + bearing, -1.0});
    }
    spin.force.push_back({pitch, 1.0});
    push(spin, kSpinStepLimit, model.stateEntryName(n + pitch), "N m");
    return;
  }
  if (joint.parent < 0) {
    // A joint to the ground in its own coordinates (a test rig): its rates as given, tx held (along track).
    hold(mbs::kTx, "along-track position (joint to the ground)");
    for (auto m : {mbs::kTy, mbs::kTz, mbs::kRz, mbs::kRx, mbs::kRy}) coordinate(m);
    return;
  }
  // A joint between bodies: steady relative rates are zero, except a bearing on a wheelset (free about the
  // axle), which turns at minus the axle's spin so that the child does not turn with it (and slows with it).
  const int parent_spin = tree.coordinateIndex(joint.parent, mbs::kRy);
  for (int m = 0; m < mbs::kJointMotions; ++m) {
    const int k = index(static_cast<mbs::JointMotion>(m));
    if (k < 0) continue;
    x0_[n + k] = 0;
    if (m == mbs::kRy && wheelsetOf(system_, joint.parent) >= 0 && parent_spin >= 0 &&
        isIdentity(joint.A_parent_joint)) {
      x0_[n + k] = -x0_[n + parent_spin];
      coast[k] = -qddot_coasting_[static_cast<size_t>(vehicle)][parent_spin];
    }
    coordinate(static_cast<mbs::JointMotion>(m));
  }
}

void EquilibriumProblem::toState(const Eigen::VectorXd& u, const Eigen::VectorXd* udot, Eigen::VectorXd& x) const {
  x = x0_;
  for (size_t j = 0; j < unknowns_.size(); ++j) {
    const auto& k = unknowns_[j];
    const double value = u[static_cast<Eigen::Index>(j)];
    for (const auto& term : k.value) x[term.index] += term.coefficient * value;
    if (!udot) continue;
    const double rate = (*udot)[static_cast<Eigen::Index>(j)];
    for (const auto& term : k.rate) x[term.index] += term.coefficient * rate;
  }
}

bool EquilibriumProblem::residual(const Eigen::VectorXd& u, const Eigen::VectorXd* udot, Eigen::VectorXd& r,
                                  const wheelrail::TrackRunState* run) {
  toState(u, udot, x_);
  ++evaluations_;
  // A pure function of u: no warm start from the previous evaluation.
  ws_.clearCaches();
  try {
    system_.derivative(t_, x_, xdot_, ws_, run);
  } catch (const NumericalError&) {
    return false;
  }
  // g = Q - M qddot_s = M (qddot - qddot_s), with the steady accelerations of the coasting vehicles.
  qddot_s_ = qddot_steady_;
  for (size_t j = 0; j < unknowns_.size(); ++j)
    if (unknowns_[j].vehicle >= 0)
      qddot_s_ += u[static_cast<Eigen::Index>(j)] * qddot_coasting_[static_cast<size_t>(unknowns_[j].vehicle)];
  qddot_s_ = xdot_.segment(n_, n_) - qddot_s_;
  g_.noalias() = ws_.mbs.tree.M * qddot_s_;
  // The tree unknowns' accelerations with the held coordinates held: a_E = (E^T M E)^-1 E^T g over their
  // directions E (the columns of their force terms); residual m_j a_E,j (a force, tolerance 1e-5 m_j).
  tree_.clear();
  for (size_t j = 0; j < unknowns_.size(); ++j)
    if (!unknowns_[j].force.empty()) tree_.push_back(static_cast<int>(j));
  const int m = static_cast<int>(tree_.size());
  E_.setZero(n_, m);
  for (int c = 0; c < m; ++c)
    for (const auto& term : unknowns_[static_cast<size_t>(tree_[static_cast<size_t>(c)])].force)
      E_(term.index, c) += term.coefficient;
  ME_.noalias() = E_.transpose() * ws_.mbs.tree.M * E_;
  forces_.noalias() = E_.transpose() * g_;
  const Eigen::VectorXd a = ME_.ldlt().solve(forces_);
  r.resize(size());
  for (size_t j = 0; j < unknowns_.size(); ++j) {
    const auto& k = unknowns_[j];
    double value = 0;
    for (const auto& term : k.residual) value += term.coefficient * xdot_[term.index];
    if (!std::isfinite(value)) return false;
    r[static_cast<Eigen::Index>(j)] = value;
  }
  for (int c = 0; c < m; ++c) {
    const int j = tree_[static_cast<size_t>(c)];
    if (!std::isfinite(a[c])) return false;
    r[j] = unknown(j).mass * a[c];
  }
  return true;
}

void EquilibriumProblem::toForces(Eigen::VectorXd& r) const {
  for (size_t c = 0; c < tree_.size(); ++c) r[tree_[c]] = forces_[static_cast<Eigen::Index>(c)];
}

void EquilibriumProblem::toForces(Eigen::MatrixXd& J) const {
  // Tree rows: E^T g = M_E a_E = M_E diag(1/m) r (M_E of the last evaluation).
  const int m = static_cast<int>(tree_.size());
  Eigen::MatrixXd rows(m, J.cols());
  for (int c = 0; c < m; ++c)
    rows.row(c) = J.row(tree_[static_cast<size_t>(c)]) / unknown(tree_[static_cast<size_t>(c)]).mass;
  rows = ME_ * rows;
  for (int c = 0; c < m; ++c) J.row(tree_[static_cast<size_t>(c)]) = rows.row(c);
}

double EquilibriumProblem::worst(const Eigen::VectorXd& r) const {
  double w = 0;
  for (int j = 0; j < size(); ++j) w = std::max(w, std::abs(r[j]) / unknown(j).tolerance);
  return w;
}

void EquilibriumProblem::hold(int j, Eigen::VectorXd& u, const std::string& why) {
  for (const auto& term : unknown(j).value) x0_[term.index] += term.coefficient * u[j];
  if (unknown(j).vehicle >= 0)  // (a coasting acceleration is never held: its row is the towed body's)
    qddot_steady_ += u[j] * qddot_coasting_[static_cast<size_t>(unknown(j).vehicle)];
  held_.push_back(fmt::format("{}: {}", unknown(j).name, why));
  unknowns_.erase(unknowns_.begin() + j);
  Eigen::VectorXd rest(u.size() - 1);
  rest << u.head(j), u.tail(u.size() - j - 1);
  u = rest;
}

}  // namespace railflex::engine
