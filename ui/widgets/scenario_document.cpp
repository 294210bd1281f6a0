#include "ui/widgets/scenario_document.h"

#include <fstream>
#include <sstream>

#include "core/base/json_file.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/subsystems.h"

namespace railflex::widgets {

ScenarioDocument::ScenarioDocument(QObject* parent) : JsonDocument(parent) {}

nlohmann::json ScenarioDocument::defaultDocument() {
  const nlohmann::json minimal = {
      {"format", model::kScenarioFormat},
      {"version", model::kScenarioVersion},
      {"name", "New scenario"},
      {"vehicle", {{"wheelsets", {{{"name", "wheelset1"}, {"mass", 1500.0}, {"inertia", {800.0, 120.0, 800.0}}}}}}},
  };
  return model::toJson(model::scenarioFromJson(minimal));
}

void ScenarioDocument::reset(nlohmann::json document, std::filesystem::path file) {
  replace(std::move(document));
  file_ = std::move(file);
  emit documentReset();
}

void ScenarioDocument::open(const std::filesystem::path& file) {
  nlohmann::json document = railflex::readJsonFile(file);
  // A valid file is shown with every default filled in; an invalid one exactly as written.
  // A file with subsystems keeps its instances as written (filling defaults would expand them).
  if (!model::hasSubsystems(document) && model::validateScenario(document, file.string()).empty())
    document = model::toJson(model::scenarioFromJson(document, file.string()));
  reset(std::move(document), file);
}

void ScenarioDocument::saveAs(const std::filesystem::path& file) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream out(tmp);
    out << document_.dump(2) << '\n';
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw SystemError("cannot write " + file.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw SystemError("cannot write " + file.string() + ": " + ec.message());
  }
  file_ = file;
  undo_.setClean();
}

void ScenarioDocument::applied(const std::string& pointer) {
  emit valueChanged(QString::fromStdString(pointer));
}

std::vector<Issue> ScenarioDocument::issues() const {
  // Everything a run would reject, force elements and their references included.
  return engine::checkScenarioDocument(document_, file_.string(), engine::WheelsetReductions::Defer);
}

std::optional<model::Scenario> ScenarioDocument::scenario() const {
  try {
    auto s = model::scenarioFromJson(document_, file_.string());
    s.file = file_;
    return s;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace railflex::widgets
