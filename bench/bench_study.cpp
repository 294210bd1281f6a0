// The parent's share of a parameter study's overhead per variant (docs/study.md "Costs"): planning (study file,
// variants, every variant validated as a scenario, the folder written) and collecting (a result file's status and
// quantities into the table). The children's share (fork, model, file) is what `railflex study run` prints.
#include <filesystem>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "core/base/json_file.h"
#include "core/engine/run.h"
#include "core/study/study.h"
#include "core/study/study_folder.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace railflex;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("railflex-bench-study-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A study of `count` speeds of the Klingel example, shortened to 0.05 s, beside its scenario in `dir`.
fs::path writeStudy(const fs::path& dir, int count) {
  json scenario = readJsonFile(fs::path(RAILFLEX_SOURCE_DIR) / "examples" / "wheelset-klingel.json");
  scenario["simulation"]["end_time"] = 0.05;
  writeJsonFile(dir / "klingel.json", scenario);
  const json study = {{"format", "railflex-study"},
                      {"version", 1},
                      {"scenario", "klingel.json"},
                      {"variables", {{{"pointer", "/simulation/speed"}, {"from", 3}, {"to", 7}, {"count", count}}}},
                      {"quantities",
                       {{{"name", "y_max"}, {"channel", "/wheelset1/y"}, {"statistic", "max"}},
                        {{"name", "yq"},
                         {"derived", "nadal_ratio"},
                         {"wheelset", "wheelset1"},
                         {"side", "left"},
                         {"statistic", "abs_max"}}}}};
  writeJsonFile(dir / "study.json", study);
  return dir / "study.json";
}

void BM_StudyPlan(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const fs::path dir = scratch("plan");
  const fs::path file = writeStudy(dir, count);
  for (auto _ : state) {
    fs::remove_all(dir / "out");
    const auto s = study::loadStudy(file);
    auto variants = study::expandVariants(s);
    const auto issues = study::validateVariants(s, variants);
    if (!issues.empty()) state.SkipWithError("invalid study");
    study::writePlan(dir / "out", study::makePlan(s, std::move(variants)));
  }
  state.counters["per_variant"] =
      benchmark::Counter(static_cast<double>(count) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  fs::remove_all(dir);
}
BENCHMARK(BM_StudyPlan)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_StudyCollect(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const fs::path dir = scratch("collect");
  const auto s = study::loadStudy(writeStudy(dir, count));
  const auto plan = study::makePlan(s, study::expandVariants(s));
  const fs::path out = dir / "out";
  study::writePlan(out, plan);
  for (int k = 0; k < count; ++k) {  // the runs, in process (what each child does)
    const json document = readJsonFile(study::runFolder(out, static_cast<size_t>(k)) / "scenario.json");
    const auto model = engine::Model::finalize(model::scenarioFromJson(document, s.scenario_file.string()));
    engine::RunObserver observer;
    engine::runModel(*model, study::runResultFile(out, static_cast<size_t>(k)), observer);
  }
  for (auto _ : state) {
    const auto table = study::collectTable(out);
    benchmark::DoNotOptimize(table.rows.data());
  }
  state.counters["per_file"] = benchmark::Counter(static_cast<double>(count) * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  fs::remove_all(dir);
}
BENCHMARK(BM_StudyCollect)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
