// Validation of the real-profile wheel-rail contact in the multibody engine (core/wheelrail/profile_contact,
// contact "model": "profile"): a free S1002 wheelset on 60E1 rails inclined 1:40.
//
// References:
// - Static equilibrium: at rest on straight track the two wheels carry the wheelset's weight, equally by
//   symmetry when centred.
// - Kinematic oscillation: W. Klingel (1883), restated by A.H. Wickens, "Fundamentals of Rail Vehicle
//   Dynamics" (2003) section 2.2, wavelength L = 2 pi sqrt(r0 e0 / lambda); for real profiles lambda is
//   the equivalent conicity at the oscillation's amplitude, the harmonic linearisation of the rolling
//   radius difference that EN 15302:2008 defines exactly so that this wavelength holds. Measured here:
//   see the test's tolerance comment.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "core/base/monitor.h"
#include "core/contact/conicity.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "test_support.h"

using namespace railflex;

namespace {

model::Scenario profileWheelset(double y0, double speed) {
  auto s = model::loadScenario(railflex::testing::exampleScenario());
  s.wheelsets[0].contact.model = "profile";
  s.wheelsets[0].contact.wheel_profile = "S1002";
  s.wheelsets[0].contact.rail_profile = "60E1";
  s.wheelsets[0].contact.rail_inclination = "1:40";
  s.wheelsets[0].initial.y = y0;
  s.simulation.speed = speed;
  return s;
}

double channel(const engine::Model& m, const Eigen::VectorXd& values, const std::string& path) {
  const int i = engine::findChannel(m.channels(), path);
  EXPECT_GE(i, 0) << path;
  return i >= 0 ? values[i] : 0.0;
}

TEST(ProfileContactValidation, CentredWheelsetCarriesItsWeightOnBothWheelsEqually) {
  const auto scenario = profileWheelset(0.0, 0.0);  // at rest: no creep forces
  const auto model = engine::Model::finalize(scenario);
  const engine::State state = engine::initialState(*model);
  Eigen::VectorXd v(static_cast<Eigen::Index>(model->channels().size()));
  model->evaluateChannels(state.t, state.x, v);
  const double weight = scenario.wheelsets[0].mass * scenario.simulation.gravity;
  const double fz_left = -channel(*model, v, "/wheelset1/rail/left/fz");
  const double fz_right = -channel(*model, v, "/wheelset1/rail/right/fz");
  // The resting pose is solved to 1e-6 of the load; the rolling wheelset's creep adds nothing vertical.
  EXPECT_NEAR((fz_left + fz_right) / weight, 1.0, 1e-4);
  EXPECT_NEAR(fz_left / fz_right, 1.0, 1e-6);
  const double fn_left = channel(*model, v, "/wheelset1/contact/left/fn");
  EXPECT_GT(fn_left, 0.45 * weight);
  // Tread contact of S1002 on 60E1 1:40: rolling radius near the nominal one, contact point near the
  // rail's centre line (+-0.75 m).
  EXPECT_NEAR(channel(*model, v, "/wheelset1/contact/left/rolling_radius"), 0.46, 2e-3);
  EXPECT_NEAR(channel(*model, v, "/wheelset1/contact/left/y"), 0.75, 0.02);
}

struct Oscillation {
  double wavelength = 0;  // distance per full lateral oscillation [m]
  double amplitude = 0;   // largest |y| after the first crossing [m]
  double lambda_e = 0;    // equivalent conicity of the model's pair at that amplitude
  double e0 = 0;          // half the lateral distance of the centred contact points [m]
  double r0 = 0;          // centred rolling radius [m]
  double roll_e = 0;      // equivalent roll coefficient at that amplitude [rad/m]
};

// Runs the free wheelset over 60 m and measures its lateral oscillation (as klingel_validation.cpp).
Oscillation measure(model::Scenario scenario) {
  const double speed = scenario.simulation.speed;
  scenario.simulation.end_time = 60.0 / speed;
  const auto model = engine::Model::finalize(scenario);
  engine::State state = engine::initialState(*model);
  Monitor monitor;
  std::vector<double> crossings;  // x where y changes sign
  double x_prev = state.x[0], y_prev = state.x[1];
  Oscillation o;
  const double dt = 2e-3;
  for (double t = dt; t <= model->endTime(); t += dt) {
    engine::advance(*model, state, t, monitor);
    const double x = state.x[0], y = state.x[1];
    if ((y_prev > 0) != (y > 0)) crossings.push_back(x_prev + (x - x_prev) * y_prev / (y_prev - y));
    if (crossings.size() >= 2) o.amplitude = std::max(o.amplitude, std::abs(y));
    x_prev = x, y_prev = y;
  }
  EXPECT_GE(crossings.size(), 4u) << "no oscillation";
  if (crossings.size() < 4) return o;
  o.wavelength = 2.0 * (crossings.back() - crossings[1]) / static_cast<double>(crossings.size() - 2);
  const auto& pair =
      dynamic_cast<const wheelrail::ProfileContactModel&>(*model->system().wheelsets()[0].contact).contact();
  const auto functions = contact::contactGeometryFunctions(pair);
  o.lambda_e = contact::equivalentConicity(functions, o.amplitude);
  const auto centred = functions.points[functions.points.size() / 2];
  o.e0 = 0.5 * (centred.y_contact_left - centred.y_contact_right);
  o.r0 = 0.5 * (centred.r_left + centred.r_right);
  // The roll's harmonic slope at the amplitude, as the equivalent conicity's: (2 / pi y) int roll sin t dt.
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double t = -std::numbers::pi / 2 + (i + 0.5) * std::numbers::pi / n, y = o.amplitude * std::sin(t);
    auto it = std::lower_bound(functions.points.begin(), functions.points.end(), y,
                               [](const contact::RigidContactPoint& p, double v) { return p.y < v; });
    if (it == functions.points.begin()) ++it;
    if (it == functions.points.end()) --it;
    const auto& p1 = *it;
    const auto& p0 = *(it - 1);
    const double roll = p0.roll + (p1.roll - p0.roll) * (y - p0.y) / (p1.y - p0.y);
    o.roll_e += 2.0 / (std::numbers::pi * o.amplitude) * roll * std::sin(t) * std::numbers::pi / n;
  }
  return o;
}

