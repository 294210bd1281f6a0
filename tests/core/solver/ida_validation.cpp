// Validation of core/solver/ida_integrator.cpp (SUNDIALS IDA: variable-order BDF on the residual form,
// K.E. Brenan, S.L. Campbell, L.R. Petzold, Numerical Solution of Initial-Value Problems in DAEs, SIAM
// 1996; A.C. Hindmarsh et al., ACM TOMS 31 (2005) 363-396) and of its agreement with Park's method
// (K.C. Park, J. Appl. Mech. 42 (1975) 464-470) and CVODE: the theoretical order k of BDFk with fixed
// step and order (Hairer & Wanner, Solving ODEs II, 2nd ed., sec. III.1 / V.1), the global error against
// the tolerance, and Robertson's stiff kinetics as ODE and as index-1 DAE against the reference of
// Hairer & Wanner II, sec. IV.10.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/solver/cvode_integrator.h"
#include "core/solver/ida_integrator.h"
#include "core/solver/park_integrator.h"
#include "oscillator_problem.h"

using namespace railflex::solver;

namespace {

using railflex::solver::testing::oscillatorExact;
using railflex::solver::testing::oscillatorRhs;

using railflex::solver::testing::settings;

IdaOptions idaOptions(IdaLinearSolver solver) {
  IdaOptions o;
  o.linear_solver = solver;
  return o;
}

// Damped oscillator with IDA at a fixed step 1/steps and order <= max_order: error at t = 1.
double idaFixedStepErrorAtOne(int steps, int max_order) {
  IdaOptions opt;
  opt.fixed_step = true;
  opt.max_order = max_order;
  Eigen::VectorXd x0(2), x;
  x0 << 1.0, 0.0;
  auto ida = makeIdaIntegrator(OdeProblem{2, oscillatorRhs, {}}, settings(1e-6, 1e-9, 1.0 / steps, 1.0), 0.0, x0, opt);
  while (ida->time() < 1.0) ida->step();
  ida->interpolate(1.0, x);
  EXPECT_NEAR(ida->stats().steps, steps, 1) << "the step was not kept fixed";
  EXPECT_EQ(ida->stats().rejected_steps, 0);
  return std::abs(x[0] - oscillatorExact(1.0));
}

// Measured orders log2(e(h) / e(h/2)) for h = 1/40 ... 1/640. Coarse steps are pre-asymptotic (backward
// Euler at h = 1/40, h w = 0.16, measures 0.69): from h = 1/160 on each measured order must be within 0.1
// of k, the last (h = 1/640) within 0.05.
void expectOrder(int max_order) {
  double previous = idaFixedStepErrorAtOne(20, max_order);
  for (int n = 40; n <= 640; n *= 2) {
    const double err = idaFixedStepErrorAtOne(n, max_order);
    const double order = std::log2(previous / err);
    std::printf("IDA fixed step, order <= %d, h = 1/%d: error at t = 1 %.4g, measured order %.3f\n", max_order, n, err,
                order);
    if (n >= 160) {
      EXPECT_NEAR(order, max_order, n == 640 ? 0.05 : 0.1) << "h = 1/" << n;
    }
    previous = err;
  }
}

// Robertson's kinetics (H.H. Robertson 1966), reference at t = 40 from Hairer & Wanner II, sec. IV.10
// (also the SUNDIALS idaRoberts_dns example): y = (0.7158270687, 9.185534764e-6, 0.2841637457).
const Eigen::Vector3d kRobertsonAt40(0.7158270687, 9.185534764e-6, 0.2841637457);

void robertsonRhs(double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> yd) {
  yd[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
  yd[2] = 3e7 * y[1] * y[1];
  yd[1] = -yd[0] - yd[2];
}

Eigen::VectorXd runTo(Integrator& integrator, double t) {
  Eigen::VectorXd x;
  while (integrator.time() < t) integrator.step();
  integrator.interpolate(t, x);
  return x;
}

void printStats(const char* what, const SolverStats& s) {
  std::printf(
      "  %s: %ld steps, %ld rejected, %ld Newton (%ld failures), %ld Jacobians, %ld factorizations, %ld rhs "
      "(%ld for Jacobians)\n",
      what, s.steps, s.rejected_steps, s.newton_iterations, s.newton_failures, s.jacobian_evaluations, s.factorizations,
      s.rhs_evaluations, s.jacobian_rhs_evaluations);
}

}  // namespace

// BDF1 (backward Euler) is first order: IDA with IDASetMaxOrd(1) and a fixed step.
TEST(IdaValidation, FixedStepBackwardEulerIsFirstOrder) {
  expectOrder(1);
  // Error constant: backward Euler's amplification 1 / (1 - h lambda) (Hairer & Wanner II, sec. IV.3) on
  // lambda = -zeta w +- i w_d damps by an extra h w^2 (1 - 2 zeta^2) / 2 per unit time, so at t = 1 the
  // error is ~ |x(1)| h w^2 (1 - 2 zeta^2) / 2 (the phase error is O(h^2)): 0.01605 at h = 1/640.
  const double h = 1.0 / 640, w = railflex::solver::testing::kOmega, zeta = railflex::solver::testing::kZeta;
  const double predicted = std::abs(oscillatorExact(1.0)) * h * w * w * (1 - 2 * zeta * zeta) / 2;
  const double measured = idaFixedStepErrorAtOne(640, 1);
  std::printf("IDA backward Euler h = 1/640: error %.4g, predicted %.4g\n", measured, predicted);
  EXPECT_NEAR(measured / predicted, 1.0, 0.05);
}

// BDF2 is second order (IDA starts with one BDF1 step, an O(h^2) contribution).
TEST(IdaValidation, FixedStepBdf2IsSecondOrder) {
  expectOrder(2);
}

// Under error control (orders 1-5) the global error follows the tolerance, though not decade by decade
// (order and step choices change): measured, the maximum error over 0-3 s is 0.9-7 rtol for rtol =
// 1e-4 ... 1e-8; required below 10 rtol, and falling by more than 1000x over the four decades.
TEST(IdaValidation, GlobalErrorFollowsTheTolerance) {
  double first = 0, last = 0;
  for (double rtol : {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
    Eigen::VectorXd x0(2), x;
    x0 << 1.0, 0.0;
    auto ida = makeIdaIntegrator(OdeProblem{2, oscillatorRhs, {}}, settings(rtol, 1e-2 * rtol, 0.1, 3.0), 0.0, x0,
                                 idaOptions(IdaLinearSolver::kDense));
    double max_err = 0;
    for (int i = 1; i <= 300; ++i) {
      const double t = 0.01 * i;
      max_err = std::max(max_err, std::abs(runTo(*ida, t)[0] - oscillatorExact(t)));
    }
    std::printf("IDA damped oscillator rtol %.0e: max error %.3g = %.2f rtol, %ld steps\n", rtol, max_err,
                max_err / rtol, ida->stats().steps);
    EXPECT_LT(max_err, 10 * rtol) << "rtol " << rtol;
    if (first == 0) first = max_err;
    last = max_err;
  }
  EXPECT_GT(first / last, 1000);
}

TEST(IdaValidation, RobertsonKineticsMatchesReferenceWithDenseAndKlu) {
  Eigen::VectorXd y0(3);
  y0 << 1.0, 0.0, 0.0;
  const auto s = settings(1e-6, 1e-10, 100.0, 40.0);
  std::printf("Robertson t = 40, rtol 1e-6, atol 1e-10, relative errors vs Hairer-Wanner:\n");
  Eigen::VectorXd results[3];
  const char* names[3] = {"ida_dense", "ida_klu", "park"};
  for (int k = 0; k < 3; ++k) {
    std::unique_ptr<Integrator> integrator =
        k == 2 ? makeParkIntegrator(3, robertsonRhs, s, 0.0, y0)
               : makeIdaIntegrator(OdeProblem{3, robertsonRhs, {}}, s, 0.0, y0,
                                   idaOptions(k == 0 ? IdaLinearSolver::kDense : IdaLinearSolver::kKlu));
    results[k] = runTo(*integrator, 40.0);
    const Eigen::VectorXd& y = results[k];
    std::printf("  %s: %.3g %.3g %.3g\n", names[k], std::abs(y[0] / kRobertsonAt40[0] - 1),
                std::abs(y[1] / kRobertsonAt40[1] - 1), std::abs(y[2] / kRobertsonAt40[2] - 1));
    printStats(names[k], integrator->stats());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i] / kRobertsonAt40[i], 1.0, 1e-4) << names[k] << " component " << i;
    EXPECT_LT(integrator->stats().steps, 2000) << names[k];
  }
  // Park and IDA agree with each other as well as each with the reference.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(results[2][i] / results[0][i], 1.0, 2e-4) << "component " << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(results[1][i] / results[0][i], 1.0, 1e-6) << "component " << i;
}

