#include "core/solver/park_integrator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <Eigen/LU>

#include "core/base/error.h"
#include "core/solver/fd_jacobian.h"

namespace railflex::solver {

namespace {

constexpr const char* kWhere = "Park integrator";
constexpr int kMaxNewtonIterations = 4;
constexpr double kNewtonTolerance = 0.1;  // Newton correction, in units of the error tolerance
constexpr double kDivergenceRate = 0.9;
constexpr double kMinRate = 0.3;   // floor of the assumed rate for a one-iteration convergence test
constexpr double kSlowRate = 0.5;  // contraction rate that triggers a Jacobian refresh   // Newton contraction rate
                                   // above which the iteration diverges
constexpr double kRefactorRatio = 0.3;  // refactor when the leading coefficient changed by more than this
constexpr double kSafety = 0.9;         // step-size controller safety factor
constexpr double kMaxGrowth = 2.0;      // per step; variable-step BDF3 parts stay zero-stable below ~2
constexpr double kMinShrink = 0.2;
constexpr double kGrowthThreshold = 1.2;  // hysteresis: keep the step (and the factorization) below it
constexpr int kMaxConsecutiveFailures = 20;

// Weights of the derivative at tau[0] of the Lagrange polynomial through tau[0..k].
void lagrangeDerivativeWeights(const std::array<double, 4>& tau, int k, std::array<double, 4>& w) {
  w.fill(0.0);
  for (int m = 1; m <= k; ++m) w[0] += 1.0 / (tau[0] - tau[m]);
  for (int j = 1; j <= k; ++j) {
    double num = 1.0, den = 1.0;
    for (int m = 0; m <= k; ++m) {
      if (m == j) continue;
      if (m != 0) num *= tau[0] - tau[m];
      den *= tau[j] - tau[m];
    }
    w[j] = num / den;
  }
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class ParkIntegrator final : public Integrator {
 public:
  ParkIntegrator(const OdeProblem& problem, const IntegratorSettings& s, double t0, const Eigen::VectorXd& x0,
                 const ParkOptions& opt)
      : n_(problem.n), rhs_(problem.rhs), settings_(s), options_(opt), t_(t0), t_prev_(t0) {
    const int n = n_;
    if (n <= 0 || x0.size() != n) throw SystemError(fmt::format("{}: state size {} != {}", kWhere, x0.size(), n));
    fd_ = FdJacobian(jacobianPattern(problem), fdIncrementScale(s));
    if (!(s.max_step > 0) || !(s.rtol > 0) || !(s.atol > 0)) {
      throw SystemError(fmt::format("{}: max_step, rtol and atol must be positive", kWhere));
    }
    for (auto& v : xh_) v = x0;
    for (auto* v : {&xdot_n_, &xdot_prev_, &x_new_, &x_pred_, &hist_sum_, &residual_, &delta_, &f_, &weights_,
                    &newton_weights_, &tolerance_weights_, &xdot_new_})
      v->setZero(n);
    J_.setZero(n, n);
    M_.setZero(n, n);
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n);
    th_.fill(t0);
    if (!evalRhs(t0, xh_[0], xdot_n_))
      throw NumericalError(t0, kWhere, last_failure_.empty() ? "the initial rates are not finite" : last_failure_);
    xdot_prev_ = xdot_n_;
    h_ = std::min(initialStep(), s.max_step);
    if (options_.fixed_step) h_ = s.max_step;
  }

  double step() override {
    const auto start = std::chrono::steady_clock::now();
    const double rhs_before = rhs_seconds_;
    const double end = settings_.end_time;
    if (t_ >= end) return t_;
    int failures = 0;
    for (;;) {
      double h = std::min(h_, settings_.max_step);
      const bool hits_end = t_ + h * (1.0 + 1e-8) >= end;
      if (hits_end) h = end - t_;
      if (h <= 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t_))) {
        throw NumericalError(t_, kWhere, fmt::format("the step size underflowed (h = {:.3g} s)", h));
      }
      setUpFormula(h);
      predict();
      const NewtonResult newton = solveCorrector();
      if (newton == NewtonResult::kFailed) {
        ++stats_.newton_failures;
        if (options_.fixed_step) {
          splitStep(h);
          break;
        }
        if (++failures > kMaxConsecutiveFailures) {
          throw NumericalError(t_, kWhere,
                               "the Newton iteration does not converge even at small steps "
                               "(stiff or discontinuous forces, or non-finite rates)");
        }
        h_ = 0.25 * h;
        continue;
      }
      const double err = options_.fixed_step ? 0.0 : errorNorm();
      if (err > 1.0) {
        ++stats_.rejected_steps;
        if (++failures > kMaxConsecutiveFailures) {
          throw NumericalError(t_, kWhere, "repeated error-test failures (tolerances cannot be met)");
        }
        h_ = h * std::max(kMinShrink, kSafety * std::pow(err, -1.0 / (order_ + 1)));
        continue;
      }
      accept(h);
      if (!options_.fixed_step && !hits_end) {
        const double factor = err > 0 ? kSafety * std::pow(err, -1.0 / (order_ + 1)) : kMaxGrowth;
        if (factor >= kGrowthThreshold) h_ = h * std::min(factor, kMaxGrowth);
        if (factor < 1.0) h_ = h * factor;  // shrink before the error test fails
      }
      break;
    }
    stats_.solver_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - (rhs_seconds_ - rhs_before);
    return t_;
  }

