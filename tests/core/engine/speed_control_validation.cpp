// Validation of the speed controller (simulation.speed_control "traction", docs/scenario.md "Constant speed")
// on the curve bogie example (examples/curve-bogie.json: 20 m/s, straight to s = 20 m, clothoid to 60 m, the
// R = 600 m curve from 60 to 360 m, so from t = 3 s to the end of these runs):
//   - coasting, the bogie slows down in the curve; with traction it holds the target speed;
//   - Euler's law for each wheelset's spin about its axle in the steady state: the controller's torque equals
//     the moment of the longitudinal creep forces, sum over its wheels of rolling radius times fx;
//   - Newton's law along the track: the steady traction force equals the resistance that decelerates the
//     coasting bogie at the same place, the effective mass times its deceleration;
//   - on straight track (examples/bogie.json) the controller needs almost no torque;
//   - the controller's integral is part of the ODE state: a chunked or stopped-and-resumed run is the
//     straight run bit for bit with CVODE, IDA and Park;
//   - the start in equilibrium is the coasting one, the integral held at 0 out of its unknowns.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "test_support.h"

using namespace railflex;

namespace {

std::shared_ptr<const engine::Model> example(const char* name, double end_time, const char* mode,
                                             const char* integrator = "cvode_bdf") {
  auto document = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / name);
  document["simulation"]["end_time"] = end_time;
  document["simulation"]["integrator"] = integrator;
  document["simulation"]["speed_control"] = {{"mode", mode}};
  return engine::Model::finalize(model::scenarioFromJson(document, name));
}

// The channels of a run sampled every `interval` (the run advanced in chunks, which is the straight run).
struct Samples {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> values;
  const engine::Model* model = nullptr;
  double at(size_t k, const std::string& path) const {
    const int i = engine::findChannel(model->channels(), path);
    EXPECT_GE(i, 0) << path;
    return i >= 0 ? values[k][i] : NAN;
  }
  double speed(size_t k) const { return 0.5 * (at(k, "/wheelset1/vx") + at(k, "/wheelset2/vx")); }
};

Samples run(const engine::Model& model, double interval) {
  Samples s;
  s.model = &model;
  engine::State state = engine::initialState(model);
  Monitor monitor;
  const auto count = static_cast<int>(std::lround(model.endTime() / interval));
  for (int k = 0; k <= count; ++k) {
    if (k > 0) engine::advance(model, state, k * interval, monitor);
    Eigen::VectorXd v(static_cast<Eigen::Index>(model.channels().size()));
    model.evaluateChannels(state.t, state.x, v, state.track.get());
    s.t.push_back(state.t);
    s.values.push_back(std::move(v));
  }
  return s;
}

// The mass the traction force accelerates along the track: every body's mass plus each wheelset's rotary
// inertia about its axle over its radius squared (the default gains use the same).
double effectiveMass(const engine::Model& model) {
  double m = 0;
  for (const auto& w : model.scenario().wheelsets) m += w.mass + w.inertia.y() / (w.radius * w.radius);
  for (const auto& b : model.scenario().bodies) m += b.mass;
  return m;
}

constexpr const char* kWheelsets[] = {"wheelset1", "wheelset2"};
constexpr const char* kSides[] = {"left", "right"};

}  // namespace

TEST(SpeedControlValidation, CurveBogieHoldsItsSpeedWhereCoastingSlowsDown) {
  const auto coasting = example("curve-bogie.json", 12, "none");
  const auto traction = example("curve-bogie.json", 12, "traction");
  const Samples c = run(*coasting, 0.05), d = run(*traction, 0.05);
  const double target = traction->scenario().simulation.speed;
  const double drop = target - c.speed(c.t.size() - 1);
  // Coasting: 20 -> 19.717 m/s at 12 s (measured drop 0.283 m/s), most of it in the curve.
  EXPECT_GT(drop, 0.2) << "coasting speed at 12 s: " << c.speed(c.t.size() - 1);
  double worst = 0, worst_after = 0, worst_speed = 0;
  for (size_t k = 0; k < d.t.size(); ++k) {
    const double e = std::abs(d.at(k, "/speed_control/error"));
    worst = std::max(worst, e);
    // The controller's own error channel is the mean of the wheelsets' ds/dt; the body channels' vx agree.
    if (d.t[k] >= 4.0) worst_after = std::max(worst_after, e);
    if (d.t[k] >= 4.0) worst_speed = std::max(worst_speed, std::abs(target - d.speed(k)));
  }
  // Traction (time constant 1 s): the curve entry pulls the speed down by at most 0.0112 m/s (measured, about
  // t = 3.5 s); from t = 4 s, a second after the end of the transition, it stays within 0.008 m/s of the target
  // (measured 0.0080 error, 0.0082 with the wheelsets' vx), 3 % of the coasting drop; at 12 s 1.5e-5 m/s.
  EXPECT_LT(worst, 0.015);
  EXPECT_LT(worst_after, 0.01);
  EXPECT_LT(worst_speed, 0.01);
  EXPECT_LT(std::abs(d.at(d.t.size() - 1, "/speed_control/error")), 1e-3);
  std::cout << fmt::format(
      "coasting drop at 12 s {:.4f} m/s; traction: max |error| {:.5f} m/s, from 4 s {:.5f} m/s "
      "(vx {:.5f}), at 12 s {:.2e} m/s\n",
      drop, worst, worst_after, worst_speed, d.at(d.t.size() - 1, "/speed_control/error"));
}

