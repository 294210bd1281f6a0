// Unit tests of core/solver/park_integrator.cpp (K.C. Park's stiffly stable method, J. Appl. Mech. 42
// (1975) 464-470): analytic linear problems, interpolation, statistics, the fixed-step option and
// failure reporting. References: the exact solutions x = exp(-t) and of the damped oscillator
// x'' + 2 zeta w x' + w^2 x = 0 (any vibration textbook, e.g. Rao, Mechanical Vibrations, sec. 2.6).
#include <atomic>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/solver/park_integrator.h"
#include "oscillator_problem.h"

using namespace railflex;
using namespace railflex::solver;

namespace {

using railflex::solver::testing::kOmega;
using railflex::solver::testing::kZeta;
using railflex::solver::testing::oscillatorExact;
using railflex::solver::testing::oscillatorRhs;

IntegratorSettings settings(double rtol, double atol, double max_step, double end) {
  IntegratorSettings s;
  s.method = "park";
  s.rtol = rtol;
  s.atol = atol;
  s.max_step = max_step;
  s.end_time = end;
  return s;
}

}  // namespace

TEST(ParkIntegrator, ScalarDecayMatchesExponential) {
  const auto s = settings(1e-6, 1e-9, 0.1, 2.0);
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  auto park = makeParkIntegrator(
      1, [](double, const auto& x, auto xd) { xd[0] = -x[0]; }, s, 0.0, x0);
  Eigen::VectorXd x;
  double max_err = 0;
  while (park->time() < s.end_time) {
    const double t = park->step();
    park->interpolate(t, x);
    max_err = std::max(max_err, std::abs(x[0] - std::exp(-t)));
  }
  EXPECT_DOUBLE_EQ(park->time(), 2.0);
  // The step control bounds the local error per step (0.1 h^3 |x'''| <= rtol |x|, so h ~ 0.02 s); the
  // global error accumulates to about t exp(-t) rtol / h = 1.7e-5 at t = 1 (measured 1.4e-5).
  EXPECT_LT(max_err, 2.5e-5);
  const SolverStats st = park->stats();
  EXPECT_GT(st.steps, 10);
  EXPECT_LT(st.steps, 2000);
  EXPECT_GE(st.jacobian_evaluations, 1);
  EXPECT_GE(st.factorizations, st.jacobian_evaluations);
  EXPECT_GE(st.newton_iterations, st.steps);
  EXPECT_GT(st.rhs_evaluations, st.steps);
}

TEST(ParkIntegrator, DampedOscillatorMatchesAnalyticSolution) {
  const auto s = settings(1e-7, 1e-10, 0.01, 3.0);
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  auto park = makeParkIntegrator(2, oscillatorRhs, s, 0.0, x0);
  Eigen::VectorXd x;
  double max_err = 0;
  double sample = 0.0;
  while (park->time() < s.end_time) {
    const double t0 = park->time();
    const double t1 = park->step();
    // Sample at a fixed output rate through interpolation, as the engine does.
    for (; sample <= t1; sample += 0.005) {
      if (sample < t0) continue;
      park->interpolate(sample, x);
      max_err = std::max(max_err, std::abs(x[0] - oscillatorExact(sample)));
    }
  }
  // A second-order method under per-step error control: global error ~ N rtol ~ rtol^(2/3); measured
  // 2.2e-5 here (rtol 1e-7) and 1.05e-4 at rtol 1e-6 (park_validation.cpp), near the ratio 10^(2/3) = 4.6.
  EXPECT_LT(max_err, 3e-5);
}

TEST(ParkIntegrator, InterpolationIsExactAtStepEnds) {
  const auto s = settings(1e-6, 1e-9, 0.05, 1.0);
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  auto park = makeParkIntegrator(2, oscillatorRhs, s, 0.0, x0);
  Eigen::VectorXd x_end, x_start, x_prev(2);
  park->interpolate(0.0, x_start);
  EXPECT_EQ(x_start, x0);
  for (int i = 0; i < 20; ++i) {
    const double t0 = park->time();
    park->interpolate(t0, x_prev);
    const double t1 = park->step();
    park->interpolate(t0, x_start);
    EXPECT_NEAR((x_start - x_prev).norm(), 0.0, 1e-14);
    park->interpolate(t1, x_end);
    EXPECT_GT(t1, t0);
  }
}

TEST(ParkIntegrator, FixedStepOptionKeepsTheStep) {
  auto s = settings(1e-3, 1e-6, 0.01, 1.0);
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  ParkOptions opt;
  opt.fixed_step = true;
  auto park = makeParkIntegrator(2, oscillatorRhs, s, 0.0, x0, opt);
  int steps = 0;
  while (park->time() < s.end_time) {
    const double t0 = park->time();
    const double t1 = park->step();
    EXPECT_NEAR(t1 - t0, 0.01, 1e-12);
    ++steps;
  }
  EXPECT_EQ(steps, 100);
  EXPECT_EQ(park->stats().rejected_steps, 0);
  // Linear problem, constant step: one Jacobian and one factorization serve the whole run.
  EXPECT_EQ(park->stats().jacobian_evaluations, 1);
  EXPECT_LE(park->stats().factorizations, 3);
}

