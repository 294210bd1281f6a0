// Validation of the start in equilibrium (core/engine/equilibrium.*, equilibrium_problem.*;
// docs/methods/equilibrium.md): the static solve before the first step against analytic statics (Newton's
// laws, Hertz, Hooke, the steady curving force balance) and the runs that follow it. Each test names its
// reference and its tolerance; the measured figures are printed and in the methods page.
#include <cmath>
#include <fstream>
#include <span>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/contact/hertz.h"
#include "core/engine/equilibrium.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/engine/single_wheelset_scenario.h"
#include "core/engine/state.h"
#include "run_samples.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;

namespace {

constexpr double kGravity = 9.81;

// A run, its outcome and every output sample.
struct RunRecord {
  std::shared_ptr<const engine::Model> model;
  engine::RunOutcome outcome;
  railflex::testing::RunSamples samples;

  double at(size_t sample, const std::string& path) const {
    const int i = engine::findChannel(model->channels(), path);
    EXPECT_GE(i, 0) << path;
    return i >= 0 ? samples.rows[sample][static_cast<size_t>(i)] : NAN;
  }
  // Largest |channel(t) - channel(0)| over the samples up to `until`.
  double deviation(const std::string& path, double until) const {
    double d = 0;
    for (size_t k = 0; k < samples.times.size() && samples.times[k] <= until + 1e-12; ++k)
      d = std::max(d, std::abs(at(k, path) - at(0, path)));
    return d;
  }
};

std::unique_ptr<RunRecord> runScenario(const json& scenario, const std::string& name = "case") {
  const auto dir = railflex::testing::scratchDir();
  const auto file = dir / (name + ".json");
  std::ofstream(file) << scenario.dump(2);
  auto run = std::make_unique<RunRecord>();
  run->model = engine::Model::load(file);
  run->outcome = engine::runModel(*run->model, dir / (name + ".h5"), run->samples);
  return run;
}

json example(const std::string& name) {
  return railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / (name + ".json"));
}

double totalMass(const engine::Model& model) {
  double m = 0;
  for (const auto& b : model.system().tree().bodies()) m += b.mass;
  return m;
}

const char* kWheels[] = {"wheelset1/contact/left", "wheelset1/contact/right", "wheelset2/contact/left",
                         "wheelset2/contact/right"};

}  // namespace

// (1) The curve bogie on smooth track (examples/curve-bogie.json: 20 m/s, rigid track, conical treads) runs
// 0.5 s on the straight before the transition. Reference: the steady rolling state itself; started in
// equilibrium, nothing changes, so every normal force must stay at its t = 0 value. Tolerance 2 N (0.014 %
// of the 14.4 kN wheel load): what is left is the coasting (no traction: the held spin and along-track
// equations, speed falling by 2e-4 m/s in 0.5 s); measured 0.2 N. With the example's own perturbation (the
// front wheelset 2 mm off centre, held in the solve and released at t = 0) the normal forces follow that
// kinematic motion (measured 0.7 kN, bound 1.5 kN); from the scenario's given state they rang from 0 to
// 50 kN (wheels lifting; bound: more than 10 kN, the figure the start in equilibrium removes).
TEST(EquilibriumValidation, CurveBogieStartsWithoutTransient) {
  json doc = example("curve-bogie");
  doc["simulation"]["end_time"] = 0.5;
  auto largest = [](const RunRecord& r) {
    double d = 0;
    for (const char* w : kWheels) d = std::max(d, r.deviation(fmt::format("/{}/fn", w), 0.5));
    return d;
  };
  json centred = doc;
  centred["vehicle"]["wheelsets"][0]["initial"]["y"] = 0.0;
  const auto steady = runScenario(centred, "centred");
  ASSERT_EQ(steady->outcome.status, engine::RunStatus::Completed) << steady->outcome.message;
  const auto perturbed = runScenario(doc, "perturbed");
  ASSERT_EQ(perturbed->outcome.status, engine::RunStatus::Completed) << perturbed->outcome.message;
  json given = doc;
  given["simulation"]["initial_state"] = "given";
  const auto from_given = runScenario(given, "given");
  ASSERT_EQ(from_given->outcome.status, engine::RunStatus::Completed) << from_given->outcome.message;
  std::printf(
      "curve bogie, largest normal force change over 0.5 s: centred %.3f N (fn %.1f N; %s), with the 2 mm "
      "perturbation %.1f N, from the given state %.1f N\n",
      largest(*steady), steady->at(0, "/wheelset1/contact/left/fn"), steady->outcome.equilibrium.summary().c_str(),
      largest(*perturbed), largest(*from_given));
  EXPECT_LT(largest(*steady), 2.0);
  EXPECT_LT(largest(*perturbed), 1500.0);
  EXPECT_GT(largest(*from_given), 10e3);
  // The steady state carries the whole weight, shared equally by the four wheels (a symmetric bogie).
  double load = 0;
  for (const char* w : {"wheelset1", "wheelset2"})
    for (const char* side : {"left", "right"}) load -= steady->at(0, fmt::format("/{}/rail/{}/fz", w, side));
  EXPECT_NEAR(load / (totalMass(*steady->model) * kGravity), 1.0, 1e-6);
}

