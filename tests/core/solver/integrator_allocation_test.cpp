// The integrators' steps allocate nothing once started (DESIGN: no allocation in the per-step work):
// Park's method and SUNDIALS IDA with its dense and KLU linear solvers, counted by interposing malloc.
#include <gtest/gtest.h>

#include "allocation_counter.h"

#include "core/solver/ida_integrator.h"
#include "core/solver/park_integrator.h"
#include "oscillator_problem.h"

using namespace railflex::solver;

namespace {

using railflex::solver::testing::oscillatorRhs;

using railflex::solver::testing::settings;

}  // namespace

TEST(ParkIntegrator, StepsAllocateNothing) {
  const auto s = settings(1e-6, 1e-9, 0.01, 10.0);
  Eigen::VectorXd x0(2), x(2);
  x0 << 1.0, 0.0;
  auto park = makeParkIntegrator(2, oscillatorRhs, s, 0.0, x0);
  if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  for (int i = 0; i < 20; ++i) park->step();  // start-up done
  // Accepted and rejected steps, Jacobian refreshes, refactorizations and interpolation.
  EXPECT_EQ(railflex::testing::countAllocations([&] {
              for (int i = 0; i < 500; ++i) {
                const double t = park->step();
                park->interpolate(t, x);
              }
            }),
            0);
  // The counter sees Eigen's allocations.
  EXPECT_GT(railflex::testing::countAllocations([] {
              Eigen::VectorXd probe(3);
              probe.setZero();
            }),
            0);
  EXPECT_GT(park->stats().factorizations, 2);
  EXPECT_GT(park->stats().rejected_steps, 0);
}

TEST(IdaIntegrator, StepsAllocateNothing) {
  for (auto solver : {IdaLinearSolver::kDense, IdaLinearSolver::kKlu}) {
    IdaOptions opt;
    opt.linear_solver = solver;
    Eigen::VectorXd x0(2), x(2);
    x0 << 1.0, 0.0;
    auto ida = makeIdaIntegrator(OdeProblem{2, oscillatorRhs, {}}, settings(1e-6, 1e-9, 0.01, 10.0), 0.0, x0, opt);
    if (!railflex::testing::kAllocationCounting) GTEST_SKIP() << "malloc is the sanitizer's in this build";
    for (int i = 0; i < 20; ++i) ida->step();  // first factorization (KLU's symbolic analysis) done
    EXPECT_EQ(railflex::testing::countAllocations([&] {
                for (int i = 0; i < 500; ++i) {
                  const double t = ida->step();
                  ida->interpolate(t, x);
                }
              }),
              0);
    EXPECT_GT(ida->stats().factorizations, 2);
  }
}