// The same kinetics as the index-1 DAE of the SUNDIALS example idaRoberts_dns: two differential
// equations and the conservation y1 + y2 + y3 = 1 as algebraic equation.
TEST(IdaValidation, RobertsonAsDaeMatchesReference) {
  DaeProblem dae;
  dae.n = 3;
  dae.residual = [](double, const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& yp,
                    Eigen::Ref<Eigen::VectorXd> r) {
    r[0] = yp[0] - (-0.04 * y[0] + 1e4 * y[1] * y[2]);
    r[1] = yp[1] - (0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] * y[1]);
    r[2] = y[0] + y[1] + y[2] - 1.0;
  };
  dae.differential = {true, true, false};
  Eigen::VectorXd y0(3), yp0(3);
  y0 << 1.0, 0.0, 0.0;
  yp0 << -0.04, 0.04, 0.0;  // consistent: y3' is free, set to the rate of the conservation
  for (auto solver : {IdaLinearSolver::kDense, IdaLinearSolver::kKlu}) {
    auto ida = makeIdaIntegrator(dae, settings(1e-6, 1e-10, 100.0, 40.0), 0.0, y0, yp0, idaOptions(solver));
    const Eigen::VectorXd y = runTo(*ida, 40.0);
    const char* name = solver == IdaLinearSolver::kDense ? "DAE dense" : "DAE KLU";
    std::printf("Robertson DAE t = 40 (%s): relative errors %.3g %.3g %.3g, conservation error %.2g\n", name,
                std::abs(y[0] / kRobertsonAt40[0] - 1), std::abs(y[1] / kRobertsonAt40[1] - 1),
                std::abs(y[2] / kRobertsonAt40[2] - 1), std::abs(y.sum() - 1.0));
    printStats(name, ida->stats());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i] / kRobertsonAt40[i], 1.0, 1e-4) << name << " component " << i;
    EXPECT_LT(std::abs(y.sum() - 1.0), 1e-10) << name;  // the algebraic equation holds to Newton accuracy
  }
}

