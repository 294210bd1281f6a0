#pragma once
// The track object being edited in the layout editor: a JSON object following track::trackSchema()
// (route, irregularities, model), its undo stack and its validation by track::readTrack. Every edit is
// a JSON-pointer (old value, new value) pair, as in ScenarioDocument, so undo restores exactly what was
// there (including "absent, default applies").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QUndoStack>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/track/track_description.h"

namespace railflex::widgets {

class TrackDocument : public QObject {
  Q_OBJECT
 public:
  explicit TrackDocument(QObject* parent = nullptr);

  // Replaces the track (clears the undo history). CSV files it names resolve against base_dir.
  void reset(nlohmann::json track, std::filesystem::path base_dir = {});
  const nlohmann::json& json() const { return track_; }
  QUndoStack* undoStack() { return &undo_; }

  // Value at a JSON pointer below the track object ("/route/elements/2/radius"), or null when absent.
  nlohmann::json value(const std::string& pointer) const;
  // An undoable edit; a null value removes the field (its default applies).
  void edit(const std::string& pointer, const nlohmann::json& new_value, const QString& label);
  // Applies a value without recording it (used by the undo commands).
  void apply(const std::string& pointer, const nlohmann::json& value);

  // The problems of the current track (JSON pointers below the track object); empty when valid.
  const std::vector<Issue>& issues() const { return issues_; }
  // The validated track, or nullopt while it has problems.
  const std::optional<track::TrackDescription>& description() const { return description_; }
  // The elements of the route ("/route/elements"), an empty array if absent.
  nlohmann::json elements() const;

 signals:
  // After every change (edit, undo, redo, reset); the validation is up to date.
  void changed();
  // After an edit, undo or redo (not after reset): the track the user made.
  void edited();

 private:
  void validate();

  nlohmann::json track_ = nlohmann::json::object();
  std::filesystem::path base_dir_;
  QUndoStack undo_;
  std::vector<Issue> issues_;
  std::optional<track::TrackDescription> description_;
};

// "Row 3 (curve), radius" for "/route/elements/2/radius"; "Irregularities, wavelength min" otherwise.
QString describeTrackPointer(const nlohmann::json& track, const std::string& pointer);

}  // namespace railflex::widgets