TEST(SpeedControlValidation, SteadyCurvingTorqueBalancesTheCreepForcesAndTheCoastingResistance) {
  const auto coasting = example("curve-bogie.json", 12, "none");
  const auto traction = example("curve-bogie.json", 12, "traction");
  const Samples c = run(*coasting, 0.5), d = run(*traction, 0.5);
  const size_t end = d.t.size() - 1;
  const double r0 = traction->scenario().wheelsets[0].radius;
  const double torque = d.at(end, "/speed_control/torque"), force = d.at(end, "/speed_control/force");
  EXPECT_NEAR(torque, force * r0, 1e-9 * std::abs(torque));
  // Euler's law about each axle in the steady state (the spin rate changes by 1e-5 rad/s^2: 1e-3 N m): the
  // wheelset's share of the torque, T/2, equals the moment of its contact loads about the axle: the creep
  // forces fx at their rolling radii, sum of r fx over its wheels, plus the spin moments mz about the contact
  // normals, tilted in the y-z plane by the cone angle gamma = atan(conicity) to the inside of each wheel:
  // sin(gamma) (mz_left - mz_right) (the normal and lateral forces pass through the axle). Measured: T/2 =
  // 46.383 N m, r fx alone 45.365 and 45.131 N m (2.2 %, 2.7 % short), with the spin moments 46.377 and 46.390
  // N m: 0.02 %; tolerance 0.1 %.
  const double sin_gamma = std::sin(std::atan(traction->scenario().wheelsets[0].conicity));
  double sum_fx = 0;
  for (const char* w : kWheelsets) {
    double moment = 0;
    for (const char* side : kSides) {
      const double fx = d.at(end, fmt::format("/{}/contact/{}/fx", w, side));
      moment += d.at(end, fmt::format("/{}/contact/{}/rolling_radius", w, side)) * fx;
      sum_fx += fx;
    }
    moment += sin_gamma *
              (d.at(end, fmt::format("/{}/contact/left/mz", w)) - d.at(end, fmt::format("/{}/contact/right/mz", w)));
    EXPECT_NEAR(moment, 0.5 * torque, 1e-3 * 0.5 * torque) << w;
    std::cout << fmt::format("{}: T/2 = {:.3f} N m, moment of the contact loads {:.3f} N m\n", w, 0.5 * torque, moment);
  }
  // The plain sum of fx is not T/r0: the steering creep forces (+-14 kN on wheelset1, +-9 kN on wheelset2) act
  // at rolling radii that differ by ~1.5 mm, a moment of the order of T itself (measured: sum fx -4.8 N for
  // T/r0 = 201.7 N). The traction goes into the yaw-angle components of the lateral creep forces along the
  // track, which is the curving resistance; Newton's law along the track checks that below.
  std::cout << fmt::format("torque {:.3f} N m, T/r0 {:.3f} N, sum fx {:.3f} N\n", torque, torque / r0, sum_fx);
  // Newton's law along the track: the coasting bogie decelerates in the steady curve (t = 8..12 s) by
  // a = (v(8) - v(12)) / 4 under the curving resistance R = m_eff a; the controller's steady force supplies
  // R. Measured: F = 201.67 N, m_eff a = 7034 kg * 0.02863 m/s^2 = 201.37 N: 0.15 % (the coasting bogie is
  // slower by 0.2 m/s, which changes its creepages a little); tolerance 1 %.
  const size_t k8 = 16, k12 = c.t.size() - 1;
  ASSERT_DOUBLE_EQ(c.t[k8], 8.0);
  const double a = (c.speed(k8) - c.speed(k12)) / (c.t[k12] - c.t[k8]);
  const double resistance = effectiveMass(*coasting) * a;
  EXPECT_NEAR(force, resistance, 0.01 * resistance);
  std::cout << fmt::format(
      "steady traction force {:.2f} N, coasting resistance m_eff a = {:.0f} kg * {:.5f} m/s^2 = "
      "{:.2f} N\n",
      force, effectiveMass(*coasting), a, resistance);
}

