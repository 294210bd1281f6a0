// Validation of the elastic track coupled to the engine (docs/track.md 9.5): a rigid conical wheelset rolling
// on track::ElasticTrack stepped by Newmark in lockstep with the vehicle (Park's method at the same step),
// wheel and rail coupled implicitly through the rail flexibility under the contacts.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/SparseCholesky>

#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "core/track/elastic_track.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;

namespace {

constexpr double kGravity = 9.81;

json elasticScenario(double mass, double speed, const json& elastic, double end_time) {
  return {{"format", "railflex-scenario"},
          {"version", 1},
          {"vehicle",
           {{"wheelsets",
             {{{"name", "ws"},
               {"mass", mass},
               {"inertia", {800, 120, 800}},
               {"radius", 0.46},
               {"conicity", 0.1},
               {"contact_distance", 1.5},
               {"position", 10.0}}}}}},
          {"track", {{"length", 200}, {"model", {{"type", "elastic"}, {"elastic", elastic}}}}},
          {"simulation", {{"speed", speed}, {"end_time", end_time}, {"gravity", kGravity}, {"output_rate", 2000}}}};
}

// Samples channels of a run at every output step.
struct Series {
  std::vector<double> t, s, fz_left, z_left, fz_right;
};

// `vz_kick`: initial vertical velocity of the wheelset [m/s] (excites the wheel-on-track vibration).
Series run(const json& scenario, double end_time, double dt = 5e-4, double vz_kick = 0) {
  const auto model = engine::Model::finalize(model::scenarioFromJson(scenario, "case.json"));
  engine::State state = engine::initialState(*model);
  state.x[model->system().tree().coordinateCount() + 2] += vz_kick;  // free joint of the wheelset: tz rate
  Monitor monitor;
  Eigen::VectorXd values(static_cast<Eigen::Index>(model->channels().size()));
  const auto& ch = model->channels();
  const int s = engine::findChannel(ch, "/ws/x"), fzl = engine::findChannel(ch, "/ws/rail/left/fz"),
            zl = engine::findChannel(ch, "/ws/rail/left/z"), fzr = engine::findChannel(ch, "/ws/rail/right/fz");
  Series out;
  const int steps = static_cast<int>(std::lround(end_time / dt));
  for (int i = 0; i <= steps; ++i) {
    if (i > 0) engine::advance(*model, state, i * dt, monitor);
    model->evaluateChannels(state.t, state.x, values, state.track.get());
    out.t.push_back(state.t);
    out.s.push_back(values[s]);
    out.fz_left.push_back(values[fzl]);
    out.z_left.push_back(values[zl]);
    out.fz_right.push_back(values[fzr]);
  }
  return out;
}

// Single-bin DFT magnitude of the mean-free, Hann-windowed signal at frequency f.
double dftMagnitude(const std::vector<double>& x, double dt, double f) {
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::complex<double> sum = 0;
  const auto n = static_cast<double>(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / n);
    sum += w * (x[i] - mean) * std::polar(1.0, -2 * std::numbers::pi * f * static_cast<double>(i) * dt);
  }
  return 4 * std::abs(sum) / n;
}

}  // namespace

// Deflection under a point load P of a Timoshenko beam on a continuous Winkler foundation k_f [N/m^2]:
// w(0) = (P / pi) int_0^inf dxi / (k_beam(xi) + k_f), k_beam = 1 / (1/(EI xi^4) + 1/(kGA xi^2)) (Fourier
// transform of the beam equation; for kGA -> inf Hetenyi's P beta / (2 k_f)); as tests/core/track/.
double winklerTimoshenkoDeflection(double P, double EI, double kGA, double kf) {
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / n, xi = t / (1 - t), dxi = 1.0 / ((1 - t) * (1 - t));
    const double kb = 1.0 / (1.0 / (EI * std::pow(xi, 4)) + 1.0 / (kGA * xi * xi));
    sum += dxi / (kb + kf) / n;
  }
  return P * sum / std::numbers::pi;
}

