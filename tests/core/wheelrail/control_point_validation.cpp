// Validation of the control points of an elastic wheelset (core/wheelrail/control_point.*) and of the
// acceleration channels (core/engine/channel_table.cpp), in both approaches (Lagrange and Euler,
// euler_remap.h). The wheelset is the coarse Craig-Bampton model of elastic_wheelset_fixture.h.
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "elastic_wheelset_fixture.h"

using namespace railflex;
using railflex::testing::coarseWheelsetModal;
using railflex::testing::singleWheelsetScenario;
using railflex::testing::writeScenario;

namespace {

constexpr double kSpeed = 5.0, kRadius = 0.46, kRimRadius = 0.4616;

// The wheelset rolling at 5 m/s under two 1.5 t axle boxes, 30 % modal damping (the static deflection under the
// contact settles in a few ms), with a rotating and a fixed control point at the bottom of the left rim.
nlohmann::json rollingScenario(const std::string& approach, double end) {
  // A running-surface node of the fixture's mesh (radius 0.4616 m) at the bottom, and the same at the top.
  const nlohmann::json bottom = {0.0, 0.72, -kRimRadius}, top = {0.0, 0.72, kRimRadius};
  nlohmann::json s = singleWheelsetScenario({{"type", "elastic"},
                                             {"initial", {{"y", 0.0}}},
                                             {"elastic",
                                              {{"modal", coarseWheelsetModal().string()},
                                               {"approach", approach},
                                               {"damping_ratio", 0.3},
                                               {"control_nodes",
                                                {{{"name", "turning"}, {"point", bottom}},
                                                 {{"name", "under"}, {"point", bottom}, {"frame", "fixed"}},
                                                 {{"name", "over"}, {"point", top}, {"frame", "fixed"}}}}}}},
                                            end);
  s["simulation"]["integrator"] = "park";
  s["simulation"]["output_rate"] = 1000;
  for (int side : {1, -1}) {
    const std::string name = side > 0 ? "box_left" : "box_right";
    s["vehicle"]["bodies"].push_back({{"name", name}, {"mass", 1500.0}, {"inertia", {20.0, 20.0, 20.0}}});
    s["vehicle"]["joints"].push_back({{"name", name + "_bearing"},
                                      {"type", "revolute"},
                                      {"parent", "ws"},
                                      {"child", name},
                                      {"axis", "y"},
                                      {"position_parent", {0.0, side * 1.0, 0.0}},
                                      {"initial_velocity", {0, 0, 0, 0, 0, -kSpeed / kRadius}}});
  }
  return s;
}

struct Samples {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> values;
};

Samples run(const std::filesystem::path& file, double end, double every, const std::vector<std::string>& paths) {
  const auto model = engine::Model::load(file);
  engine::State state = engine::initialState(*model);
  Monitor monitor;
  Samples s;
  Eigen::VectorXd values(static_cast<Eigen::Index>(model->channels().size()));
  for (long i = 1; static_cast<double>(i) * every <= end + 1e-9; ++i) {
    engine::advance(*model, state, static_cast<double>(i) * every, monitor);
    model->evaluateChannels(state.t, state.x, values);
    s.t.push_back(state.t);
    for (const auto& p : paths) {
      const int c = engine::findChannel(model->channels(), p);
      EXPECT_GE(c, 0) << p;
      s.values[p].push_back(c >= 0 ? values[c] : NAN);
    }
  }
  return s;
}

}  // namespace