// Same damped oscillator, same tolerances: IDA (dense and KLU), Park and CVODE agree with the exact
// response and each other within their accuracy.
TEST(IdaValidation, AgreesWithParkAndCvodeOnDampedOscillator) {
  const auto s = settings(1e-6, 1e-8, 0.01, 3.0);
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  auto ida = makeIdaIntegrator(OdeProblem{2, oscillatorRhs, {}}, s, 0.0, x0, idaOptions(IdaLinearSolver::kDense));
  auto klu = makeIdaIntegrator(OdeProblem{2, oscillatorRhs, {}}, s, 0.0, x0, idaOptions(IdaLinearSolver::kKlu));
  auto park = makeParkIntegrator(2, oscillatorRhs, s, 0.0, x0);
  auto cvode = makeCvodeIntegrator(2, oscillatorRhs, s, 0.0, x0);
  double err_ida = 0, err_park = 0, diff_park = 0, diff_cvode = 0, diff_klu = 0;
  for (int i = 1; i <= 300; ++i) {
    const double t = 0.01 * i;
    const double xi = runTo(*ida, t)[0], xk = runTo(*klu, t)[0], xp = runTo(*park, t)[0], xc = runTo(*cvode, t)[0];
    err_ida = std::max(err_ida, std::abs(xi - oscillatorExact(t)));
    err_park = std::max(err_park, std::abs(xp - oscillatorExact(t)));
    diff_park = std::max(diff_park, std::abs(xi - xp));
    diff_cvode = std::max(diff_cvode, std::abs(xi - xc));
    diff_klu = std::max(diff_klu, std::abs(xi - xk));
  }
  std::printf(
      "Damped oscillator rtol 1e-6: IDA max error %.3g, Park %.3g; IDA-Park %.3g, IDA-CVODE %.3g, dense-KLU %.3g\n",
      err_ida, err_park, diff_park, diff_cvode, diff_klu);
  printStats("ida_dense", ida->stats());
  printStats("ida_klu", klu->stats());
  printStats("park", park->stats());
  EXPECT_LT(err_ida, 2e-5);
  EXPECT_LT(diff_park, 2e-4);   // Park's own error dominates (second order)
  EXPECT_LT(diff_cvode, 2e-5);  // both BDF, both within their error
  // Same method; the LUs differ in rounding (KLU prefers diagonal pivots), which after ~120 steps flips
  // a step-size decision: the two runs then differ within their tolerance (measured 5e-7).
  EXPECT_LT(diff_klu, 2e-6);
}
