// Validation of core/solver/park_integrator.cpp, K.C. Park's stiffly stable method (K.C. Park, "An
// improved stiffly stable method for direct integration of nonlinear structural dynamic equations",
// J. Appl. Mech. 42 (1975) 464-470), against analytic solutions, its theoretical order 2, a published
// stiff reference (Robertson's kinetics, Hairer & Wanner, Solving ODEs II, 2nd ed., sec. IV.1 and
// IV.10) and the SUNDIALS CVODE BDF integrator on the same problem.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/base/error.h"
#include "core/solver/cvode_integrator.h"
#include "core/solver/park_integrator.h"
#include "oscillator_problem.h"

using namespace railflex::solver;

namespace {

using railflex::solver::testing::kOmega;
using railflex::solver::testing::kZeta;
using railflex::solver::testing::oscillatorExact;
using railflex::solver::testing::oscillatorRhs;

using railflex::solver::testing::settings;

double fixedStepErrorAtOne(int steps) {
  ParkOptions opt;
  opt.fixed_step = true;
  Eigen::VectorXd x0(2), x;
  x0 << 1.0, 0.0;
  auto park = makeParkIntegrator(2, oscillatorRhs, settings(1e-3, 1e-6, 1.0 / steps, 1.0), 0.0, x0, opt);
  while (park->time() < 1.0) park->step();
  park->interpolate(1.0, x);
  return std::abs(x[0] - oscillatorExact(1.0));
}

}  // namespace

// Theoretical order 2 (Park 1975: the formula is the mean of BDF2 and BDF3, local error -h^3 x'''/10).
TEST(ParkValidation, FixedStepGlobalErrorFallsAsStepSquared) {
  double previous = fixedStepErrorAtOne(20);
  for (int n = 40; n <= 640; n *= 2) {
    const double err = fixedStepErrorAtOne(n);
    const double order = std::log2(previous / err);
    std::printf("Park fixed step h = 1/%d: error at t = 1 %.4g, measured order %.3f\n", n, err, order);
    EXPECT_GT(order, 1.8) << "h = 1/" << n;
    EXPECT_LT(order, 2.2) << "h = 1/" << n;
    previous = err;
  }
  // Error constant: at h = 1/640 the global error is 2.7e-5 (measured); a first-order start-up or a
  // wrong coefficient would show up here.
  EXPECT_LT(previous, 4e-5);
}

// Nonlinear: x' = -x^2, x(0) = 1, exact x = 1 / (1 + t); the corrector is then solved by genuine
// (modified) Newton iterations, which must not spoil the order.
TEST(ParkValidation, FixedStepOrderOnNonlinearProblem) {
  auto error_at_one = [](int steps) {
    ParkOptions opt;
    opt.fixed_step = true;
    Eigen::VectorXd x0(1), x;
    x0 << 1.0;
    auto park = makeParkIntegrator(
        1, [](double, const auto& y, auto yd) { yd[0] = -y[0] * y[0]; }, settings(1e-3, 1e-6, 1.0 / steps, 1.0), 0.0,
        x0, opt);
    while (park->time() < 1.0) park->step();
    park->interpolate(1.0, x);
    return std::abs(x[0] - 0.5);
  };
  double previous = error_at_one(10);
  for (int n = 20; n <= 320; n *= 2) {
    const double err = error_at_one(n);
    const double order = std::log2(previous / err);
    std::printf("Park fixed step on x' = -x^2, h = 1/%d: error at t = 1 %.4g, measured order %.3f\n", n, err, order);
    EXPECT_GT(order, 1.8) << "h = 1/" << n;
    EXPECT_LT(order, 2.2) << "h = 1/" << n;
    previous = err;
  }
}