TEST(ParkIntegrator, StopsExactlyAtEndTime) {
  const auto s = settings(1e-6, 1e-9, 0.3, 1.0);
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  auto park = makeParkIntegrator(
      1, [](double, const auto& x, auto xd) { xd[0] = -x[0]; }, s, 0.0, x0);
  while (park->time() < s.end_time) park->step();
  EXPECT_EQ(park->time(), 1.0);
  EXPECT_EQ(park->step(), 1.0);  // no step beyond the end
}

TEST(ParkIntegrator, NonFiniteRatesRaiseNumericalErrorWithTime) {
  const auto s = settings(1e-6, 1e-9, 0.1, 2.0);
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  // The force becomes non-finite after t = 0.5: no step size helps, the integrator must say so.
  auto park = makeParkIntegrator(
      1, [](double t, const auto& x, auto xd) { xd[0] = t > 0.5 ? std::nan("") : -x[0]; }, s, 0.0, x0);
  try {
    while (park->time() < s.end_time) park->step();
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NEAR(e.time(), 0.5, 1e-3);
    EXPECT_NE(std::string(e.what()).find("Park"), std::string::npos);
  }
}

TEST(ParkIntegrator, FiniteTimeBlowUpUnderflowsTheStep) {
  // x' = x^2, x(0) = 1 blows up at t = 1: the step must shrink to nothing and be reported.
  const auto s = settings(1e-6, 1e-9, 0.1, 2.0);
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  auto park = makeParkIntegrator(
      1, [](double, const auto& x, auto xd) { xd[0] = x[0] * x[0]; }, s, 0.0, x0);
  EXPECT_THROW(
      {
        while (park->time() < s.end_time) park->step();
      },
      NumericalError);
  EXPECT_LT(park->time(), 1.0);
  EXPECT_GT(park->time(), 0.99);
}

TEST(ParkIntegrator, FixedStepNewtonFailureIsReportedNotHidden) {
  // x' = x^2 blows up at t = 1; near it the corrector alpha0 x + s = x^2 has no real root, and the fixed
  // step must not be shrunk silently.
  ParkOptions opt;
  opt.fixed_step = true;
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  auto park = makeParkIntegrator(
      1, [](double, const auto& x, auto xd) { xd[0] = x[0] * x[0]; }, settings(1e-3, 1e-6, 0.1, 2.0), 0.0, x0, opt);
  try {
    while (park->time() < 2.0) park->step();
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("fixed step"), std::string::npos) << e.what();
    EXPECT_LT(e.time(), 1.0);
  }
}

// remapHistory turns the whole multistep history: the uniform rotation x' = omega J x (x in the plane),
// turned back by a small angle before every step as the Euler approach turns a wheelset's field, must stay the
// turned exact solution R(-turned) x(t) to the integrator's own accuracy. Had only the current state been
// turned, the BDF history would lag it by the turn and every step would make an error of order delta.
// Reference: the exact solution x(t) = R(omega t) x0; bound: twice the error of the same run without turns.
TEST(ParkIntegrator, RemappedHistoryStaysTheTurnedExactSolution) {
  const double omega = 20.0;
  auto rhs = [omega](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot[0] = -omega * x[1];
    xdot[1] = omega * x[0];
  };
  IntegratorSettings settings{"park", 1e-8, 1e-10, 0.01, 1.0};
  auto integrator = makeParkIntegrator(2, rhs, settings, 0.0, Eigen::Vector2d(1.0, 0.0));
  double turned = 0, delta = 0;
  auto turn = [&delta](Eigen::Ref<Eigen::VectorXd> v, bool) {
    const double c = std::cos(delta), s = std::sin(delta);
    const double a = v[0], b = v[1];
    v[0] = c * a + s * b;
    v[1] = -s * a + c * b;
  };
  while (integrator->time() < 1.0) {
    delta = 0.5 * omega * integrator->nextStep();  // half the step's rotation
    ASSERT_TRUE(integrator->remapHistory(turn));
    turned += delta;
    integrator->step();
  }
  Eigen::VectorXd x;
  integrator->interpolate(1.0, x);
  const double angle = omega * 1.0 - turned;
  const double error = (x - Eigen::Vector2d(std::cos(angle), std::sin(angle))).norm();
  auto plain = makeParkIntegrator(2, rhs, settings, 0.0, Eigen::Vector2d(1.0, 0.0));
  while (plain->time() < 1.0) plain->step();
  plain->interpolate(1.0, x);
  const double plain_error = (x - Eigen::Vector2d(std::cos(omega), std::sin(omega))).norm();
  std::printf("turned back by %.3f rad in %ld steps: error %.2e (without turns: %.2e in %ld steps)\n", turned,
              integrator->stats().steps, error, plain_error, plain->stats().steps);
  EXPECT_GT(turned, 5.0);
  EXPECT_LT(error, 2 * plain_error);
}
