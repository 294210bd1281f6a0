#include "core/engine/equilibrium.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <numeric>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "core/base/error.h"
#include "core/engine/equilibrium_problem.h"
#include "core/engine/model.h"
#include "core/engine/state.h"
#include "core/solver/fd_jacobian.h"
#include "core/solver/integrator.h"

namespace railflex::engine {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kLineSearchHalvings = 30;
// Dynamic relaxation: pseudo-time in chunks, a Newton attempt after each.
constexpr double kRelaxationChunk = 0.25;  // [s]
constexpr int kTrackUpdates = 20;
// An unknown is unrestrained when moving any unknown by this (in its unit: m, rad, rad/s ...) changes its
// residual by less than its tolerance; held when its residual is within kIndifference tolerances.
constexpr double kRestraintProbe = 1e-3;
constexpr double kIndifference = 1e3;

class Solver {
 public:
  Solver(const Model& model, EquilibriumProblem& p, Monitor& monitor, EquilibriumReport& report,
         const EquilibriumOptions& options)
      : model_(model), p_(p), monitor_(monitor), report_(report), options_(options) {
    progress_.phase = RunPhase::Equilibrium;
    progress_.start_time = progress_.time = model.startTime();
    progress_.end_time = model.endTime();
  }

  const wheelrail::TrackRunState* run = nullptr;

  bool stopped() {
    monitor_.waitWhilePaused();
    if (monitor_.stopRequested()) report_.cancelled = true;
    return report_.cancelled;
  }

  void reportProgress(double worst) {
    progress_.equilibrium_iterations = report_.newton_iterations;
    progress_.equilibrium_residual = worst;
    progress_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    monitor_.onProgress(progress_);
  }

  // The Jacobian dr/du at u (r = r(u) given).
  bool jacobian(const VectorXd& u, const VectorXd& r, MatrixXd& J) {
    if (fd_.size() != p_.size()) fd_ = solver::FdJacobian(solver::SparsityPattern::dense(p_.size()), 1.0);
    const bool ok = fd_.evaluate(u, r, [this](const VectorXd& u_p, const VectorXd&, VectorXd& r_p) {
      return p_.residual(u_p, nullptr, r_p, run);
    });
    if (ok) fd_.toDense(J);
    return ok;
  }

  // Unknowns whose residual no unknown moves (moving any unknown by 1e-3 of its unit, a millimetre, a
  // milliradian, changes it by less than its tolerance): nothing restrains them at rest. Held at their given
  // values when what drives them is small (within 1000 tolerances: a friction damper's bristle, which carries
  // any load when stuck so that the equilibrium is not unique; an axle box free about the axle with a
  // residual torque of second order); an error when it is not (a body nothing carries). True when the
  // unknowns changed.
  bool holdUnrestrained(VectorXd& u, VectorXd r, MatrixXd J) {
    // The rows of the generalized forces (an acceleration mixes the others' forces in through the mass
    // matrix: an axle box on an elastic wheelset's journal).
    if (!p_.residual(u, nullptr, r, run)) return false;
    p_.toForces(r);
    p_.toForces(J);
    bool changed = false;
    for (int j = p_.size() - 1; j >= 0; --j) {
      const auto& k = p_.unknown(j);
      if (kRestraintProbe * J.row(j).cwiseAbs().maxCoeff() > k.tolerance) continue;
      if (std::abs(r[j]) > kIndifference * k.tolerance)
        throw NumericalError(
            model_.startTime(), "static equilibrium",
            fmt::format("nothing restrains {}: its residual is {:.4g} {} whatever the positions (a body nothing "
                        "carries, or carries less than its weight; a wheel off its rail?). Check the scenario, or "
                        "start from its own state with simulation.initial_state \"given\"",
                        k.name, r[j], k.unit));
      p_.hold(j, u, fmt::format("nothing restrains it at rest (residual {:.2g} {}), kept as given", r[j], k.unit));
      changed = true;
    }
    return changed;
  }

  double merit(const VectorXd& r) const {
    double phi = 0;
    for (int j = 0; j < p_.size(); ++j) phi += std::pow(r[j] / p_.unknown(j).tolerance, 2);
    return 0.5 * phi;
  }