// Two masses (m = 1 kg) on a soft spring to ground (k1 = 4 pi^2 N/m) joined by a stiff spring
// (k2 = 1e8 N/m, k2/m = 1e8 s^-2): stiff mode w2 = sqrt(2e8) = 1.41e4 rad/s, explicit stability limit of
// e.g. RK4 h < 2.8 / w2 = 2e-4 s. Reference: exact modal superposition of the undamped 2-DOF system.
struct TwoMassSystem {
  Eigen::Matrix2d K;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> modes;  // mass matrix = I; eigenvalue 0 slow, 1 stiff
  TwoMassSystem() {
    const double k1 = 4 * M_PI * M_PI, k2 = 1e8;
    K << k1 + k2, -k2, -k2, k2;
    modes.compute(K);
  }
  RhsFunction rhs() const {
    return [this](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) {
      xd.head(2) = x.tail(2);
      xd.tail(2) = -K * x.head(2);
    };
  }
  Eigen::Vector2d slowShape() const { return modes.eigenvectors().col(0) / modes.eigenvectors()(0, 0); }
  Eigen::Vector2d stiffShape() const { return modes.eigenvectors().col(1); }
  double slowOmega() const { return std::sqrt(modes.eigenvalues()[0]); }
  double stiffOmega() const { return std::sqrt(modes.eigenvalues()[1]); }
};

// Variable step, only the slow mode excited: the step follows the slow mode (period 2.8 s), not the
// stability limit of the stiff one.
TEST(ParkValidation, StiffSpringMassWithStepsFarBeyondTheExplicitLimit) {
  const TwoMassSystem sys;
  const double explicit_limit = 2.8 / sys.stiffOmega();
  Eigen::VectorXd x0(4), x;
  x0 << sys.slowShape(), 0.0, 0.0;
  const double end = 2.0;
  auto park = makeParkIntegrator(4, sys.rhs(), settings(1e-5, 1e-8, 0.05, end), 0.0, x0);
  double max_err = 0;
  while (park->time() < end) {
    const double t = park->step();
    park->interpolate(t, x);
    const Eigen::Vector2d exact = sys.slowShape() * std::cos(sys.slowOmega() * t);
    max_err = std::max(max_err, (x.head(2) - exact).cwiseAbs().maxCoeff());
    ASSERT_TRUE(x.allFinite());
  }
  const SolverStats st = park->stats();
  const double mean_step = end / st.steps;
  std::printf(
      "Park stiff spring-mass: %ld steps (mean %.3g s = %.0f x the explicit limit), %ld rejected, "
      "max error %.3g, %ld Jacobians, %ld LU\n",
      st.steps, mean_step, mean_step / explicit_limit, st.rejected_steps, max_err, st.jacobian_evaluations,
      st.factorizations);
  EXPECT_GT(mean_step, 20 * explicit_limit);
  // The control bounds the error per step (~ rtol |x| = 1e-5); over 373 steps the global error is
  // bounded by ~3.7e-3 and measured 9.6e-4 (partial cancellation).
  EXPECT_LT(max_err, 1.5e-3);
}

// Fixed step h = 0.01 s = 50 x the explicit limit (h w2 = 141) with a stiff-mode disturbance of 1e-6 m:
// the method stays stable, damps the stiff mode (Park 1975: spectral radius -> 0 as h w -> infinity)
// and follows the slow mode to second order.
TEST(ParkValidation, StiffModeIsDampedAtLargeFixedSteps) {
  const TwoMassSystem sys;
  Eigen::VectorXd x0(4), x;
  x0 << sys.slowShape() + 1e-6 * sys.stiffShape(), 0.0, 0.0;
  ParkOptions opt;
  opt.fixed_step = true;
  auto park = makeParkIntegrator(4, sys.rhs(), settings(1e-3, 1e-6, 0.01, 2.0), 0.0, x0, opt);
  double max_err = 0, stiff_amplitude = 0;
  while (park->time() < 2.0) {
    const double t = park->step();
    park->interpolate(t, x);
    ASSERT_TRUE(x.allFinite());
    const Eigen::Vector2d exact_slow = sys.slowShape() * std::cos(sys.slowOmega() * t);
    max_err = std::max(max_err, (x.head(2) - exact_slow).cwiseAbs().maxCoeff());
    if (t > 0.1) {
      stiff_amplitude = std::max(stiff_amplitude, std::abs(sys.stiffShape().dot(x.head(2))));
    }
  }
  std::printf(
      "Park h = 0.01 on the stiff spring-mass: slow-mode error %.3g, stiff amplitude after 0.1 s %.3g "
      "(initially 1e-6)\n",
      max_err, stiff_amplitude);
  // Slow mode (w h = 0.044): Park's local error 0.1 h^3 w^3 per step accumulates to 0.1 (w h)^2 w t =
  // 1.75e-3 at t = 2 s, plus the backward-Euler start-up step's (w h)^2 / 2 = 1e-3; measured 3.1e-3.
  EXPECT_LT(max_err, 4e-3);
  EXPECT_LT(stiff_amplitude, 1e-8);
}

