// Unit tests of core/solver/ida_integrator.cpp (SUNDIALS IDA, Hindmarsh et al., ACM TOMS 31 (2005)
// 363-396) and of the integrator factory: analytic linear problems (x = exp(-t); the damped oscillator,
// e.g. Rao, Mechanical Vibrations, sec. 2.6), dense and KLU giving the same solution, sparse Jacobian
// patterns, statistics and failure reporting.
#include <cmath>

#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/solver/ida_integrator.h"
#include "core/solver/park_integrator.h"
#include "core/solver/sparsity_detection.h"
#include "oscillator_problem.h"

using namespace railflex;
using namespace railflex::solver;

namespace {

using railflex::solver::testing::oscillatorExact;
using railflex::solver::testing::oscillatorRhs;

IntegratorSettings settings(const std::string& method, double rtol, double atol, double max_step, double end) {
  IntegratorSettings s;
  s.method = method;
  s.rtol = rtol;
  s.atol = atol;
  s.max_step = max_step;
  s.end_time = end;
  return s;
}

// N unit masses in a chain, springs k between neighbours and to the walls, light damping: df/dx has
// the pattern [0 I; K C] with tridiagonal K and C.
constexpr int kChainMasses = 20;
void chainRhs(double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) {
  const int m = kChainMasses;
  const double k = 400.0, c = 0.5;
  for (int i = 0; i < m; ++i) {
    const double left = i > 0 ? x[i - 1] : 0.0, right = i + 1 < m ? x[i + 1] : 0.0;
    const double vl = i > 0 ? x[m + i - 1] : 0.0, vr = i + 1 < m ? x[m + i + 1] : 0.0;
    xd[i] = x[m + i];
    xd[m + i] = k * (left - 2 * x[i] + right) + c * (vl - 2 * x[m + i] + vr);
  }
}
SparsityPattern chainPattern() {
  const int m = kChainMasses;
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < m; ++i) {
    e.emplace_back(i, m + i);
    for (int j = std::max(0, i - 1); j <= std::min(m - 1, i + 1); ++j) {
      e.emplace_back(m + i, j);
      e.emplace_back(m + i, m + j);
    }
  }
  return SparsityPattern::fromEntries(2 * m, e);
}
Eigen::VectorXd chainInitial() {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * kChainMasses);
  for (int i = 0; i < kChainMasses; ++i) x0[i] = std::sin(3.0 * (i + 1) / (kChainMasses + 1));
  return x0;
}

Eigen::VectorXd runTo(Integrator& integrator, double t) {
  Eigen::VectorXd x;
  while (integrator.time() < t) integrator.step();
  integrator.interpolate(t, x);
  return x;
}

}  // namespace

TEST(IdaIntegrator, ScalarDecayMatchesExponential) {
  for (const char* method : {"ida_dense", "ida_klu"}) {
    Eigen::VectorXd x0(1);
    x0 << 1.0;
    auto ida = makeIntegrator(
        1, [](double, const auto& x, auto xd) { xd[0] = -x[0]; }, settings(method, 1e-8, 1e-10, 0.1, 2.0), 0.0, x0);
    for (double t : {0.5, 1.0, 2.0}) EXPECT_NEAR(runTo(*ida, t)[0], std::exp(-t), 1e-7) << method << " t = " << t;
    EXPECT_DOUBLE_EQ(ida->time(), 2.0);  // never beyond the end time
    EXPECT_DOUBLE_EQ(ida->step(), 2.0);  // and no further step there
  }
}

TEST(IdaIntegrator, DenseAndKluGiveTheSameSolution) {
  const auto x0 = chainInitial();
  OdeProblem problem{2 * kChainMasses, chainRhs, chainPattern};
  auto dense = makeIntegrator(problem, settings("ida_dense", 1e-7, 1e-9, 0.01, 1.0), 0.0, x0);
  auto klu = makeIntegrator(problem, settings("ida_klu", 1e-7, 1e-9, 0.01, 1.0), 0.0, x0);
  for (double t = 0.1; t <= 1.0 + 1e-12; t += 0.1) {
    const Eigen::VectorXd a = runTo(*dense, t), b = runTo(*klu, t);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9) << "t = " << t;
  }
  EXPECT_EQ(dense->stats().steps, klu->stats().steps);
}