// (2) A single rigid wheelset (1500 kg, conical treads 1:10, rail crown 0.3 m) rolling at 5 m/s and at rest
// (0.01 m/s) on straight rigid track. References: Newton's second law (the contact forces carry the weight:
// the wheelset's residual acceleration is at most 1e-5 m/s^2, so 1e-6 of it) and Hertz's theory
// (core/contact/hertz.h, K.L. Johnson, Contact Mechanics (1985) 4.2): the approach of each wheel is the Hertz
// approach of its normal load with the curvatures of the contact (rolling radius, flat cone across, rail
// crown), 1e-9 relative (measured to round-off; the approach rate is zero, so no damping force). The normal
// load differs from the builder's W / (2 cos(cone)) by the vertical share of the spin creep's lateral force
// (printed).
TEST(EquilibriumValidation, SingleWheelsetCarriesItsWeightAtTheHertzApproach) {
  for (double speed : {5.0, 0.01}) {
    const json doc =
        railflex::testing::singleWheelsetScenario({{"length", 100}, {"rail_head_radius", 0.3}}, speed, 0.1);
    const auto run = runScenario(doc);
    ASSERT_EQ(run->outcome.status, engine::RunStatus::Completed) << run->outcome.message;
    const double weight = 1500.0 * kGravity;
    const double load = -(run->at(0, "/ws/rail/left/fz") + run->at(0, "/ws/rail/right/fz"));
    double worst_approach = 0;
    for (const char* side : {"left", "right"}) {
      const double fn = run->at(0, fmt::format("/ws/contact/{}/fn", side));
      const double r = run->at(0, fmt::format("/ws/contact/{}/rolling_radius", side));
      const double hertz = contact::hertzFromForce(0.5 / r, 0.5 / 0.3, fn, {2.1e11, 0.28}).approach;
      worst_approach =
          std::max(worst_approach, std::abs(run->at(0, fmt::format("/ws/contact/{}/approach", side)) / hertz - 1));
    }
    const double fn = run->at(0, "/ws/contact/left/fn");
    std::printf(
        "single wheelset at %.2f m/s: load / weight - 1 = %.2e, approach / Hertz approach - 1 = %.2e, normal "
        "force %.2f N (W / (2 cos(cone)) = %.2f N); %s\n",
        speed, load / weight - 1, worst_approach, fn, weight / (2 * std::cos(std::atan(0.1))),
        run->outcome.equilibrium.summary().c_str());
    EXPECT_NEAR(load / weight, 1.0, 1e-6);
    EXPECT_LT(worst_approach, 1e-9);
    EXPECT_NEAR(fn, weight / (2 * std::cos(std::atan(0.1))), 0.01 * weight);
  }
}

