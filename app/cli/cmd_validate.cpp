// railflex validate FILE...: reports every problem of each scenario file.
#include <iostream>

#include "app/cli/command.h"
#include "core/base/json_file.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/scenario.h"

namespace railflex::cli {
namespace {

int validateFiles(const std::vector<std::string>& files) {
  int bad = 0;
  for (const auto& file : files) {
    std::vector<Issue> issues;
    try {
      issues = engine::checkScenarioDocument(railflex::readJsonFile(file), file);
    } catch (const InputError& e) {
      issues = e.issues();
    }
    if (issues.empty()) {
      std::cout << file << ": valid\n";
      continue;
    }
    ++bad;
    std::cerr << file << ": " << issues.size() << " problem(s)\n";
    for (const auto& issue : issues) std::cerr << "  " << issue.toString() << '\n';
  }
  return bad ? kInvalidInput : kOk;
}

const RegisterCommand registration{
    "validate", "Check scenario files and report every problem of each (exit code 2 if any)", [](CLI::App& app) {
      auto files = std::make_shared<std::vector<std::string>>();
      app.add_option("FILE", *files, "Scenario files (.json)")->required();
      return [files] { return validateFiles(*files); };
    }};

}  // namespace
}  // namespace railflex::cli