// Under the static loads (wheel load at the bottom of the rims, 1.5 t boxes on the journals), the points that
// stay under and over the axle see constant radial displacements (the rim's shift against the floating
// frame's origin as the axle bends, about 1e-5 m, and its compression at the contact), while the point that
// turns with the wheel sees them once per revolution: the under-value when it passes the bottom again, the
// over-value at the top (reference: the criterion; the geometry of rolling, one revolution =
// 2 pi r / v). Both approaches must show it: in the Lagrange one the fixed points are interpolated across the
// turning mesh, in the Euler one the rotating point across the still one. Also checked: the material's radial
// acceleration at the rim, -Omega^2 r (centripetal, the rolling kinematics). The run starts out of equilibrium
// (the boxes drop onto the journals): measured from 0.1 s. Measured (Lagrange / Euler): fixed point spread
// 3.0 % / 2.3 % of its mean (the Lagrange interpolation across the 15 deg sections ripples); rotating point at
// the bottom again within 0.7 % / 0.1 % of the fixed value, at the top 0.7 % / 0.06 %; radial acceleration
// within 0.19 % / 0.18 %. Bounds 3 %, 5 %, 5 %, 1 %.
TEST(ControlPointValidation, TheFixedPointSeesTheLoadAllTheTimeTheRotatingPointOncePerRevolution) {
  const auto dir = railflex::testing::scratchDir();
  const double revolution = 2 * std::numbers::pi * kRadius / kSpeed, end = 1.1 * revolution, every = 0.001;
  const std::vector<std::string> paths = {"/ws/elastic/turning/radial", "/ws/elastic/under/radial",
                                          "/ws/elastic/turning/a_radial", "/ws/elastic/under/a_radial",
                                          "/ws/elastic/over/radial"};
  for (const char* approach : {"lagrange", "euler"}) {
    const auto s =
        run(writeScenario(dir, fmt::format("{}.json", approach), rollingScenario(approach, end)), end, every, paths);
    const auto& turning = s.values.at(paths[0]);
    const auto& under = s.values.at(paths[1]);
    const auto& over = s.values.at(paths[4]);
    // The fixed points after the start: their means and spread.
    const size_t from = static_cast<size_t>(0.1 / every);
    double mean = 0, mean_over = 0, spread = 0;
    for (size_t i = from; i < under.size(); ++i) mean += under[i], mean_over += over[i];
    mean /= static_cast<double>(under.size() - from);
    mean_over /= static_cast<double>(under.size() - from);
    for (size_t i = from; i < under.size(); ++i) spread = std::max(spread, std::abs(under[i] - mean));
    const size_t at_bottom = static_cast<size_t>(std::lround(revolution / every)) - 1;
    const size_t at_top = static_cast<size_t>(std::lround(0.5 * revolution / every)) - 1;
    const double omega = kSpeed / kRadius;
    double da = 0;
    for (size_t i = from; i < under.size(); ++i)
      for (const auto* a : {&s.values.at(paths[2]), &s.values.at(paths[3])})
        da = std::max(da, std::abs((*a)[i] + omega * omega * kRimRadius) / (omega * omega * kRimRadius));
    std::printf(
        "%s: fixed points radial %.3e m under (spread %.2e m), %.3e m over; rotating point at the bottom again "
        "%.3e m, at the top %.3e m; radial acceleration vs -Omega^2 r: %.2e\n",
        approach, mean, spread, mean_over, turning[at_bottom], turning[at_top], da);
    EXPECT_GT(std::abs(mean), 1e-6) << approach;
    EXPECT_LT(spread, 0.03 * std::abs(mean)) << approach;
    EXPECT_NEAR(turning[at_bottom], mean, 0.05 * std::abs(mean)) << approach;
    EXPECT_NEAR(turning[at_top], mean_over, 0.05 * std::abs(mean_over)) << approach;
    EXPECT_LT(da, 0.01) << approach;
  }
}

// The acceleration channels of the bodies are the rates of their velocity channels: the wheelset's and an axle
// box's vertical acceleration against the central difference of their vertical velocity (0.2 ms samples over
// the start, where the boxes bounce on the contact at about 80 Hz). On straight level track the body, the
// wheelset's non-spinning frame and the track axes differ only by the small yaw and roll. Reference: the
// derivative of the recorded velocity; bound 2 % of the acceleration's RMS (the central difference's own
// error at 80 Hz and 0.2 ms is 0.2 %). Measured 0.48 % (wheelset), 0.12 % (box).
TEST(ControlPointValidation, AccelerationChannelsAreTheRatesOfTheVelocities) {
  const auto dir = railflex::testing::scratchDir();
  const double end = 0.1, every = 2e-4;
  const std::vector<std::string> paths = {"/ws/vz", "/ws/az", "/box_left/vz", "/box_left/az"};
  const auto s = run(writeScenario(dir, "lagrange.json", rollingScenario("lagrange", end)), end, every, paths);
  for (const char* body : {"ws", "box_left"}) {
    const auto& v = s.values.at(fmt::format("/{}/vz", body));
    const auto& a = s.values.at(fmt::format("/{}/az", body));
    double difference = 0, size = 0;
    for (size_t i = 1; i + 1 < v.size(); ++i) {
      const double rate = (v[i + 1] - v[i - 1]) / (2 * every);
      difference += (a[i] - rate) * (a[i] - rate);
      size += a[i] * a[i];
    }
    std::printf("%s: az RMS %.3g m/s^2, RMS difference from d(vz)/dt %.2e (%.3f %%)\n", body,
                std::sqrt(size / static_cast<double>(v.size() - 2)),
                std::sqrt(difference / static_cast<double>(v.size() - 2)), 100 * std::sqrt(difference / size));
    EXPECT_LT(std::sqrt(difference / size), 0.02) << body;
  }
}
