#pragma once
// The track object being edited in the layout editor: a JSON object following track::trackSchema()
// (route, irregularities, model) with undo (json_document.h), validated by track::readTrack after every
// change.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/track/track_description.h"
#include "ui/widgets/json_document.h"

namespace railflex::widgets {

class TrackDocument : public JsonDocument {
  Q_OBJECT
 public:
  explicit TrackDocument(QObject* parent = nullptr);

  // Replaces the track (clears the undo history). CSV files it names resolve against base_dir.
  void reset(nlohmann::json track, std::filesystem::path base_dir = {});

  // The problems of the current track (JSON pointers below the track object); empty when valid.
  const std::vector<Issue>& issues() const { return issues_; }
  // The validated track, or nullopt while it has problems.
  const std::optional<track::TrackDescription>& description() const { return description_; }
  // The folder relative file names of the track resolve against.
  const std::filesystem::path& baseDir() const { return base_dir_; }
  // The elements of the route ("/route/elements"), an empty array if absent.
  nlohmann::json elements() const;

 signals:
  // After every change (edit, undo, redo, reset); the validation is up to date.
  void changed();
  // After an edit, undo or redo (not after reset): the track the user made.
  void edited();

 private:
  void applied(const std::string& pointer) override;
  void validate();

  std::filesystem::path base_dir_;
  std::vector<Issue> issues_;
  std::optional<track::TrackDescription> description_;
};

// "Row 3 (curve), radius" for "/route/elements/2/radius"; "Irregularities, wavelength min" otherwise.
QString describeTrackPointer(const nlohmann::json& track, const std::string& pointer);

}  // namespace railflex::widgets