TEST(SpeedControlValidation, StraightTrackNeedsAlmostNoTorque) {
  // examples/bogie.json: straight rigid track at 5 m/s, the bogie's lateral oscillation dies out.
  const auto model = example("bogie.json", 4, "traction");
  const Samples s = run(*model, 0.05);
  double worst = 0, worst_error = 0;
  for (size_t k = 0; k < s.t.size(); ++k) {
    worst = std::max(worst, std::abs(s.at(k, "/speed_control/torque")));
    worst_error = std::max(worst_error, std::abs(s.at(k, "/speed_control/error")));
  }
  const double weight_torque = 1e-3 * effectiveMass(*model) * 9.81 * model->scenario().wheelsets[0].radius;
  // Measured: max |torque| 1.47 N m (the start of the lateral oscillation), max |error| 1.8e-4 m/s, against
  // 31.7 N m, the torque of a rolling resistance of 0.1 % of the weight (limit: a tenth of it).
  EXPECT_LT(worst, 0.1 * weight_torque);
  EXPECT_LT(worst_error, 1e-3);
  std::cout << fmt::format(
      "straight: max |torque| {:.4f} N m (0.1 % rolling resistance: {:.1f} N m), max |error| "
      "{:.2e} m/s\n",
      worst, weight_torque, worst_error);
}

TEST(SpeedControlValidation, ChunkedAndResumedRunsEqualAStraightRunWithEveryIntegrator) {
  for (const char* integrator : {"cvode_bdf", "ida_dense", "park"}) {
    const auto model = example("curve-bogie.json", 3.5, "traction", integrator);
    Monitor monitor;
    engine::State straight = engine::initialState(*model);
    ASSERT_EQ(engine::advance(*model, straight, 3.5, monitor), engine::AdvanceStatus::Reached);
    const int z = model->system().speedControlState();
    ASSERT_EQ(z, model->system().stateSize() - 1);
    EXPECT_NE(straight.x[z], 0.0) << integrator << ": the integral state has not moved";
    engine::State chunked = engine::initialState(*model);
    for (int i = 1; i <= 7; ++i) engine::advance(*model, chunked, 0.5 * i, monitor);
    EXPECT_EQ(chunked.x, straight.x) << integrator << ": chunked advance differs from the straight run";
    struct StopOnce : Monitor {
      mutable int count = 0;
      bool stopRequested() const override { return ++count == 7; }
    } stop;
    engine::State resumed = engine::initialState(*model);
    ASSERT_EQ(engine::advance(*model, resumed, 3.5, stop), engine::AdvanceStatus::Stopped);
    ASSERT_EQ(engine::advance(*model, resumed, 3.5, monitor), engine::AdvanceStatus::Reached);
    EXPECT_EQ(resumed.x, straight.x) << integrator << ": a stopped and resumed run differs from the straight run";
    EXPECT_EQ(model->stateEntryName(z), "speed control integral of the speed error");
  }
}

TEST(SpeedControlValidation, StartsFromTheCoastingEquilibriumWithItsIntegralAtZero) {
  const auto coasting = example("curve-bogie.json", 1, "none");
  const auto traction = example("curve-bogie.json", 1, "traction");
  ASSERT_EQ(traction->scenario().simulation.initial_state, "equilibrium");
  const engine::State c = engine::initialState(*coasting), d = engine::initialState(*traction);
  ASSERT_EQ(d.x.size(), c.x.size() + 1);
  EXPECT_EQ(d.x.head(c.x.size()), c.x);
  EXPECT_EQ(d.x[d.x.size() - 1], 0.0);
  // Coasting keeps its channels; the controller's appear only with it.
  EXPECT_LT(engine::findChannel(coasting->channels(), "/speed_control/error"), 0);
  EXPECT_EQ(traction->channels().size(), coasting->channels().size() + 3);
}
