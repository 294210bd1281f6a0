// Cost of the Campbell diagram (core/engine/campbell_study.h, docs/methods/campbell.md 7): a 35-mode
// wheelset at 50 spin speeds (0 .. 245 rad/s, 0 .. 405 km/h on 0.46 m wheels), in the rotating and in the
// non-rotating frame. The wheelset: the coarse FE model of examples/elastic-wheelset-geometry.json (15 deg
// sections, 6933 nodes) reduced by Craig-Bampton to 35 modes (29 fixed-interface + 12 journal interface
// - 6 rigid), as bench_vehicle_elastic; with RAILFLEX_BENCH_PAPER=1 also the paper-size mesh of
// bench_fe_wheelset (2 deg sections, 67,373 nodes; its reduction takes about a minute and 1.6 GB the first
// time, then the file in the temporary folder is reused). Figures: the nodal-diameter analysis (once per
// body, grows with the mesh) and the diagram (grows with modes and speeds). Not a test.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "core/engine/campbell_study.h"
#include "core/fe/model_input.h"
#include "core/fe/rfmodal.h"
#include "core/fe/wheelset_geometry.h"
#include "core/fe/wheelset_mesh.h"

namespace {

namespace fs = std::filesystem;
using railflex::engine::CampbellStudy;
using railflex::mbs::CampbellFrame;

railflex::fe::ModalBody reduced(bool paper) {
  const fs::path input = fs::path(RAILFLEX_SOURCE_DIR) /
                         (paper ? "tests/data/fe/wheelset_coarse.json" : "examples/elastic-wheelset-geometry.json");
  railflex::fe::ReductionInputs in;
  if (paper) {
    auto g = railflex::fe::readWheelsetFile(input);
    g.mesh.element_size = 0.042;
    g.mesh.d_alpha = 2.0 * std::numbers::pi / 180.0;
    in.mesh = railflex::fe::wheelsetMesh(g);
    in.material = g.material;
    in.source_hash = railflex::fe::hashText(input.string() + " 0.042 2deg " + railflex::fe::hashFile(input));
  } else {
    in.mesh = railflex::fe::loadMesh(input, "wheelset");
    in.material = railflex::fe::readWheelsetFile(input).material;
    in.source_hash = railflex::fe::hashFile(input);
  }
  in.assembly.mass = railflex::fe::MassType::Lumped;
  in.cb.interface_sets = {"journal_left", "journal_right"};
  in.cb.fixed_interface_modes = 29;  // + 12 interface modes - 6 rigid = 35 modes
  in.cb.damping_ratio = 0.01;
  in.source = input.string();
  const fs::path out = fs::temp_directory_path() / (paper ? "railflex-bench-campbell-paper-35.rfmodal"
                                                          : "railflex-bench-elastic-wheelset-35.rfmodal");
  railflex::fe::ModalBody body;
  railflex::fe::reduceOrReuse(in, out, body);
  return body;
}

std::vector<double> speeds50() {
  std::vector<double> s;
  for (int k = 0; k < 50; ++k) s.push_back(5.0 * k);
  return s;
}

void BM_Campbell(benchmark::State& state) {
  const bool paper = state.range(1) != 0;
  if (paper && !std::getenv("RAILFLEX_BENCH_PAPER")) {
    state.SkipWithError("set RAILFLEX_BENCH_PAPER=1 for the paper-size mesh");
    return;
  }
  const auto frame = state.range(0) != 0 ? CampbellFrame::Fixed : CampbellFrame::Rotating;
  const auto body = reduced(paper);
  const auto speeds = speeds50();
  const auto t0 = std::chrono::steady_clock::now();
  const CampbellStudy study(body);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  size_t curves = 0;
  for (auto _ : state) {
    const auto d = study.diagram(speeds, frame);
    curves = d.curves.size();
    benchmark::DoNotOptimize(d.curves.data());
  }
  state.counters["nodes"] = static_cast<double>(body.mesh.nodeCount());
  state.counters["modes"] = study.modes();
  state.counters["curves"] = static_cast<double>(curves);
  state.counters["setup_s"] = setup;
  state.counters["harmonics_s"] = study.harmonicsSeconds();
  fmt::print(
      "{} nodes, {} sections, {} modes ({:.1f}-{:.1f} Hz): body + nodal-diameter analysis {:.3f} s "
      "(analysis {:.3f} s)\n",
      body.mesh.nodeCount(), study.harmonics().section_count, study.modes(), body.frequencies_hz[0],
      body.frequencies_hz[body.frequencies_hz.size() - 1], setup, study.harmonicsSeconds());
}
// Arguments: frame (0 rotating, 1 fixed), mesh (0 coarse, 1 paper size).
BENCHMARK(BM_Campbell)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