// Klingel's wavelength with the equivalent conicity, and with the wheelset's roll in the lateral
// kinematics. Pure rolling laterally means the wheel material at the contact, r0 below the axle, moves with
// the rail: y' + r0 roll' = V yaw, and with roll = Gamma_e y the first-order wavelength becomes
// L = 2 pi sqrt(r0 e0 (1 + r0 Gamma_e) / lambda_e). Klingel's own formula leaves the roll rate out (a
// coned wheelset on knife-edge rails gets the same factor back in its rolling radius difference, as
// lambda there is the cone's, not the rolled wheelset's; klingel_validation.cpp); the EN 15302 equivalent
// conicity comes from the Delta r function of the rolled wheelset, so the factor stays.
double klingel(const Oscillation& o) {
  return 2 * std::numbers::pi * std::sqrt(o.r0 * o.e0 / o.lambda_e);
}
double kinematicWavelength(const Oscillation& o) {
  return klingel(o) * std::sqrt(1 + o.r0 * o.roll_e);
}

}  // namespace

// A cone of conicity 0.1 on a rail head of 300 mm crown radius, as profile files: the profile contact
// must give the kinematic wavelength of the pair (Klingel's with the pair's equivalent conicity and the
// roll term, kinematicWavelength; the conical model meets Klingel to 1 %, klingel_validation.cpp).
// Measured: +0.0 % (and +3.2 % against Klingel's formula without the roll term, as that term predicts;
// -0.5 % before December 2026, when the contact left the roll rate out of the creepages).
TEST(ProfileContactValidation, ConicalProfilesRollAtKlingelsWavelength) {
  const auto dir = railflex::testing::scratchDir();
  {
    std::ofstream wheel(dir / "cone.csv");  // y [mm] outward, z [mm] up: the radius shrinks by 0.1 y
    for (int i = -70; i <= 65; ++i) wheel << i << "," << 0.1 * i << "\n";
    std::ofstream rail(dir / "crown.csv");  // crown of R = 300 mm over +-50 mm, gauge face 1:1 below it
    for (int i = -80; i <= 50; ++i) {
      const double y = i;
      rail << y << "," << (y > -50 ? -y * y / 600.0 : -2500.0 / 600.0 - (-50 - y)) << "\n";
    }
  }
  auto scenario = profileWheelset(0.002, 3.0);
  scenario.wheelsets[0].contact.wheel_profile = (dir / "cone.csv").string();
  scenario.wheelsets[0].contact.rail_profile = (dir / "crown.csv").string();
  scenario.wheelsets[0].contact.rail_inclination = "none";
  const Oscillation o = measure(scenario);
  EXPECT_NEAR(o.lambda_e, 0.1, 0.015) << "the pair's own conicity (the contact moves on the crown)";
  EXPECT_NEAR(o.wavelength / kinematicWavelength(o), 1.0, 0.005)
      << "L = " << o.wavelength << " m, kinematic " << kinematicWavelength(o) << " m (lambda " << o.lambda_e << ", e0 "
      << o.e0 << " m, roll " << o.roll_e << " rad/m)";
}

// S1002 on 60E1 1:40 at the EN 15302 reference amplitude: the wavelength against the kinematic one with
// the equivalent conicity and roll coefficient at the measured amplitude. The harmonic linearisation is
// only approximate for this strongly nonlinear pair (its equivalent conicity falls from 0.40 at 1 mm to
// 0.19 at 3 mm), the amplitude drifts during the run, and the contact-angle (gravitational and spin)
// forces act too; measured: see RecordProperty (-3.1 % against plain Klingel before the roll rate entered
// the creepages).
TEST(ProfileContactValidation, S1002WavelengthFollowsTheEquivalentConicity) {
  const Oscillation o = measure(profileWheelset(0.003, 3.0));
  RecordProperty("amplitude_mm", std::to_string(1e3 * o.amplitude));
  RecordProperty("wavelength_m", std::to_string(o.wavelength));
  RecordProperty("kinematic_m", std::to_string(kinematicWavelength(o)));
  std::printf("S1002: amplitude %.2f mm, L = %.3f m, kinematic %.3f m (%+.2f %%), Klingel %.3f m\n", 1e3 * o.amplitude,
              o.wavelength, kinematicWavelength(o), 100 * (o.wavelength / kinematicWavelength(o) - 1), klingel(o));
  EXPECT_NEAR(o.wavelength / kinematicWavelength(o), 1.0, 0.04)
      << "amplitude " << 1e3 * o.amplitude << " mm, equivalent conicity " << o.lambda_e << ": L = " << o.wavelength
      << " m, kinematic " << kinematicWavelength(o) << " m";
}

TEST(ProfileContactValidation, UnreadableProfileIsAnErrorAtItsField) {
  auto scenario = profileWheelset(0.0, 10.0);
  scenario.wheelsets[0].contact.wheel_profile = "no-such-wheel.prw";
  try {
    engine::Model::finalize(scenario);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/vehicle/wheelsets/0/contact/wheel_profile"), std::string::npos) << what;
    EXPECT_NE(what.find("no-such-wheel.prw"), std::string::npos) << what;
  }
}
