#pragma once
// The damped oscillator the integrator tests share: x'' + 2 zeta w x' + w^2 x = 0, w = 2 pi rad/s,
// zeta = 0.1, x(0) = 1, v(0) = 0; exact response e.g. Rao, Mechanical Vibrations, 5th ed., eq. 2.72.
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "core/solver/integrator.h"

namespace railflex::solver::testing {

inline constexpr double kOmega = 2 * std::numbers::pi, kZeta = 0.1;

inline void oscillatorRhs(double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) {
  xd[0] = x[1];
  xd[1] = -kOmega * kOmega * x[0] - 2 * kZeta * kOmega * x[1];
}

inline double oscillatorExact(double t) {
  const double wd = kOmega * std::sqrt(1 - kZeta * kZeta);
  return std::exp(-kZeta * kOmega * t) * (std::cos(wd * t) + kZeta * kOmega / wd * std::sin(wd * t));
}

// Integrator settings of the tests in one call.
inline IntegratorSettings settings(double rtol, double atol, double max_step, double end) {
  IntegratorSettings s;
  s.rtol = rtol;
  s.atol = atol;
  s.max_step = max_step;
  s.end_time = end;
  return s;
}

}  // namespace railflex::solver::testing