  void interpolate(double t, Eigen::VectorXd& x) const override {
    x.resize(n_);
    const double h = t_ - t_prev_;
    if (h <= 0) {
      x = xh_[0];
      return;
    }
    // Cubic Hermite on [t_prev, t] from the states and rates at both ends.
    const double s = std::clamp((t - t_prev_) / h, 0.0, 1.0);
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    x = h00 * xh_[1] + (h10 * h) * xdot_prev_ + h01 * xh_[0] + (h11 * h) * xdot_n_;
  }

  double time() const override { return t_; }

  double nextStep() const override {
    return std::min({h_, settings_.max_step, std::max(settings_.end_time - t_, 0.0)});
  }

  bool remapHistory(const StateMap& map) override {
    for (auto& x : xh_) map(x, false);
    map(xdot_n_, true);
    map(xdot_prev_, true);
    return true;
  }

  SolverStats stats() const override {
    SolverStats s = stats_;
    s.rhs_seconds = rhs_seconds_;
    return s;
  }

 private:
  enum class NewtonResult { kConverged, kFailed };

  // Coefficients alpha of x'_{n+1} ~ sum_j alpha_j x_{n+1-j} on the current nodes, the predictor and
  // corrector error constants for Milne's estimate.
  void setUpFormula(double h) {
    tau_[0] = t_ + h;
    for (int j = 1; j <= 3; ++j) tau_[j] = th_[j - 1];
    std::array<double, 4> w2{}, w3{};
    if (history_ == 1) {  // backward Euler
      order_ = 1;
      lagrangeDerivativeWeights(tau_, 1, alpha_);
    } else if (history_ == 2) {  // BDF2
      order_ = 2;
      lagrangeDerivativeWeights(tau_, 2, alpha_);
    } else {  // Park: mean of BDF2 and BDF3
      order_ = 2;
      lagrangeDerivativeWeights(tau_, 2, w2);
      lagrangeDerivativeWeights(tau_, 3, w3);
      for (int j = 0; j < 4; ++j) alpha_[j] = 0.5 * (w2[j] + w3[j]);
    }
    // Residual of the formula on (t - tau0)^(q+1) / (q+1)!: exact minus corrector = (rho / alpha0) x^(q+1).
    const int q1 = order_ + 1;
    const double factorial = q1 == 2 ? 2.0 : 6.0;
    double rho = 0;
    for (int j = 1; j <= 3; ++j) rho += alpha_[j] * std::pow(tau_[j] - tau_[0], q1) / factorial;
    const double c_corrector = rho / alpha_[0];
    // Predictor: order 1 Taylor from (x_n, x'_n); order 2 Hermite through (x_n, x'_n, x_{n-1}).
    const double c_predictor = order_ == 1 ? h * h / 2.0 : h * h * (tau_[0] - tau_[2]) / 6.0;
    error_constant_ = std::abs(c_corrector) / std::abs(c_predictor - c_corrector);
    hist_sum_.setZero();
    for (int j = 1; j <= 3; ++j) {
      if (alpha_[j] != 0.0) hist_sum_ += alpha_[j] * xh_[j - 1];
    }
  }