// Robertson's chemical kinetics (H.H. Robertson 1966), the classic stiff test; reference solution at
// t = 40 from Hairer & Wanner II, sec. IV.10 (and the SUNDIALS cvRoberts_dns example):
// y = (0.7158270687, 9.185534764e-6, 0.2841637457).
TEST(ParkValidation, RobertsonKineticsMatchesReference) {
  auto rhs = [](double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> yd) {
    yd[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    yd[2] = 3e7 * y[1] * y[1];
    yd[1] = -yd[0] - yd[2];
  };
  Eigen::VectorXd y0(3), y;
  y0 << 1.0, 0.0, 0.0;
  auto park = makeParkIntegrator(3, rhs, settings(1e-6, 1e-10, 100.0, 40.0), 0.0, y0);
  while (park->time() < 40.0) park->step();
  park->interpolate(40.0, y);
  const Eigen::Vector3d ref(0.7158270687, 9.185534764e-6, 0.2841637457);
  const SolverStats st = park->stats();
  std::printf(
      "Park Robertson t = 40: rel. errors %.3g %.3g %.3g; %ld steps, %ld rejected, %ld Newton, "
      "%ld Jacobians, %ld LU, %ld rhs\n",
      std::abs(y[0] / ref[0] - 1), std::abs(y[1] / ref[1] - 1), std::abs(y[2] / ref[2] - 1), st.steps,
      st.rejected_steps, st.newton_iterations, st.jacobian_evaluations, st.factorizations, st.rhs_evaluations);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i] / ref[i], 1.0, 1e-4) << "component " << i;
  EXPECT_LT(st.steps, 2000);  // the step grows over the slow phase (last step > 0.1 s)
  EXPECT_GT(st.last_step, 0.1);
}

// Same damped oscillator, same tolerances: Park (order 2) and CVODE BDF (orders 1-5) agree with each
// other and with the exact solution within their accuracy.
TEST(ParkValidation, AgreesWithCvodeOnDampedOscillator) {
  const auto s = settings(1e-6, 1e-8, 0.01, 3.0);
  Eigen::VectorXd x0(2), xp, xc;
  x0 << 1.0, 0.0;
  auto park = makeParkIntegrator(2, oscillatorRhs, s, 0.0, x0);
  auto cvode = makeCvodeIntegrator(2, oscillatorRhs, s, 0.0, x0);
  double max_diff = 0, max_err_park = 0, max_err_cvode = 0;
  for (double t = 0.01; t <= 3.0 + 1e-12; t += 0.01) {
    while (park->time() < t) park->step();
    while (cvode->time() < t) cvode->step();
    park->interpolate(t, xp);
    cvode->interpolate(t, xc);
    max_diff = std::max(max_diff, std::abs(xp[0] - xc[0]));
    max_err_park = std::max(max_err_park, std::abs(xp[0] - oscillatorExact(t)));
    max_err_cvode = std::max(max_err_cvode, std::abs(xc[0] - oscillatorExact(t)));
  }
  const SolverStats sp = park->stats(), sc = cvode->stats();
  std::printf(
      "Damped oscillator rtol 1e-6: Park max error %.3g (%ld steps, %ld rejected, %ld rhs), "
      "CVODE %.3g (%ld steps, %ld rejected, %ld rhs), difference %.3g\n",
      max_err_park, sp.steps, sp.rejected_steps, sp.rhs_evaluations, max_err_cvode, sc.steps, sc.rejected_steps,
      sc.rhs_evaluations, max_diff);
  EXPECT_LT(max_diff, 2e-4);
  EXPECT_LT(max_err_park, 2e-4);
  EXPECT_LT(max_err_cvode, 2e-5);
}