// (3) The bogie (examples/bogie.json, wheelsets centred) on straight track: the four primary springs
// (1.2 MN/m, vertical, symmetric about the frame's centre of mass) carry the frame's weight (the bushings have
// no vertical stiffness; the axle boxes hang on the bearings), a quarter each, so each deflects by
// m_frame g / (4 k) = 5.109 mm (Hooke; statics of the symmetric frame). Tolerances: their mean 1e-6 relative
// (the solve's tolerance, 1e-5 m/s^2 of 9.81; measured 2e-9); each spring 3e-5: the coasting vehicle's
// resistance at the wheels against the frame's inertia at its centre of mass, 0.44 m above the axles,
// pitches the frame and moves about 0.1 N between front and rear springs (measured 1.2e-5).
TEST(EquilibriumValidation, PrimarySpringsDeflectByWeightOverStiffness) {
  json doc = example("bogie");
  doc["simulation"]["end_time"] = 0.05;
  for (auto& w : doc["vehicle"]["wheelsets"]) w["initial"]["y"] = 0.0;
  const auto run = runScenario(doc);
  ASSERT_EQ(run->outcome.status, engine::RunStatus::Completed) << run->outcome.message;
  double frame_mass = 0, k = 0;
  for (const auto& b : doc["vehicle"]["bodies"])
    if (b["name"] == "frame") frame_mass = b["mass"];
  for (const auto& e : doc["vehicle"]["force_elements"])
    if (e["name"] == "spring1_left") k = e["stiffness"];
  const double expected = frame_mass * kGravity / (4 * k);
  double worst = 0, mean = 0;
  for (const char* spring : {"spring1_left", "spring1_right", "spring2_left", "spring2_right"}) {
    const double deflection = -run->at(0, fmt::format("/{}/elongation", spring));
    worst = std::max(worst, std::abs(deflection / expected - 1));
    mean += 0.25 * deflection;
    std::printf("%s: deflection %.6e m, m g / (4 k) = %.6e m\n", spring, deflection, expected);
  }
  std::printf("mean / (m g / (4 k)) - 1 = %.2e, largest single %.2e; %s\n", mean / expected - 1, worst,
              run->outcome.equilibrium.summary().c_str());
  EXPECT_NEAR(mean / expected, 1.0, 1e-6);
  EXPECT_LT(worst, 3e-5);
}

// (5) The bogie starts in a circular left curve, 20 m into it, at 20 m/s: R = 500 m with the balanced cant
// (0.122 m) and with a cant deficiency (0.06 m), on conical treads and on S1002/60E1 (multipoint
// Kik-Piotrowski + FASTSIM). Reference: steady curving, Newton's second law on the circular path (S. Iwnicki
// (ed.), Handbook of Railway Vehicle Dynamics (2006) ch. 9; A.H. Wickens, Fundamentals of Rail Vehicle
// Dynamics (2003) 5.2): in the track plane the rails supply F_y = M (v^2/R cos(phi) - g sin(phi)),
// sin(phi) = cant / b, and normal to it M (g cos(phi) + v^2/R sin(phi)). The creep forces (and on the
// profiles the flanges, if they touch) carry it. At t = 0 the solve's tolerance gives the balance to
// 1e-5 m/s^2 per body: bound 0.5 N + 1e-5 of M v^2/R; measured below 0.1 N. The run from there stays in that
// steady curving: the lateral force over the first 0.5 s within 2 % of M v^2/R (measured: the coasting).
TEST(EquilibriumValidation, CurveStartIsTheSteadyCurvingForceBalance) {
  constexpr double kRadius = 500, kSpeed = 20;
  for (const char* contact : {"conical", "profile"})
    for (double cant : {0.122, 0.06}) {
      json doc = example("bogie");
      doc["track"] = {
          {"route",
           {{"elements",
             {{{"type", "curve"}, {"length", 2000}, {"radius", kRadius}, {"direction", "left"}, {"cant", cant}}}},
            {"rail_distance", 1.5}}}};
      doc["simulation"]["speed"] = kSpeed;
      doc["simulation"]["end_time"] = 0.5;
      for (auto& w : doc["vehicle"]["wheelsets"]) {
        w["position"] = w["position"].get<double>() + 20;
        w["initial"]["y"] = 0.0;
        if (std::string(contact) == "profile") w["contact"] = {{"model", "profile"}};
      }
      for (auto& b : doc["vehicle"]["bodies"])
        if (b.contains("position")) b["position"][0] = b["position"][0].get<double>() + 20;
      const auto run = runScenario(doc);
      ASSERT_EQ(run->outcome.status, engine::RunStatus::Completed) << run->outcome.message;
      const double M = totalMass(*run->model), phi = std::asin(cant / 1.5);
      const double centrifugal = M * kSpeed * kSpeed / kRadius;
      const double lateral_ref = M * (kSpeed * kSpeed / kRadius * std::cos(phi) - kGravity * std::sin(phi));
      const double normal_ref = M * (kGravity * std::cos(phi) + kSpeed * kSpeed / kRadius * std::sin(phi));
      auto rails = [&](size_t k, const char* what) {
        double sum = 0;
        for (const char* w : {"wheelset1", "wheelset2"})
          for (const char* side : {"left", "right"}) sum -= run->at(k, fmt::format("/{}/rail/{}/{}", w, side, what));
        return sum;
      };
      double band = 0;
      for (size_t k = 0; k < run->samples.times.size(); ++k)
        band = std::max(band, std::abs(rails(k, "fy") - rails(0, "fy")));
      std::printf(
          "%s, cant %.3f m: lateral force %.3f N (reference %.3f N, M v^2/R %.1f N), normal load %.2f N "
          "(reference %.2f N); wheelsets at y = %.2f / %.2f mm; lateral force change over 0.5 s %.2f N; %s\n",
          contact, cant, rails(0, "fy"), lateral_ref, centrifugal, rails(0, "fz"), normal_ref,
          1e3 * run->at(0, "/wheelset1/y"), 1e3 * run->at(0, "/wheelset2/y"), band,
          run->outcome.equilibrium.summary().c_str());
      EXPECT_NEAR(rails(0, "fy"), lateral_ref, 0.5 + 1e-5 * centrifugal);
      EXPECT_NEAR(rails(0, "fz"), normal_ref, 0.5 + 1e-5 * normal_ref);
      EXPECT_LT(band, 0.02 * centrifugal);
    }
}

