#include "ui/widgets/scenario_document.h"

#include <fstream>
#include <sstream>

#include <QUndoCommand>

#include "core/engine/vehicle_builder.h"
#include "core/model/json_file.h"

namespace railflex::widgets {

namespace {

// One edit of the document: the value at `pointer` before and after.
class SetValueCommand : public QUndoCommand {
 public:
  SetValueCommand(ScenarioDocument* document, std::string pointer, nlohmann::json before, nlohmann::json after,
                  const QString& label)
      : QUndoCommand(label),
        document_(document),
        pointer_(std::move(pointer)),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void undo() override { document_->apply(pointer_, before_); }
  void redo() override { document_->apply(pointer_, after_); }

 private:
  ScenarioDocument* document_;
  std::string pointer_;
  nlohmann::json before_, after_;
};

}  // namespace

ScenarioDocument::ScenarioDocument(QObject* parent) : QObject(parent) {}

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
  document_ = std::move(document);
  file_ = std::move(file);
  undo_.clear();
  undo_.setClean();
  emit documentReset();
}

void ScenarioDocument::open(const std::filesystem::path& file) {
  nlohmann::json document = model::readJsonFile(file);
  // A valid file is shown with every default filled in; an invalid one exactly as written.
  if (model::validateScenario(document, file.string()).empty())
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

nlohmann::json ScenarioDocument::value(const std::string& pointer) const {
  const nlohmann::json::json_pointer p(pointer);
  return document_.contains(p) ? document_.at(p) : nlohmann::json();
}

void ScenarioDocument::edit(const std::string& pointer, const nlohmann::json& new_value, const QString& label) {
  const nlohmann::json old_value = value(pointer);
  if (old_value == new_value) return;
  undo_.push(new SetValueCommand(this, pointer, old_value, new_value, label));
}

void ScenarioDocument::apply(const std::string& pointer, const nlohmann::json& v) {
  const nlohmann::json::json_pointer p(pointer);
  if (v.is_null()) {
    if (document_.contains(p)) {
      auto& parent = document_.at(p.parent_pointer());
      if (parent.is_object()) parent.erase(p.back());
    }
  } else {
    document_[p] = v;
  }
  emit valueChanged(QString::fromStdString(pointer));
}

std::vector<Issue> ScenarioDocument::issues() const {
  // Everything a run would reject, force elements and their references included.
  return engine::checkScenarioDocument(document_, file_.string());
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