// Source: quasi-static limit of a moving load (Fryba, Vibration of Solids and Structures under Moving Loads,
// 1999, ch. 1: at V << critical speed the deflection equals the static one). References: the static line
// of the same FE track, K q = N(x)^T W on both rails at the wheel's position (the standalone static solve of
// tests/core/track/), and the Timoshenko beam on a continuous Winkler foundation k_f = k_seat / d (pad and
// ballast in series per rail seat), 6.98e-5 m for W = 7.36 kN. Tolerances: 0.3 % of the static deflection
// for the engine against the static solve (measured: see the printout; the wheel's dynamics at 2 m/s);
// 1 % for the mean over one bay against the continuous foundation (the standalone static test measured
// sleeper -1.5 %, midspan +2.2 %, mean +0.35 %).
TEST(ElasticTrackEngine, SlowRollingGivesTheStaticDeflectionLine) {
  // A light wheelset, slowly: the bounce on the track (~58 Hz) lies far above the element-scale ripple of the
  // static line (V / 0.15 m = 6.7 Hz), so the wheel follows the static line (a 10 t wheelset at 2 m/s has its
  // bounce near 16 Hz and follows it 0.9 % off, measured).
  const double mass = 1500, speed = 1.0, W = 0.5 * mass * kGravity;
  const json elastic = {{"sleepers", 30}, {"element_length", 0.15}, {"time_step", 2e-4}, {"moving_section", false}};
  const auto series = run(elasticScenario(mass, speed, elastic, 0.6), 0.6, 0.01);

  track::ElasticTrackSpec spec;
  spec.sleepers = 30;
  spec.element_length = 0.15;
  const track::ElasticTrack reference(spec, 1.5);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> statics(reference.stiffness());
  // The engine centres the section on the wheelset at the start: section x = s - (s0 - length / 2).
  const double origin = 10.0 - 0.5 * reference.length();
  double worst = 0, peak = 0, mean_bay = 0;
  int n_bay = 0;
  for (size_t i = 0; i < series.t.size(); ++i) {
    const double x = series.s[i] - origin;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(reference.dofs());
    for (int rail : {track::kLeftRail, track::kRightRail})
      reference.addPointLoad(reference.shapeAt(rail, x), 0, -W, 0, f);
    const Eigen::VectorXd q = statics.solve(f);
    const double z_static = track::railMotion(reference.shapeAt(track::kLeftRail, x), q, 0 * q).z;
    worst = std::max(worst, std::abs(series.z_left[i] - z_static));
    peak = std::max(peak, std::abs(z_static));
    if (series.t[i] > 0.0 && series.t[i] <= 0.6 + 1e-9) mean_bay += series.z_left[i], ++n_bay;  // 0.6 m = one bay
  }
  mean_bay /= n_bay;
  const auto& r = spec.rail;
  const double k_seat = 1.0 / (1.0 / spec.pad.vertical_stiffness + 1.0 / spec.ballast.vertical_stiffness);
  const double continuous =
      winklerTimoshenkoDeflection(W, r.E * r.I_vertical, r.shear_factor_vertical * r.G * r.area, k_seat / 0.6);
  std::printf(
      "slow rolling in the engine: largest difference to the static line %.3g m of %.4g m (%.3f %%); "
      "bay mean %.4g m, continuous foundation %.4g m (%+.2f %%)\n",
      worst, peak, 100 * worst / peak, -mean_bay, continuous, 100 * (-mean_bay / continuous - 1));
  EXPECT_LT(worst, 3e-3 * peak);
  EXPECT_NEAR(-mean_bay, continuous, 0.01 * continuous);
}