  void predict() {
    const double dt = tau_[0] - tau_[1];
    if (order_ == 1) {
      x_pred_ = xh_[0] + dt * xdot_n_;
      return;
    }
    const double d1 = tau_[2] - tau_[1];
    // p(t) = x_n + x'_n (t - t_n) + c (t - t_n)^2 with p(t_{n-1}) = x_{n-1}
    x_pred_ = xh_[0] + dt * xdot_n_ + (dt * dt / (d1 * d1)) * (xh_[1] - xh_[0] - d1 * xdot_n_);
  }

  // Solves alpha0 x + hist_sum - f(t_{n+1}, x) = 0 by modified Newton from the prediction.
  NewtonResult solveCorrector() {
    const double alpha0 = alpha_[0];
    setWeights(newton_weights_, options_.fixed_step ? std::min(settings_.rtol, 1e-10) : settings_.rtol,
               options_.fixed_step ? std::min(settings_.atol, 1e-13) : settings_.atol);
    if (options_.fixed_step) setWeights(tolerance_weights_, settings_.rtol, settings_.atol);
    bool restarted = false;
    for (int attempt = 0; attempt < 3; ++attempt) {
      // With a fixed step the leading coefficient changes only during start-up: refactor on any real change.
      const double refactor_ratio = options_.fixed_step ? 1e-6 : kRefactorRatio;
      if (!matrix_valid_ || std::abs(alpha0 / alpha0_matrix_ - 1.0) > refactor_ratio) {
        if (!jacobian_valid_ && !evaluateJacobian()) return NewtonResult::kFailed;
        factor(alpha0);
      }
      x_new_ = x_pred_;
      // Before a second iterate exists, trust the contraction rate of the last step, but never below
      // kMinRate: a single iteration then passes only with a correction below ~ a third of the tolerance.
      double previous = 0, rate = std::max(newton_rate_, kMinRate);
      bool converged = false;
      int iterations = 0;
      // The fixed step cannot fall back on a smaller step: iterate longer instead.
      const int max_iterations = options_.fixed_step ? 3 * kMaxNewtonIterations : kMaxNewtonIterations;
      for (int it = 0; it < max_iterations; ++it) {
        ++stats_.newton_iterations;
        ++iterations;
        if (!evalRhs(tau_[0], x_new_, f_)) break;
        residual_ = alpha0 * x_new_ + hist_sum_ - f_;
        const auto solve_start = std::chrono::steady_clock::now();
        delta_.noalias() = lu_.solve(residual_);
        stats_.linear_solver_seconds += secondsSince(solve_start);
        // The matrix was factored for alpha0_matrix; scale the correction toward the exact Newton step.
        delta_ *= 2.0 * alpha0_matrix_ / (alpha0 + alpha0_matrix_);
        x_new_ -= delta_;
        const double norm = (delta_.array() * newton_weights_.array()).matrix().norm() / std::sqrt(double(n_));
        if (it > 0) {
          rate = norm / previous;
          // Fixed step: the strict tolerance can lie below what a piecewise smooth right-hand side (profile
          // contact: FASTSIM's slip cells, strips entering the patch) lets modified Newton reach; once the
          // contraction stalls, or the iterations run out while it still contracts slowly (a Jacobian that is
          // only fair at a kink), the iterate is accepted if it meets the run's own tolerance.
          if (options_.fixed_step && (rate > kSlowRate || it == max_iterations - 1)) {
            const double user_norm =
                (delta_.array() * tolerance_weights_.array()).matrix().norm() / std::sqrt(double(n_));
            if (user_norm * std::min(1.0, rate) <= kNewtonTolerance) {
              converged = true;
              ++stats_.newton_floor_accepts;
              break;
            }
          }
          if (rate > kDivergenceRate) break;
        }
        if (norm * std::min(1.0, rate) <= kNewtonTolerance || norm == 0.0) {
          converged = true;
          if (it > 0) newton_rate_ = rate;
          break;
        }
        previous = norm;
      }
      // Slow contraction: the Jacobian no longer fits the state; refresh it before the next step.
      if (converged && (iterations > 2 || (iterations > 1 && rate > kSlowRate)) && !jacobian_fresh_) {
        jacobian_valid_ = false;
        matrix_valid_ = false;
      }
      if (converged && x_new_.allFinite()) {
        xdot_new_ = alpha0 * x_new_ + hist_sum_;
        return NewtonResult::kConverged;
      }
      newton_rate_ = 1.0;
      if (jacobian_fresh_) {
        // Fixed step: a Jacobian fresh at the prediction may be the slope on the near side of a kink (FASTSIM's
        // slip, a patch's edge) that the solution lies beyond, and the iteration creeps; once more from the
        // last iterate with the Jacobian there.
        if (!options_.fixed_step || restarted || !x_new_.allFinite()) return NewtonResult::kFailed;
        x_pred_ = x_new_;
        restarted = true;
      } else if (attempt == 1) {
        return NewtonResult::kFailed;
      }
      jacobian_valid_ = false;  // stale Jacobian: refresh it (at the prediction) and retry
      matrix_valid_ = false;
    }
    return NewtonResult::kFailed;
  }

