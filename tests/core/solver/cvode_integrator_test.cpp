// CVODE wrapper: bad settings are refused with a SystemError, and a setup that fails half-way frees what
// it allocated (checked under valgrind/ASan; the test itself checks the error and that a good setup
// after it still works).
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/solver/integrator.h"

namespace railflex::solver {
namespace {

IntegratorSettings cvodeSettings(double rtol, double atol) {
  IntegratorSettings s;
  s.method = "cvode_bdf";
  s.rtol = rtol;
  s.atol = atol;
  s.max_step = 0.1;
  s.end_time = 1.0;
  return s;
}

void decay(double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) { xd = -x; }

TEST(CvodeIntegrator, NegativeToleranceFailsInSetUp) {
  const Eigen::VectorXd x0 = Eigen::VectorXd::Ones(3);
  // CVodeSStolerances refuses negative tolerances after the vectors, the context and CVODE's memory exist.
  EXPECT_THROW(makeIntegrator(OdeProblem{3, decay, {}}, cvodeSettings(-1e-6, 1e-9), 0.0, x0), SystemError);
}

TEST(CvodeIntegrator, StateOfTheWrongSizeIsAnError) {
  const Eigen::VectorXd x0 = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(makeIntegrator(OdeProblem{3, decay, {}}, cvodeSettings(1e-6, 1e-9), 0.0, x0), SystemError);
}

TEST(CvodeIntegrator, ExponentialDecayAfterAFailedSetUp) {
  const Eigen::VectorXd x0 = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(makeIntegrator(OdeProblem{3, decay, {}}, cvodeSettings(-1.0, 1e-9), 0.0, x0), SystemError);
  auto cvode = makeIntegrator(OdeProblem{3, decay, {}}, cvodeSettings(1e-9, 1e-12), 0.0, x0);
  while (cvode->time() < 1.0) cvode->step();
  Eigen::VectorXd x;
  cvode->interpolate(1.0, x);
  // x' = -x: x(1) = e^-1; BDF at rtol 1e-9 keeps the global error near 1e-8.
  EXPECT_NEAR(x[0], std::exp(-1.0), 1e-7);
}

}  // namespace
}  // namespace railflex::solver
