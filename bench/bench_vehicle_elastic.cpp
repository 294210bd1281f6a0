// Cost of the multibody engine with an elastic wheelset (issue 5 item 8): the two-axle bogie example
// (7 bodies: 2 wheelsets, 4 axle boxes on revolute joints, the frame; 8 force elements, 4 wheel-rail
// contacts) with its front wheelset elastic: the coarse wheelset FE model
// (examples/elastic-wheelset-geometry.json, 15 deg sections, 6933 nodes) reduced by Craig-Bampton to
// 35 modes (29 fixed-interface + 12 journal interface - 6 rigid), its axle boxes on the journal
// interfaces. Figures: time per residual evaluation (System::derivative), heap allocations per
// evaluation (malloc counted around one call), and the cost per integrator step (CVODE BDF, the
// scenario's tolerances) over 0.1 simulated seconds; the rigid bogie alongside. Each on the conical
// contact (second argument 0) and on S1002/60E1 profile contact, KP + FASTSIM (1). Not a test.
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "../tests/allocation_counter.h"
#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/fe/model_input.h"
#include "core/fe/wheelset_geometry.h"

namespace {

namespace fs = std::filesystem;

// The coarse wheelset, its rim the 1:20 polyline of elastic-wheelset-geometry.json (conical contact) or
// S1002 (elastic-wheelset-s1002-geometry.json: the profile contact needs the rim to be its profile).
fs::path elasticModal(bool s1002) {
  const auto make = [](const char* geometry, const char* out_name) {
    const fs::path input = fs::path(RAILFLEX_SOURCE_DIR) / "examples" / geometry;
    railflex::fe::ReductionInputs in;
    in.mesh = railflex::fe::loadMesh(input, "wheelset");
    in.material = railflex::fe::readWheelsetFile(input).material;
    in.assembly.mass = railflex::fe::MassType::Lumped;
    in.cb.interface_sets = {"journal_left", "journal_right"};
    in.cb.fixed_interface_modes = 29;  // + 12 interface modes - 6 rigid = 35 modes
    in.cb.damping_ratio = 0.01;
    in.source = input.string();
    in.source_hash = railflex::fe::hashFile(input);
    const fs::path out = fs::temp_directory_path() / out_name;
    railflex::fe::ModalBody body;
    railflex::fe::reduceOrReuse(in, out, body);
    return out;
  };
  static const fs::path polyline = make("elastic-wheelset-geometry.json", "railflex-bench-elastic-wheelset-35.rfmodal");
  static const fs::path s1002_rim =
      make("elastic-wheelset-s1002-geometry.json", "railflex-bench-elastic-wheelset-s1002-35.rfmodal");
  return s1002 ? s1002_rim : polyline;
}

std::shared_ptr<const railflex::engine::Model> bogie(bool elastic, bool profile) {
  auto doc = railflex::readJsonFile(fs::path(RAILFLEX_SOURCE_DIR) / "examples" / "bogie.json");
  if (profile)
    for (auto& w : doc["vehicle"]["wheelsets"]) w["contact"] = {{"model", "profile"}};
  if (elastic) {
    auto& w = doc["vehicle"]["wheelsets"][0];
    w["type"] = "elastic";
    w["elastic"] = {{"modal", elasticModal(profile).string()},
                    {"control_nodes", {{{"name", "axle_mid_bottom"}, {"point", {0.0, 0.0, -0.085}}}}}};
  }
  const fs::path file = fs::temp_directory_path() / (std::string("railflex-bench-bogie") + (elastic ? "-elastic" : "") +
                                                     (profile ? "-profile" : "") + ".json");
  std::ofstream(file) << doc.dump(2);
  return railflex::engine::Model::load(file);
}

const std::shared_ptr<const railflex::engine::Model>& model(bool elastic, bool profile) {
  static const std::shared_ptr<const railflex::engine::Model> models[2][2] = {{bogie(false, false), bogie(false, true)},
                                                                              {bogie(true, false), bogie(true, true)}};
  return models[elastic][profile];
}

std::string label(bool elastic, bool profile) {
  return std::string(elastic ? "bogie, front wheelset elastic" : "bogie, rigid wheelsets") +
         (profile ? ", S1002/60E1 profile contact" : ", conical contact");
}

void BM_Residual(benchmark::State& st) {
  const bool elastic = st.range(0) != 0, profile = st.range(1) != 0;
  const auto& m = model(elastic, profile);
  const auto& system = m->system();
  auto ws = system.makeWorkspace();
  const Eigen::VectorXd x = system.initialState();
  Eigen::VectorXd xdot(x.size());
  system.derivative(0.1, x, xdot, ws);  // warm
  const long allocations = railflex::testing::countAllocations([&] { system.derivative(0.1, x, xdot, ws); });
  for (auto _ : st) {
    system.derivative(0.1, x, xdot, ws);
    benchmark::DoNotOptimize(xdot.data());
  }
  st.counters["states"] = static_cast<double>(x.size());
  st.counters["modes"] = system.tree().elasticBodies().empty() ? 0.0 : system.tree().elasticBodies()[0].model->modes();
  st.counters["allocations_per_eval"] = static_cast<double>(allocations);
  st.SetLabel(label(elastic, profile));
}
BENCHMARK(BM_Residual)->ArgsProduct({{0, 1}, {0, 1}});

// 0.1 simulated seconds with CVODE BDF at the scenario's tolerances; the cost per step.
void BM_SimulatedTenthSecond(benchmark::State& st) {
  const bool elastic = st.range(0) != 0, profile = st.range(1) != 0;
  const auto& m = model(elastic, profile);
  railflex::Monitor monitor;
  long steps = 0, rhs = 0;
  for (auto _ : st) {
    railflex::engine::State state = railflex::engine::initialState(*m);
    railflex::engine::advance(*m, state, 0.1, monitor);
    steps = state.stats.steps;
    rhs = state.stats.rhs_evaluations;
  }
  st.counters["steps"] = static_cast<double>(steps);
  st.counters["rhs_per_step"] = static_cast<double>(rhs) / static_cast<double>(steps);
  st.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.SetLabel(label(elastic, profile));
}
BENCHMARK(BM_SimulatedTenthSecond)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