  bool evaluateJacobian() {
    const auto start = std::chrono::steady_clock::now();
    const double rhs_before = rhs_seconds_;
    const long evaluations_before = stats_.rhs_evaluations;
    const double t = tau_[0];
    bool ok = evalRhs(t, x_pred_, f_);
    ok = ok && fd_.evaluate(x_pred_, f_, [&](const Eigen::VectorXd& x_p, const Eigen::VectorXd&, Eigen::VectorXd& f_p) {
      return evalRhs(t, x_p, f_p);
    });
    if (ok) fd_.toDense(J_);
    stats_.jacobian_rhs_evaluations += stats_.rhs_evaluations - evaluations_before;
    stats_.jacobian_seconds += secondsSince(start) - (rhs_seconds_ - rhs_before);
    if (!ok) return false;
    ++stats_.jacobian_evaluations;
    jacobian_valid_ = true;
    jacobian_fresh_ = true;
    return true;
  }

  void factor(double alpha0) {
    const auto start = std::chrono::steady_clock::now();
    M_ = -J_;
    M_.diagonal().array() += alpha0;
    stats_.jacobian_seconds += secondsSince(start);
    const auto lu_start = std::chrono::steady_clock::now();
    lu_.compute(M_);
    stats_.linear_solver_seconds += secondsSince(lu_start);
    ++stats_.factorizations;
    alpha0_matrix_ = alpha0;
    matrix_valid_ = true;
  }

  double errorNorm() {
    setWeights(weights_, settings_.rtol, settings_.atol);
    // Shampine's filter (alpha0 I - J)^-1 alpha0 (x_c - x_p): unchanged for smooth components, damped
    // for stiff ones, whose predictor error Park's method removes by its own high-frequency damping.
    residual_ = alpha0_matrix_ * (x_new_ - x_pred_);
    const auto solve_start = std::chrono::steady_clock::now();
    delta_.noalias() = lu_.solve(residual_);
    stats_.linear_solver_seconds += secondsSince(solve_start);
    const double sum = (delta_.array() * weights_.array()).square().sum();
    return error_constant_ * std::sqrt(sum / n_);
  }

  void setWeights(Eigen::VectorXd& w, double rtol, double atol) const {
    w = 1.0 / (rtol * xh_[0].array().abs().max(x_new_.array().abs()) + atol);
  }

  void accept(double h) {
    std::swap(xh_[2], xh_[1]);  // Eigen swaps the buffers: no allocation
    std::swap(xh_[1], xh_[0]);
    std::swap(xh_[0], x_new_);
    std::swap(xdot_prev_, xdot_n_);
    std::swap(xdot_n_, xdot_new_);
    th_[2] = th_[1];
    th_[1] = th_[0];
    th_[0] = t_ + h;
    history_ = std::min(history_ + 1, 3);
    t_prev_ = t_;
    t_ = th_[0];
    jacobian_fresh_ = false;
    ++stats_.steps;
    stats_.last_step = h;
  }

