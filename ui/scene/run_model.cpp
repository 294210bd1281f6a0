#include "ui/scene/run_model.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/base/error.h"

namespace railflex::scene {

namespace fs = std::filesystem;

fs::path runScenarioFile(const fs::path& result, const results::RunInfo& info, const fs::path& given) {
  if (!given.empty()) return fs::absolute(given);
  if (!info.scenario_file.empty() && fs::is_directory(fs::path(info.scenario_file).parent_path()))
    return info.scenario_file;
  return fs::absolute(result).parent_path() / "scenario.json";  // only its folder is used
}

std::shared_ptr<const engine::Model> runModel(const fs::path& result, const results::RunInfo& info,
                                              const fs::path& scenario_file) {
  if (info.scenario.empty()) throw InputError(result.string(), "/run/scenario", "the result file holds no scenario");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(info.scenario);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(result.string(), "/run/scenario", std::string("not a JSON scenario: ") + e.what());
  }
  try {
    return engine::Model::finalize(model::scenarioFromJson(document, scenario_file.string()));
  } catch (const InputError& e) {
    std::vector<Issue> issues = e.issues();
    issues.push_back({result.string(), "/run/scenario",
                      fmt::format("the run's scenario, its files taken relative to {}: give the scenario file the "
                                  "run read with --scenario when the files have moved",
                                  scenario_file.parent_path().string())});
    throw InputError(std::move(issues));
  }
}

}  // namespace railflex::scene
