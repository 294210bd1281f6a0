// Cost of the integrators on the stiff two-axle bogie example (examples/bogie.json: 7 bodies, 42
// coordinates, 84 states, primary springs and bushings up to 1e7 N/m, 4 wheel-rail contacts): wall time
// per simulated second and the number of right-hand-side (residual) evaluations, each integrator at
// the scenario's tolerances (rtol 1e-6, atol 1e-9, max step 5 ms), through the engine's advance() as a
// run uses it. Not a test: it prints figures.
#include <array>
#include <chrono>
#include <string>

#include <benchmark/benchmark.h>

#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/solver/sparsity_detection.h"

namespace {

constexpr std::array<const char*, 4> kIntegrators = {"cvode_bdf", "park", "ida_dense", "ida_klu"};
constexpr double kSimulated = 1.0;  // [s]

std::shared_ptr<const railflex::engine::Model> bogie(const std::string& integrator) {
  const auto base = railflex::engine::Model::load(std::string(RAILFLEX_SOURCE_DIR) + "/examples/bogie.json");
  auto scenario = base->scenario();
  scenario.simulation.integrator = integrator;
  return railflex::engine::Model::finalize(scenario);
}

void BM_BogieIntegrator(benchmark::State& st) {
  const char* name = kIntegrators[static_cast<size_t>(st.range(0))];
  const auto model = bogie(name);
  railflex::Monitor monitor;
  railflex::solver::SolverStats stats;
  double wall = 0;
  for (auto _ : st) {
    const auto start = std::chrono::steady_clock::now();
    railflex::engine::State state = railflex::engine::initialState(*model);
    railflex::engine::advance(*model, state, kSimulated, monitor);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats = state.stats;
  }
  st.SetLabel(name);
  const double total = stats.rhs_seconds + stats.solver_seconds;
  st.counters["steps"] = static_cast<double>(stats.steps);
  st.counters["rejected"] = static_cast<double>(stats.rejected_steps);
  st.counters["newton"] = static_cast<double>(stats.newton_iterations);
  st.counters["jacobians"] = static_cast<double>(stats.jacobian_evaluations);
  st.counters["factorizations"] = static_cast<double>(stats.factorizations);
  st.counters["rhs_evals"] = static_cast<double>(stats.rhs_evaluations);
  st.counters["rhs_for_jac"] = static_cast<double>(stats.jacobian_rhs_evaluations);
  // Shares of the integrator's wall time (last iteration).
  st.counters["rhs_share"] = stats.rhs_seconds / total;
  st.counters["jac_share"] = stats.jacobian_seconds / total;
  st.counters["linsolve_share"] = stats.linear_solver_seconds / total;
  // The benchmark's CPU time per iteration is the CPU time per simulated second (kSimulated = 1 s); the
  // wall time of the last iteration, which a loaded machine inflates, for comparison.
  st.counters["wall_ms_per_sim_s"] = 1e3 * wall / kSimulated;
  st.counters["us_per_rhs"] = 1e6 * stats.rhs_seconds / static_cast<double>(stats.rhs_evaluations);
}
BENCHMARK(BM_BogieIntegrator)->DenseRange(0, static_cast<int>(kIntegrators.size()) - 1)->Unit(benchmark::kMillisecond);

// What a Jacobian sparsity pattern would save on this vehicle: the pattern of df/dx detected by probing
// at the initial state, its density and the number of Curtis-Powell-Reid column groups (= right-hand
// sides per finite-difference Jacobian, against n for the dense one).
void BM_BogieJacobianPattern(benchmark::State& st) {
  const auto model = bogie("ida_klu");
  const auto& system = model->system();
  auto ws = system.makeWorkspace();
  const Eigen::VectorXd x = system.initialState();
  const int n = system.stateSize();
  railflex::solver::SparsityPattern pattern;
  for (auto _ : st) {
    pattern = railflex::solver::detectSparsity(
        n,
        [&](double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> yd) {
          system.derivative(t, y, yd, ws);
        },
        0.0, x);
  }
  st.counters["states"] = n;
  st.counters["nonzeros"] = static_cast<double>(pattern.nonZeros());
  st.counters["density"] = static_cast<double>(pattern.nonZeros()) / (static_cast<double>(n) * n);
  st.counters["groups"] = railflex::solver::colourColumns(pattern).groups;
}
BENCHMARK(BM_BogieJacobianPattern)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