  // Fixed step: a step whose Newton iteration does not converge (a force that changes within the step faster
  // than the step resolves: a contact patch appearing on the elastic rim, a lobe merging) is covered by smaller
  // steps instead, halved down to h / kMaxSplit and grown back by 2 per step, so that it still ends at t + h:
  // the caller's lockstep (the elastic track's update period) is kept.
  void splitStep(double h) {
    constexpr double kMaxSplit = 64;
    const double target = t_ + h;
    double part = 0.5 * h;
    ++stats_.split_steps;
    while (t_ < target) {
      double hs = std::min(part, target - t_);
      if (target - (t_ + hs) < 0.25 * hs) hs = target - t_;  // no sliver left at the end
      setUpFormula(hs);
      predict();
      if (solveCorrector() == NewtonResult::kFailed) {
        ++stats_.newton_failures;
        part = 0.5 * hs;
        if (part < h / kMaxSplit) {
          throw NumericalError(t_, kWhere,
                               fmt::format("the Newton iteration does not converge at the fixed step h = {:.3g} s, "
                                           "nor at h / {:.0f} (a force that jumps within the step?){}",
                                           h, kMaxSplit, last_failure_.empty() ? "" : "; last: " + last_failure_));
        }
        continue;
      }
      const bool last = hs == target - t_;
      accept(hs);
      if (last) t_ = th_[0] = target;  // exactly: the parts' sum rounds
      part = std::min(2.0 * hs, h);
    }
  }

  double initialStep() {
    setWeights(weights_, settings_.rtol, settings_.atol);
    if (options_.initial_step > 0) return options_.initial_step;
    const double d0 = (xh_[0].array() * weights_.array()).matrix().norm();
    const double d1 = (xdot_n_.array() * weights_.array()).matrix().norm();
    const double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    return std::min(h0, std::max(settings_.end_time - t_, 1e-6));
  }

  // False for non-finite rates; with a fixed step also for a right-hand side that fails (throws NumericalError)
  // at a Newton iterate, so that the step is split instead of the run ending (the message is kept for the
  // report when even the smallest part fails).
  bool evalRhs(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    const auto start = std::chrono::steady_clock::now();
    bool ok = true;
    try {
      rhs_(t, x, xdot);
    } catch (const NumericalError& e) {
      if (!options_.fixed_step) throw;
      last_failure_ = e.what();
      ok = false;
    }
    ++stats_.rhs_evaluations;
    rhs_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ok && xdot.allFinite();
  }

  int n_;
  RhsFunction rhs_;
  IntegratorSettings settings_;
  ParkOptions options_;
  double t_, t_prev_;
  double h_ = 0;
  std::string last_failure_;  // the last right-hand side failure caught at a Newton iterate (fixed step)
  // History, newest first: x_n, x_{n-1}, x_{n-2} at th_[0..2]; rates at t_n and t_{n-1}.
  std::array<Eigen::VectorXd, 3> xh_;
  std::array<double, 3> th_{};
  int history_ = 1;
  Eigen::VectorXd xdot_n_, xdot_prev_;
  // Current step: nodes, formula, work vectors.
  std::array<double, 4> tau_{}, alpha_{};
  int order_ = 1;
  double error_constant_ = 0;
  Eigen::VectorXd x_new_, x_pred_, hist_sum_, residual_, delta_, f_, weights_, newton_weights_, xdot_new_;
  Eigen::VectorXd tolerance_weights_;  // fixed step: the run's rtol, atol (newton_weights_ are stricter)
  // Newton matrix alpha0 I - J and its factorization; J from column-grouped finite differences.
  FdJacobian fd_;
  Eigen::MatrixXd J_, M_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double alpha0_matrix_ = 1;
  double newton_rate_ = 1;
  bool jacobian_valid_ = false, jacobian_fresh_ = false, matrix_valid_ = false;
  SolverStats stats_;
  double rhs_seconds_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> makeParkIntegrator(const OdeProblem& problem, const IntegratorSettings& settings, double t0,
                                               const Eigen::VectorXd& x0, const ParkOptions& options) {
  return std::make_unique<ParkIntegrator>(problem, settings, t0, x0, options);
}

std::unique_ptr<Integrator> makeParkIntegrator(int n, RhsFunction rhs, const IntegratorSettings& settings, double t0,
                                               const Eigen::VectorXd& x0, const ParkOptions& options) {
  return makeParkIntegrator(OdeProblem{n, std::move(rhs), {}}, settings, t0, x0, options);
}

std::unique_ptr<Integrator> makeParkIntegrator(int n, RhsFunction rhs, const IntegratorSettings& settings, double t0,
                                               const Eigen::VectorXd& x0) {
  return makeParkIntegrator(n, std::move(rhs), settings, t0, x0, ParkOptions{});
}

}  // namespace railflex::solver