TEST(IdaIntegrator, SparsePatternCutsJacobianEvaluationsNotAccuracy) {
  const auto x0 = chainInitial();
  auto sparse = makeIntegrator(OdeProblem{2 * kChainMasses, chainRhs, chainPattern},
                               settings("ida_klu", 1e-7, 1e-9, 0.01, 1.0), 0.0, x0);
  auto dense =
      makeIntegrator(OdeProblem{2 * kChainMasses, chainRhs, {}}, settings("ida_klu", 1e-7, 1e-9, 0.01, 1.0), 0.0, x0);
  EXPECT_LT((runTo(*sparse, 1.0) - runTo(*dense, 1.0)).cwiseAbs().maxCoeff(), 1e-9);
  const SolverStats s = sparse->stats(), d = dense->stats();
  ASSERT_GT(s.jacobian_evaluations, 0);
  // Colouring of [0 I; K C] with tridiagonal K, C: 6 groups (3 position + 3 velocity), plus f(x) itself.
  EXPECT_EQ(s.jacobian_rhs_evaluations, s.jacobian_evaluations * 7);
  EXPECT_EQ(d.jacobian_rhs_evaluations, d.jacobian_evaluations * (2 * kChainMasses + 1));
}

TEST(IdaIntegrator, ParkUsesTheSparsePatternToo) {
  const auto x0 = chainInitial();
  ParkOptions opt;
  const auto s = settings("park", 1e-6, 1e-9, 0.01, 0.5);
  auto sparse = makeParkIntegrator(OdeProblem{2 * kChainMasses, chainRhs, chainPattern}, s, 0.0, x0, opt);
  auto dense = makeParkIntegrator(OdeProblem{2 * kChainMasses, chainRhs, {}}, s, 0.0, x0, opt);
  // Same Jacobian up to rounding (the grouped differences are bitwise the plain ones here).
  EXPECT_LT((runTo(*sparse, 0.5) - runTo(*dense, 0.5)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(sparse->stats().jacobian_rhs_evaluations, sparse->stats().jacobian_evaluations * 7);
}

TEST(IdaIntegrator, DetectedSparsityOfTheChainIsItsPattern) {
  const SparsityPattern detected = detectSparsity(2 * kChainMasses, chainRhs, 0.0, chainInitial());
  const SparsityPattern exact = chainPattern();
  EXPECT_EQ(detected.columnStart(), exact.columnStart());
  EXPECT_EQ(detected.rows(), exact.rows());
  EXPECT_EQ(colourColumns(detected).groups, 6);
}

TEST(IdaIntegrator, StatisticsAreConsistent) {
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  auto ida = makeIntegrator(2, oscillatorRhs, settings("ida_dense", 1e-6, 1e-8, 0.01, 3.0), 0.0, x0);
  EXPECT_NEAR(runTo(*ida, 3.0)[0], oscillatorExact(3.0), 1e-4);
  const SolverStats s = ida->stats();
  EXPECT_GT(s.steps, 100);
  EXPECT_GE(s.newton_iterations, s.steps);
  EXPECT_GT(s.jacobian_evaluations, 0);
  EXPECT_LE(s.jacobian_evaluations, s.factorizations);  // df/dx is reused across refactorizations
  EXPECT_EQ(s.jacobian_rhs_evaluations, 3 * s.jacobian_evaluations);
  EXPECT_GT(s.rhs_evaluations, s.newton_iterations);
  EXPECT_GT(s.last_step, 0);
  EXPECT_GE(s.rhs_seconds, 0);
  EXPECT_GE(s.solver_seconds, s.jacobian_seconds);
  EXPECT_GE(s.solver_seconds, s.linear_solver_seconds * 0.99);
  EXPECT_GT(s.linear_solver_seconds, 0);
}

// x' = -k(t) x with k jumping from 1 to 1e4 s^-1 at t = 0.5 s: the reused df/dx (k = 1) makes Newton
// diverge after the jump; the failure must refresh it (not only cut the step) and the solution decay.
TEST(IdaIntegrator, StaleJacobianIsRefreshedOnConvergenceTrouble) {
  for (const char* method : {"ida_dense", "ida_klu", "park"}) {
    Eigen::VectorXd x0(1);
    x0 << 1.0;
    auto integrator = makeIntegrator(
        1, [](double t, const auto& x, auto xd) { xd[0] = -(t < 0.5 ? 1.0 : 1e4) * x[0]; },
        settings(method, 1e-6, 1e-9, 0.1, 1.0), 0.0, x0);
    EXPECT_NEAR(runTo(*integrator, 0.45)[0], std::exp(-0.45), 5e-5) << method;  // Park: 1e-5
    const long before = integrator->stats().jacobian_evaluations;
    EXPECT_LT(std::abs(runTo(*integrator, 1.0)[0]), 1e-8) << method;
    EXPECT_GT(integrator->stats().jacobian_evaluations, before) << method;
  }
}

TEST(IdaIntegrator, UnknownMethodNamesTheChoices) {
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  try {
    makeIntegrator(
        1, [](double, const auto&, auto xd) { xd[0] = 0; }, settings("ida_sparse", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ida_sparse"), std::string::npos) << what;
    EXPECT_NE(what.find("ida_klu"), std::string::npos) << what;
    EXPECT_NE(what.find("/simulation/integrator"), std::string::npos) << what;
  }
}

TEST(IdaIntegrator, PatternOfTheWrongSizeIsAnError) {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2);
  OdeProblem problem{2, oscillatorRhs, [] { return SparsityPattern::dense(3); }};
  EXPECT_THROW(makeIntegrator(problem, settings("ida_klu", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0), SystemError);
  EXPECT_THROW(makeIntegrator(problem, settings("park", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0), SystemError);
}

TEST(IdaIntegrator, ExceptionOfTheRightHandSideReachesTheCaller) {
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  auto ida = makeIntegrator(
      1,
      [](double t, const auto& x, auto xd) {
        if (t > 0.5) throw NumericalError(t, "contact", "wheel lifted");
        xd[0] = -x[0];
      },
      settings("ida_dense", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0);
  try {
    runTo(*ida, 1.0);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("wheel lifted"), std::string::npos) << e.what();
  }
}

TEST(IdaIntegrator, NonFiniteRatesAreReported) {
  Eigen::VectorXd x0(1);
  x0 << 1.0;
  // Finite for the first 30 evaluations, then not at all (a state-dependent NaN would let IDA creep up
  // to it with ever smaller steps).
  int calls = 0;
  auto ida = makeIntegrator(
      1, [&calls](double, const auto& x, auto xd) { xd[0] = ++calls > 30 ? NAN : -x[0]; },
      settings("ida_klu", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0);
  try {
    runTo(*ida, 1.0);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("IDA"), std::string::npos) << e.what();
    EXPECT_GT(e.time(), 0.0);
  }
}

TEST(IdaIntegrator, BadOptionsAreRejected) {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2);
  IdaOptions opt;
  opt.max_order = 6;
  EXPECT_THROW(makeIdaIntegrator(OdeProblem{2, oscillatorRhs, {}}, settings("", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0, opt),
               SystemError);
  EXPECT_THROW(
      makeIdaIntegrator(OdeProblem{2, oscillatorRhs, {}}, settings("", 1e-6, 1e-9, 0.0, 1.0), 0.0, x0, IdaOptions{}),
      SystemError);
}

TEST(IdaIntegrator, DaeWithInconsistentSizesIsAnError) {
  DaeProblem dae;
  dae.n = 2;
  dae.residual = [](double, const auto& x, const auto& xd, auto r) { r = xd - x; };
  const Eigen::VectorXd x0 = Eigen::VectorXd::Ones(2), xd_bad = Eigen::VectorXd::Ones(3);
  // Fails half-way through creating IDA: what was created is released (checked by ASan builds).
  EXPECT_THROW(makeIdaIntegrator(dae, settings("", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0, xd_bad, IdaOptions{}), SystemError);
  dae.differential = {true};
  EXPECT_THROW(makeIdaIntegrator(dae, settings("", 1e-6, 1e-9, 0.1, 1.0), 0.0, x0, x0, IdaOptions{}), SystemError);
  dae.differential = {true, true};
  auto ida = makeIdaIntegrator(dae, settings("", 1e-8, 1e-10, 0.1, 1.0), 0.0, x0, x0, IdaOptions{});
  EXPECT_NEAR(runTo(*ida, 1.0)[0], std::exp(1.0), 1e-6);
}