  // Newton's method from u; r is r(u) on return. True when settled.
  bool newton(VectorXd& u, VectorXd& r, int iterations) {
    if (!p_.residual(u, nullptr, r, run)) return false;
    MatrixXd J;
    VectorXd u_try, r_try;
    for (int it = 0;; ++it) {
      const double worst = p_.worst(r);
      reportProgress(worst);
      if (worst <= 1) return true;
      if (it >= iterations || stopped()) return false;
      if (!jacobian(u, r, J)) return false;
      if (holdUnrestrained(u, r, J)) {
        if (!p_.residual(u, nullptr, r, run)) return false;
        continue;
      }
      // The step of the scaled system (rows over their tolerances); rank-deficient: the least-norm one.
      const int m = p_.size();
      VectorXd w(m);
      for (int j = 0; j < m; ++j) w[j] = 1.0 / p_.unknown(j).tolerance;
      const MatrixXd A = w.asDiagonal() * J;
      const VectorXd b = -(w.asDiagonal() * r);
      Eigen::ColPivHouseholderQR<MatrixXd> qr(A);
      VectorXd delta = qr.rank() == m ? VectorXd(qr.solve(b)) : VectorXd(A.completeOrthogonalDecomposition().solve(b));
      double scale = 1;
      for (int j = 0; j < m; ++j)
        scale = std::min(scale, p_.unknown(j).step_limit / std::max(std::abs(delta[j]), 1e-300));
      delta *= scale;
      const double phi = merit(r);
      double lambda = 1;
      bool accepted = false;
      for (int k = 0; k < kLineSearchHalvings && !accepted; ++k, lambda *= 0.5) {
        u_try = u + lambda * delta;
        accepted = p_.residual(u_try, nullptr, r_try, run) && merit(r_try) <= (1 - 1e-4 * lambda) * phi;
      }
      if (!accepted) {
        p_.residual(u, nullptr, r, run);
        return false;
      }
      u = u_try;
      r = r_try;
      ++report_.newton_iterations;
    }
  }

  // Dynamic relaxation: the second-order unknowns move with their accelerations (the residuals at the steady
  // velocities plus the unknowns' own rates: the vehicle's true motion about the steady one, its dampers and
  // creep forces included) and an artificial damping that critically damps each on its own stiffness
  // (-dr_j/du_j); first-order unknowns follow their rates. Integrated (CVODE BDF) in chunks of pseudo-time,
  // Newton after each; true when settled.
  bool relax(VectorXd& u, VectorXd& r) {
    const int n = p_.size();
    MatrixXd J;
    if (!p_.residual(u, nullptr, r, run) || !jacobian(u, r, J)) return false;
    VectorXd damping(n);
    for (int j = 0; j < n; ++j)
      damping[j] = 2 * std::sqrt(std::max(-J(j, j) / p_.unknown(j).mass, 0.0)) + 4 * std::numbers::pi;
    auto velocities = std::make_shared<VectorXd>(VectorXd::Zero(n));
    auto rates = std::make_shared<VectorXd>(n);
    bool failed = false;
    auto rhs = [&, velocities, rates](double, const Eigen::Ref<const VectorXd>& y, Eigen::Ref<VectorXd> ydot) {
      const VectorXd position = y.head(n);
      *velocities = y.tail(n);
      if (!p_.residual(position, velocities.get(), *rates, run)) {
        failed = true;
        ydot.setZero();
        return;
      }
      for (int j = 0; j < n; ++j) {
        const double acceleration = (*rates)[j] / p_.unknown(j).mass;  // fictitious diagonal masses
        if (p_.secondOrder(j)) {
          ydot[j] = y[n + j];
          ydot[n + j] = acceleration - damping[j] * y[n + j];
        } else {
          ydot[j] = acceleration;
          ydot[n + j] = -y[n + j];  // unused rate
        }
      }
    };
    VectorXd y0 = VectorXd::Zero(2 * n);
    y0.head(n) = u;
    solver::IntegratorSettings settings{"cvode_bdf", 1e-6, 1e-10, kRelaxationChunk, options_.relaxation_time};
    auto integrator = solver::makeIntegrator(2 * n, rhs, settings, 0.0, y0);
    VectorXd y;
    for (double until = kRelaxationChunk; until <= options_.relaxation_time + 1e-9; until += kRelaxationChunk) {
      try {
        while (integrator->time() < until && !failed) {
          if (stopped()) return false;
          integrator->step();
        }
      } catch (const NumericalError&) {
        failed = true;
      }
      if (failed) return false;
      integrator->interpolate(until, y);
      report_.relaxation_time = until;
      u = y.head(n);
      VectorXd u_newton = u;
      if (newton(u_newton, r, options_.relaxation_newton_iterations)) {
        u = u_newton;
        return true;
      }
      if (report_.cancelled || p_.size() != n) return false;  // (unknowns held by Newton: start again)
    }
    p_.residual(u, nullptr, r, run);
    return false;
  }