// A right-hand side that is only piecewise smooth (here a decay with a fine triangle-wave ripple of 2.5e-6
// relative amplitude and 1e-8 period, whose slope is a third of the Newton matrix's 1.5/h, like the kinks
// of a profile contact's FASTSIM cells): the fixed step's strict Newton tolerance (rtol 1e-10) lies below what
// modified Newton can reach on it and the iteration stalls; the step is then accepted at the run's own
// tolerance (counted), where it used to fail with "does not converge".
TEST(ParkValidation, FixedStepAcceptsAStalledNewtonAtTheRunsTolerance) {
  auto rhs = [](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    constexpr double kPeriod = 1e-8, kAmplitude = 2.5e-6;
    const double phase = x[0] / kPeriod - std::floor(x[0] / kPeriod);  // in [0, 1)
    f[0] = -x[0] * (1.0 + kAmplitude * (std::abs(2.0 * phase - 1.0) - 0.5));
  };
  ParkOptions opt;
  opt.fixed_step = true;
  Eigen::VectorXd x0(1), x;
  x0 << 1.0;
  auto park = makeParkIntegrator(1, rhs, settings(1e-6, 1e-9, 1e-3, 1.0), 0.0, x0, opt);
  while (park->time() < 1.0) park->step();
  park->interpolate(1.0, x);
  std::printf("x(1) = %.9f (exp(-1) = %.9f), floor accepts %ld of %ld steps\n", x[0], std::exp(-1.0),
              park->stats().newton_floor_accepts, park->stats().steps);
  EXPECT_NEAR(x[0], std::exp(-1.0), 5e-6);  // the ripple shifts the decay rate by up to 1.25e-6
  EXPECT_GT(park->stats().newton_floor_accepts, 0);
}

// A fixed step whose Newton iteration fails is split, not the run ended: here the right-hand side refuses
// (throws NumericalError, as the elastic track's force solve does far from the solution) any state more
// than 1e-3 from the exact decay exp(-t), which the predictor of a 0.1 s step misses by ~5e-3. The steps
// are covered by parts of h/2, h/4, ... and every step still ends on the grid of h, the lockstep the
// elastic track needs; the result is no less accurate than the unsplit run's.
TEST(ParkValidation, FixedStepSplitsAStepWhoseNewtonFails) {
  auto rhs = [](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    if (std::abs(x[0] - std::exp(-t)) > 1e-3) throw railflex::NumericalError(t, "test", "state out of reach");
    f[0] = -x[0];
  };
  ParkOptions opt;
  opt.fixed_step = true;
  Eigen::VectorXd x0(1), x_end;
  x0 << 1.0;
  constexpr double h = 0.1;
  auto park = makeParkIntegrator(1, rhs, settings(1e-6, 1e-9, h, 1.0), 0.0, x0, opt);
  for (int k = 1; park->time() < 1.0; ++k) {
    park->step();
    ASSERT_NEAR(park->time(), k * h, 1e-12) << "step " << k << " left the grid";
  }
  park->interpolate(1.0, x_end);
  const auto stats = park->stats();
  std::printf("x(1) - exp(-1) = %.2e; %ld steps split, %ld parts and steps in all\n", x_end[0] - std::exp(-1.0),
              stats.split_steps, stats.steps);
  EXPECT_GT(stats.split_steps, 0);
  // The history after the parts is sound: no less accurate than the same run at the whole step throughout.
  auto plain = [](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f) { f[0] = -x[0]; };
  auto whole = makeParkIntegrator(1, plain, settings(1e-6, 1e-9, h, 1.0), 0.0, x0, opt);
  Eigen::VectorXd x_whole;
  while (whole->time() < 1.0) whole->step();
  whole->interpolate(1.0, x_whole);
  EXPECT_LE(std::abs(x_end[0] - std::exp(-1.0)), std::abs(x_whole[0] - std::exp(-1.0)));

  // Where even h / 64 fails, the error says so and names the right-hand side's own failure.
  auto refusing = [](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    if (t > 0.55) throw railflex::NumericalError(t, "test", "state out of reach");
    f[0] = -x[0];
  };
  auto stuck = makeParkIntegrator(1, refusing, settings(1e-6, 1e-9, h, 1.0), 0.0, x0, opt);
  try {
    while (stuck->time() < 1.0) stuck->step();
    FAIL() << "ran through a right-hand side that refuses every state";
  } catch (const railflex::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("nor at h / 64"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("state out of reach"), std::string::npos) << e.what();
  }
}
