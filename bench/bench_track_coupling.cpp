// The elastic track's cost in the coupled run (docs/track.md sections 7 and 9.5):
//  - one solve with the paper's DOF set: two rails of 1071 elements of 0.6 m with 1072 nodes each (free
//    ends), vertical and lateral bending only (v, beta_v, w, beta_w per node) and 1072 sleepers with their
//    vertical DOF only: 2 x 1072 x 4 + 1072 = 9,648 DOF as the paper counts. Left out against RailFlex's
//    full model (13,903 DOF for the same length): rail torsion, sleeper lateral motion and roll (their rows
//    and columns removed from S, i.e. held at zero);
//  - the engine's cost per coupled step (vehicle step + track prediction, flexibility and update) for one
//    wheelset on the 40-sleeper example section and on the paper's 640 m section.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "core/track/elastic_track.h"
#include "core/track/mirror_split_solver.h"
#include "core/wheelrail/elastic_track_run.h"

namespace {

using railflex::track::ElasticTrack;
using railflex::track::ElasticTrackSpec;

const ElasticTrack& paperLengthTrack() {
  static const ElasticTrack track([] {
    ElasticTrackSpec s;
    s.rail = railflex::track::railSection("UIC60");
    s.sleeper_spacing = 0.6;
    s.element_length = 0.6;
    s.sleepers = 1072;
    s.ends = railflex::track::EndCondition::Free;
    return s;
  }());
  return track;
}

// The DOFs of the paper's set: rail bending (no torsion) and sleeper bounce.
std::vector<int> paperDofs(const ElasticTrack& t) {
  std::vector<int> keep;
  for (int i = 0; i < t.railNodes(); ++i)
    for (int rail = 0; rail < 2; ++rail)
      for (auto d :
           {railflex::track::kRailV, railflex::track::kRailBetaV, railflex::track::kRailW, railflex::track::kRailBetaW})
        keep.push_back(t.railDof(rail, i, d));
  for (int j = 0; j < t.spec().sleepers; ++j) keep.push_back(t.sleeperDof(j, railflex::track::kSleeperZ));
  std::sort(keep.begin(), keep.end());
  return keep;
}

void BM_PaperDofSetSolveMirrorSplit(benchmark::State& state) {
  const auto& t = paperLengthTrack();
  const double h = 1e-4;
  const Eigen::SparseMatrix<double> S = t.stiffness() + (2.0 / h) * t.damping() + (4.0 / (h * h)) * t.mass();
  const auto keep = paperDofs(t);
  std::vector<int> reduced(static_cast<size_t>(t.dofs()), -1);
  for (size_t k = 0; k < keep.size(); ++k) reduced[static_cast<size_t>(keep[k])] = static_cast<int>(k);
  std::vector<Eigen::Triplet<double>> entries;
  for (int col = 0; col < S.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(S, col); it; ++it) {
      const int r = reduced[static_cast<size_t>(it.row())], c = reduced[static_cast<size_t>(it.col())];
      if (r >= 0 && c >= 0) entries.emplace_back(r, c, it.value());
    }
  const int n = static_cast<int>(keep.size());
  Eigen::SparseMatrix<double> Sr(n, n);
  Sr.setFromTriplets(entries.begin(), entries.end());
  // The mirror map restricted to the kept DOFs (the set is closed under it).
  const auto full = t.mirrorSymmetry();
  railflex::track::MirrorSymmetry mirror;
  for (int k : keep) {
    mirror.partner.push_back(reduced[static_cast<size_t>(full.partner[static_cast<size_t>(k)])]);
    mirror.sign.push_back(full.sign[static_cast<size_t>(k)]);
  }
  railflex::track::MirrorSplitSolver solver(Sr, mirror);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n), x(n);
  for (int k = 0; k < n; k += 97) b[k] = 1e3;
  for (auto _ : state) {
    solver.solve(b, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["dofs"] = n;
  state.counters["nnzL"] = static_cast<double>(solver.factorNonZeros());
}
BENCHMARK(BM_PaperDofSetSolveMirrorSplit)->Unit(benchmark::kMicrosecond);

nlohmann::json wheelsetScenario(int sleepers, double element_length) {
  return {{"format", "railflex-scenario"},
          {"version", 1},
          {"vehicle",
           {{"wheelsets",
             {{{"name", "ws"},
               {"mass", 1500},
               {"inertia", {800, 120, 800}},
               {"conicity", 0.1},
               {"position", 0.5 * (sleepers - 1) * 0.6}}}}}},
          {"track",
           {{"length", 2000},
            {"model",
             {{"type", "elastic"},
              {"elastic",
               {{"sleepers", sleepers},
                {"element_length", element_length},
                {"time_step", 1e-4},
                {"deformation_output_rate", 0}}}}}}},
          {"simulation", {{"speed", 20.0}, {"end_time", 100.0}}}};
}

// One coupled step of the engine (Park step of the wheelset + the track's 5 solves and updates).
void coupledSteps(benchmark::State& state, int sleepers, double element_length) {
  const auto model = railflex::engine::Model::finalize(
      railflex::model::scenarioFromJson(wheelsetScenario(sleepers, element_length), "bench.json"));
  auto s = railflex::engine::initialState(*model);
  railflex::Monitor monitor;
  double t = 0;
  for (auto _ : state) {
    t += 1e-4;
    railflex::engine::advance(*model, s, t, monitor);
  }
  const auto& run = dynamic_cast<const railflex::wheelrail::ElasticTrackRun&>(*s.track);
  state.counters["track_dofs"] = run.track().dofs();
  state.counters["track_share"] =
      run.stats().seconds / (s.stats.rhs_seconds + s.stats.solver_seconds + run.stats().seconds);
  state.counters["rhs_per_step"] = static_cast<double>(s.stats.rhs_evaluations) / static_cast<double>(s.stats.steps);
}

void BM_CoupledStepExample40Sleepers(benchmark::State& state) {
  coupledSteps(state, 40, 0.15);
}
void BM_CoupledStepPaperLength(benchmark::State& state) {
  coupledSteps(state, 1072, 0.6);
}
BENCHMARK(BM_CoupledStepExample40Sleepers)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CoupledStepPaperLength)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
