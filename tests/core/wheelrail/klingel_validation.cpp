// Validation of the rigid-wheelset simulation (core/wheelrail/conical_contact, core/engine):
// Klingel's kinematic oscillation of a free wheelset with conical treads.
//
// Reference: W. Klingel, "Ueber den Lauf der Eisenbahnwagen auf gerader Bahn", Organ fuer die
// Fortschritte des Eisenbahnwesens 38 (1883) 113-123; as restated in A.H. Wickens, "Fundamentals of
// Rail Vehicle Dynamics" (2003), section 2.2: wavelength L = 2 pi sqrt(r0 s / lambda), with r0 the
// nominal rolling radius, s half the lateral distance of the contact points, lambda the conicity.
// The kinematic relation holds as the creep forces needed for the wheelset's inertia vanish, i.e.
// at low speed; the issue sets 1 % at low speed. Klingel's formula is the first-order theory: the
// exact geometry of a rolled cone on a knife-edge rail adds terms of order lambda^2 and lambda r0 / s
// (the simulation measured +0.11 % at lambda = 0.05, +0.46 % at 0.1 and +1.8 % at 0.2), so the 1 %
// check applies to lambda <= 0.1, and a second test shows the deviation is of second order.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "test_support.h"

using namespace railflex;

namespace {

// Distance travelled per full lateral oscillation, from the zero crossings of y(x).
double measuredWavelength(double speed, double conicity, double radius, double contact_distance) {
  auto scenario = model::loadScenario(railflex::testing::exampleScenario());
  scenario.simulation.speed = speed;
  scenario.simulation.end_time = 60.0 / speed;  // about five wavelengths
  scenario.wheelsets[0].conicity = conicity;
  scenario.wheelsets[0].radius = radius;
  scenario.wheelsets[0].contact_distance = contact_distance;
  const auto model = engine::Model::finalize(scenario);
  engine::State state = engine::initialState(*model);
  Monitor monitor;
  std::vector<double> crossings;  // x at which y changes sign
  double x_prev = state.x[0], y_prev = state.x[1];
  const double dt = 1e-3 * 5.0 / speed;
  for (double t = dt; t <= model->endTime(); t += dt) {
    engine::advance(*model, state, t, monitor);
    const double x = state.x[0], y = state.x[1];
    if ((y_prev > 0) != (y > 0)) crossings.push_back(x_prev + (x - x_prev) * y_prev / (y_prev - y));
    x_prev = x, y_prev = y;
  }
  EXPECT_GE(crossings.size(), 6u);
  // Skip the first crossing (start-up transient of the vertical contact) and average the rest.
  return 2.0 * (crossings.back() - crossings[1]) / static_cast<double>(crossings.size() - 2);
}

double klingel(double conicity, double radius, double contact_distance) {
  return 2 * std::numbers::pi * std::sqrt(radius * 0.5 * contact_distance / conicity);
}

}  // namespace

TEST(KlingelValidation, WavelengthAtLowSpeedWithinOnePercent) {
  for (double conicity : {0.05, 0.1}) {
    const double reference = klingel(conicity, 0.46, 1.5);
    const double measured = measuredWavelength(3.0, conicity, 0.46, 1.5);
    EXPECT_NEAR(measured / reference, 1.0, 0.01)
        << "conicity " << conicity << ": L = " << measured << " m, Klingel " << reference << " m";
  }
}

TEST(KlingelValidation, WavelengthScalesWithRadiusAndGauge) {
  // Same formula for another wheel radius and contact distance (metre gauge wheelset).
  const double reference = klingel(0.05, 0.375, 1.06);
  EXPECT_NEAR(measuredWavelength(2.0, 0.05, 0.375, 1.06) / reference, 1.0, 0.01);
}

TEST(KlingelValidation, DeviationFromFirstOrderTheoryIsSecondOrderInConicity) {
  // Halving lambda must cut the relative deviation about four times (between 3 and 5).
  const double d1 = measuredWavelength(3.0, 0.2, 0.46, 1.5) / klingel(0.2, 0.46, 1.5) - 1;
  const double d2 = measuredWavelength(3.0, 0.1, 0.46, 1.5) / klingel(0.1, 0.46, 1.5) - 1;
  EXPECT_GT(d1 / d2, 3.0) << d1 << " " << d2;
  EXPECT_LT(d1 / d2, 5.0) << d1 << " " << d2;
}