// (6) No equilibrium: a body nothing carries (a lump beside a wheelset, no force element), and a body too
// heavy for the only spring under it (a softening table, 5 kN at most, under 9.81 kN: it snaps through).
// Documented behaviour: the run fails at t = 0 (status failed, no sample, exit code 3 on the command line)
// with a message naming what did not settle and the way out (simulation.initial_state "given");
// engine::initialState throws NumericalError; nothing crashes. The same scenarios start with "given".
TEST(EquilibriumValidation, NoEquilibriumFailsTheRunNamingWhatDidNotSettle) {
  json base = railflex::testing::singleWheelsetScenario({{"length", 100}}, 5.0, 0.1);
  base["vehicle"]["bodies"] = {
      {{"name", "lump"}, {"mass", 1000.0}, {"inertia", {100.0, 100.0, 100.0}}, {"position", {0, 0, 1.0}}}};
  json heavy = base;
  heavy["vehicle"]["force_elements"] = {
      {{"type", "point_to_point"},
       {"name", "snap"},
       {"body_a", "ws"},
       {"body_b", "lump"},
       {"free_length", 0.54},
       {"spring", "table"},
       {"spring_table", {{"x", {-0.05, -0.01, 0.0}}, {"y", {-2000.0, -5000.0, 0.0}}}}},
      {{"type", "bushing"},
       {"name", "guide"},
       {"body_a", "ws"},
       {"point_a", {0, 0, 0.54}},
       {"body_b", "lump"},
       {"stiffness", {1e6, 1e6, 0, 1e5, 1e5, 1e5}}}};
  for (const auto& [doc, expected] : {std::pair{base, "nothing restrains lump vertical position"},
                                      std::pair{heavy, "did not settle: lump vertical position"}}) {
    const auto run = runScenario(doc);
    std::printf("%s\n", run->outcome.message.c_str());
    EXPECT_EQ(run->outcome.status, engine::RunStatus::Failed);
    EXPECT_EQ(run->outcome.samples, 0);
    EXPECT_NE(run->outcome.message.find(expected), std::string::npos) << run->outcome.message;
    EXPECT_NE(run->outcome.message.find("initial_state \"given\""), std::string::npos);
    EXPECT_THROW(engine::initialState(*run->model), NumericalError);
    json given = doc;
    given["simulation"]["initial_state"] = "given";
    const auto plain = runScenario(given, "given");
    EXPECT_NE(plain->outcome.status, engine::RunStatus::Failed) << plain->outcome.message;
  }
}
