// The stiff vehicle case: the two-axle bogie example (examples/bogie.json: 7 rigid bodies, 84 states,
// bushings of 1e7 N/m on 100 kg axle boxes, stiff wheel-rail contacts) run through the engine
// (Model::load, advance) with each integrator at the scenario's tolerances (rtol 1e-6, atol 1e-9) must give
// the same lateral displacement of the front wheelset (the Klingel motion from its 2 mm initial offset,
// 0-2 s) as a reference run of CVODE at tolerances 1000x tighter. Reference: that run, converged (its
// change at 10x tighter still is required below 1e-11 m, measured 2.4e-12 m). Tolerances, from the
// measured differences: BDF integrators (CVODE, IDA dense and KLU; Hindmarsh et al., ACM TOMS 31 (2005))
// 1e-9 m = atol (measured 1.6e-10 ... 3.6e-10 m); Park's second-order method (Park 1975), whose global
// error grows like N rtol, 1e-8 m (measured 4.4e-9 m), i.e. 5e-6 of the 2 mm amplitude.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/engine/vehicle_builder.h"
#include "test_support.h"

using namespace railflex;

namespace {

constexpr double kEnd = 2.0, kSample = 0.01;  // [s]

struct BogieRun {
  std::vector<double> y;  // /wheelset1/y at the samples [m]
  solver::SolverStats stats;
};

BogieRun runBogie(const std::string& integrator, double rtol_factor) {
  const auto base = engine::Model::load(railflex::testing::sourceDir() / "examples" / "bogie.json");
  auto scenario = base->scenario();
  scenario.simulation.integrator = integrator;
  scenario.simulation.rtol *= rtol_factor;
  scenario.simulation.atol *= rtol_factor;
  const auto model = engine::Model::finalize(scenario);
  const int channel = engine::findChannel(model->channels(), "/wheelset1/y");
  EXPECT_GE(channel, 0);
  engine::State state = engine::initialState(*model);
  Monitor monitor;
  Eigen::VectorXd values(static_cast<Eigen::Index>(model->channels().size()));
  BogieRun run;
  for (int i = 1; i * kSample <= kEnd + 1e-12; ++i) {
    engine::advance(*model, state, i * kSample, monitor);
    model->evaluateChannels(state.t, state.x, values);
    run.y.push_back(values[channel]);
  }
  run.stats = state.stats;
  return run;
}

double maxDifference(const BogieRun& a, const BogieRun& b) {
  double d = 0;
  for (size_t i = 0; i < a.y.size(); ++i) d = std::max(d, std::abs(a.y[i] - b.y[i]));
  return d;
}

double range(const BogieRun& a) {
  const auto [lo, hi] = std::minmax_element(a.y.begin(), a.y.end());
  return *hi - *lo;
}

}  // namespace

TEST(BogieIntegratorsValidation, AllIntegratorsGiveTheSameWheelsetLateralDisplacement) {
  const BogieRun reference = runBogie("cvode_bdf", 1e-3);
  const BogieRun finer = runBogie("cvode_bdf", 1e-4);
  std::printf("Bogie reference (CVODE rtol 1e-9): y range %.4g m, %ld steps; change at rtol 1e-10 %.3g m\n",
              range(reference), reference.stats.steps, maxDifference(reference, finer));
  EXPECT_LT(maxDifference(reference, finer), 1e-11);
  EXPECT_GT(range(reference), 2e-3);  // the wheelset moves through the centre line: a real comparison
  for (const char* name : {"cvode_bdf", "park", "ida_dense", "ida_klu"}) {
    const BogieRun run = runBogie(name, 1.0);
    const auto& s = run.stats;
    std::printf(
        "  %-9s rtol 1e-6: max |y - y_ref| %.3g m; %ld steps, %ld rejected, %ld Newton, %ld Jacobians, %ld "
        "factorizations, %ld rhs\n",
        name, maxDifference(run, reference), s.steps, s.rejected_steps, s.newton_iterations, s.jacobian_evaluations,
        s.factorizations, s.rhs_evaluations);
    EXPECT_LT(maxDifference(run, reference), std::string(name) == "park" ? 1e-8 : 1e-9) << name;
  }
}

// The scenario file may name every integrator the factory knows, and nothing else.
TEST(BogieIntegratorsValidation, ScenarioAcceptsTheIntegratorNames) {
  auto doc = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / "bogie.json");
  for (const char* name : {"cvode_bdf", "park", "ida_dense", "ida_klu"}) {
    doc["simulation"]["integrator"] = name;
    EXPECT_TRUE(engine::checkScenarioDocument(doc, "bogie.json").empty()) << name;
  }
  doc["simulation"]["integrator"] = "ida_sparse";
  const auto issues = engine::checkScenarioDocument(doc, "bogie.json");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].location, "/simulation/integrator");
}