// Source: parametric excitation by the discrete sleepers (Knothe & Grassie, Vehicle System Dynamics 22 (1993);
// Thompson, Railway Noise and Vibration (2009) ch. 5): the contact force of a wheel rolling at V on uniform
// track varies at the sleeper-passing frequency V / d and its harmonics. Reference: 20 m/s / 0.6 m =
// 33.33 Hz must be the strongest line of the wheel's contact force between 10 and 120 Hz; peak located to
// 0.3 Hz by a fine single-bin DFT scan over 0.5 s (its resolution ~2 Hz; the peak of a clean line is exact).
TEST(ElasticTrackEngine, SleeperPassingFrequencyInTheContactForce) {
  const double speed = 20.0, dt = 5e-4;
  const json elastic = {{"sleepers", 30}, {"element_length", 0.1}, {"time_step", 1e-4}};
  const auto series = run(elasticScenario(1500, speed, elastic, 0.6), 0.6, dt);
  // After the start transient (the wheelset settles within ~0.1 s).
  const std::vector<double> fz(series.fz_left.begin() + static_cast<long>(0.1 / dt), series.fz_left.end());
  double best = 0, f_best = 0;
  for (double f = 10; f <= 120; f += 0.05) {
    const double m = dftMagnitude(fz, dt, f);
    if (m > best) best = m, f_best = f;
  }
  std::printf("sleeper passing: strongest line %.2f Hz (V/d = %.2f Hz), amplitude %.3g N\n", f_best, speed / 0.6, best);
  EXPECT_NEAR(f_best, speed / 0.6, 0.3);
  EXPECT_GT(best, 10.0);  // a real line, not noise
}

// Source: the order of the scheme. Newmark's average acceleration rule and Park's method are both second
// order, and the contact force at t_{n+1} couples them implicitly, so the coupled scheme is second order:
// halving h divides the error by ~4. The case is smooth: the wheelset starts in the middle of a rail element
// at 2 m/s (no element boundary within the 15 ms, where the moving-load shape functions have a kink) with
// a vertical velocity of 20 mm/s that excites the wheel-on-track vibration. Its highest mode (the wheel on
// the Hertz spring against the rail's local mass, a few kHz) is resolved only from h ~ 25 us on: at 0.1 /
// 0.05 / 0.025 ms the ratio is 0.8 (measured), not yet asymptotic; the default h = 0.1 ms damps that mode
// (Park) instead. Reference: Richardson's ratio max|F_2h - F_h| / max|F_h - F_h/2| over the contact force
// history, 4 for second order; tolerance [3, 5] (Park's first-order start-up step adds a higher-order term).
TEST(ElasticTrackEngine, HalvingTheStepConvergesAtSecondOrder) {
  const double end = 0.015, dt = 5e-4;
  std::vector<Series> runs;
  for (double h : {2.5e-5, 1.25e-5, 6.25e-6}) {
    const json elastic = {{"sleepers", 30}, {"element_length", 0.15}, {"time_step", h}, {"moving_section", false}};
    auto scenario = elasticScenario(1500, 2.0, elastic, end);
    scenario["vehicle"]["wheelsets"][0]["position"] = 10.0 + 0.075;
    runs.push_back(run(scenario, end, dt, 0.02));
  }
  double d01 = 0, d12 = 0, swing = 0;
  for (size_t i = 0; i < runs[0].t.size(); ++i) {
    d01 = std::max(d01, std::abs(runs[0].fz_left[i] - runs[1].fz_left[i]));
    d12 = std::max(d12, std::abs(runs[1].fz_left[i] - runs[2].fz_left[i]));
    swing = std::max(swing, std::abs(runs[2].fz_left[i] - runs[2].fz_left[0]));
  }
  std::printf(
      "step halving: max |F(25 us) - F(12.5 us)| = %.4g N, |F(12.5 us) - F(6.25 us)| = %.4g N, ratio %.2f "
      "(force swing %.4g N)\n",
      d01, d12, d01 / d12, swing);
  EXPECT_GT(swing, 500.0);  // the kick excites a real vibration
  EXPECT_GT(d01 / d12, 3.0);
  EXPECT_LT(d01 / d12, 5.0);
}