  bool settle(VectorXd& u, VectorXd& r) {
    if (newton(u, r, options_.newton_iterations)) return true;
    if (report_.cancelled) return false;
    report_.method = "relaxation + newton";
    for (int attempt = 0; attempt < 3; ++attempt) {
      if (relax(u, r)) return true;
      if (report_.cancelled) return false;
    }
    return false;
  }

 private:
  const Model& model_;
  EquilibriumProblem& p_;
  Monitor& monitor_;
  EquilibriumReport& report_;
  const EquilibriumOptions& options_;
  solver::FdJacobian fd_;
  Progress progress_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

// What did not settle, worst first.
std::string unsettled(const EquilibriumProblem& p, const VectorXd& r) {
  std::vector<int> order(static_cast<size_t>(p.size()));
  std::iota(order.begin(), order.end(), 0);
  auto excess = [&](int j) { return std::abs(r[j]) / p.unknown(j).tolerance; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return excess(a) > excess(b); });
  std::string list;
  for (size_t k = 0; k < order.size() && k < 4; ++k) {
    const int j = order[k];
    if (excess(j) <= 1) break;
    list += fmt::format("{}{} (residual {:.3g} {}, tolerance {:.1g})", list.empty() ? "" : "; ", p.unknown(j).name,
                        r[j], p.unknown(j).unit, p.unknown(j).tolerance);
  }
  return list;
}

}  // namespace

std::string EquilibriumReport::summary() const {
  std::string s = fmt::format("equilibrium: {} unknowns, {}, {} Newton iterations, {} evaluations", unknowns,
                              method.empty() ? "newton" : method, newton_iterations, evaluations);
  if (relaxation_time > 0) s += fmt::format(", {:.2f} s of relaxation", relaxation_time);
  if (track_updates > 0) s += fmt::format(", {} track deflection updates", track_updates);
  return s + fmt::format(", residual {:.2g} of the tolerance, {:.3f} s", residual, seconds);
}

EquilibriumReport solveEquilibrium(const Model& model, State& state, Monitor& monitor,
                                   const EquilibriumOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  EquilibriumReport report;
  report.method = "newton";
  EquilibriumProblem p(model, state.x);
  Solver solver(model, p, monitor, report, options);
  // The given state's track run state (the elastic track at its static deflection under the wheelsets' own
  // weight) is the start; it goes back to `state` unless the solve replaces it.
  std::unique_ptr<wheelrail::TrackRunState> given_run = std::move(state.track);
  const wheelrail::TrackRunState* run_start = given_run.get();
  std::unique_ptr<wheelrail::TrackRunState> run;
  solver.run = run_start;
  VectorXd u = VectorXd::Zero(p.size()), r;
  bool settled = solver.settle(u, r);
  // The elastic track: its static deflection under the equilibrium's wheel forces, then the vehicle again.
  while (settled && run_start) {
    auto& ws = p.workspace();
    auto next = model.system().trackModel().makeRunStateAtRest(ws.frames, ws.rails);
    if (!next) break;
    run = std::move(next);
    solver.run = run.get();
    ++report.track_updates;
    if (!p.residual(u, nullptr, r, run.get())) {
      settled = false;
      break;
    }
    if (p.worst(r) <= 1) break;
    if (report.track_updates >= kTrackUpdates) {
      settled = false;
      break;
    }
    settled = solver.settle(u, r);
  }
  report.unknowns = p.size();
  report.held = p.held();
  report.evaluations = p.evaluations();
  report.residual = r.size() == p.size() ? p.worst(r) : HUGE_VAL;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  state.track = std::move(given_run);
  if (report.cancelled) return report;
  if (!settled)
    throw NumericalError(
        model.startTime(), "static equilibrium",
        fmt::format("no equilibrium found ({} Newton iterations, {:.2f} s of dynamic relaxation); did not settle: "
                    "{}. Check the scenario (a vehicle its springs or rails cannot carry, a wheel off its rail), or "
                    "start from its own state with simulation.initial_state \"given\"",
                    report.newton_iterations, report.relaxation_time, unsettled(p, r)));
  report.solved = true;
  p.toState(u, nullptr, state.x);
  if (run) state.track = std::move(run);
  return report;
}

}  // namespace railflex::engine
