#pragma once
// The scenario being edited: its JSON document with undo (json_document.h) and the file it belongs to.
// Validation works on the very document that is saved.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/model/scenario.h"
#include "ui/widgets/json_document.h"

namespace railflex::widgets {

class ScenarioDocument : public JsonDocument {
  Q_OBJECT
 public:
  explicit ScenarioDocument(QObject* parent = nullptr);

  // A new, valid scenario with one wheelset and every default filled in.
  static nlohmann::json defaultDocument();

  // Replaces the document (open / new); clears the undo history.
  void reset(nlohmann::json document, std::filesystem::path file);
  // Reads a scenario file. Malformed JSON throws InputError; a document that fails validation is
  // still loaded (so it can be fixed), its problems are then in issues().
  void open(const std::filesystem::path& file);
  // Writes the document atomically; throws SystemError.
  void saveAs(const std::filesystem::path& file);

  const std::filesystem::path& file() const { return file_; }

  std::vector<Issue> issues() const;
  // The validated scenario, or nullopt when the document has problems.
  std::optional<model::Scenario> scenario() const;

 signals:
  void valueChanged(const QString& pointer);
  void documentReset();

 private:
  void applied(const std::string& pointer) override;

  std::filesystem::path file_;
};

}  // namespace railflex::widgets