// Source: docs/track.md 4.4 (the moving section is exact while the track motion at its ends is negligible).
// Reference: the same run on a fixed section long enough for the whole route (moving_section off, 80
// sleepers). A 30-sleeper section that follows the wheelset over 6 m (10 shifts) must give the same
// contact force to 0.5 % of the wheel load (measured: see the printout).
TEST(ElasticTrackEngine, MovingSectionGivesTheForcesOfALongFixedSection) {
  const double end = 0.3, dt = 1e-3;
  const auto moving = run(elasticScenario(1500, 20.0, {{"sleepers", 30}, {"moving_section", true}}, end), end, dt);
  const auto fixed = run(elasticScenario(1500, 20.0, {{"sleepers", 80}, {"moving_section", false}}, end), end, dt);
  double worst = 0;
  for (size_t i = 0; i < moving.t.size(); ++i) worst = std::max(worst, std::abs(moving.fz_left[i] - fixed.fz_left[i]));
  const double W = 0.5 * 1500 * kGravity;
  std::printf("moving section: largest contact force difference to the long fixed section %.3g N (%.3f %% of W)\n",
              worst, 100 * worst / W);
  EXPECT_LT(worst, 5e-3 * W);
}

// Source: static equilibrium of the rail (the wheel load is carried by the pads: sum of the pad forces of
// one rail = W, up to the little the clamped ends take 8.7 m away) with a nonlinear pad table (stiffening,
// 100 then 200 MN/m; the matrices at the slope at the preload 2.5 kN, 200 MN/m, the seats away from the
// wheel on the softer first segment). The engine's initial state is that
// equilibrium and the run starts at rest: the rail deflection under a wheel at 0.5 m/s stays within 0.5 %
// over 20 ms. Reference values: W = 7357.5 N; tolerance 0.5 % of W (measured: see the printout).
TEST(ElasticTrackEngine, NonlinearPadTableGivesTheStaticEquilibrium) {
  const json pad = {
      {"table_deflection", {0.0, 2e-5, 1e-3}}, {"table_force", {0.0, 2000.0, 198000.0}}, {"preload", 2500.0}};
  const json elastic = {{"sleepers", 30}, {"moving_section", false}, {"pad", pad}};
  const double W = 0.5 * 1500 * kGravity;
  const auto model =
      engine::Model::finalize(model::scenarioFromJson(elasticScenario(1500, 0.5, elastic, 0.02), "case.json"));
  const auto& t = *model->system().track().elastic;
  const Eigen::VectorXd& q = model->system().track().initial_q;
  double carried = 0, linear = 0, largest = 0;
  for (int j = 0; j < t.spec().sleepers; ++j) {
    const int node = j * t.elementsPerBay();
    const double compression =
        -(q[t.railDof(track::kLeftRail, node, track::kRailW)] - q[t.sleeperDof(j, track::kSleeperZ)] -
          t.railY(track::kLeftRail) * q[t.sleeperDof(j, track::kSleeperRoll)]);
    carried += t.padTableForce(compression);
    linear += t.padTangentStiffness() * compression;
    largest = std::max(largest, compression);
  }
  const auto series = run(elasticScenario(1500, 0.5, elastic, 0.02), 0.02, 1e-3);
  double drift = 0;
  for (double z : series.z_left) drift = std::max(drift, std::abs(z - series.z_left.front()));
  std::printf(
      "nonlinear pads: the pads carry %.1f N of W = %.1f N (linear pads at the tangent would give %.1f N), "
      "largest compression %.3g m (table knee 2e-5 m); drift of the rail under the wheel %.3g m of %.3g m\n",
      carried, W, linear, largest, drift, series.z_left.front());
  EXPECT_GT(largest, 2e-5);  // the table's second segment is in use
  EXPECT_NEAR(carried, W, 5e-3 * W);
  EXPECT_LT(drift, 5e-3 * std::abs(series.z_left.front()));
}
