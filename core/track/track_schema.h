#pragma once
// JSON schema of the `track` object (route, irregularities, track model) and its reading into the plain
// TrackDescription. The scenario file embeds this object as "track"; docs/track.md lists every field.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/base/schema.h"
#include "core/track/track_description.h"

namespace railflex::track {

const railflex::schema::ObjectSpec& trackSchema();

// Validates `track` (strict, defaults filled) and reads it, including the CSV files it names (relative
// paths resolve against `base_dir`). Throws InputError listing every problem with its JSON pointer below
// `pointer` (e.g. "/track"), or the CSV file and line.
TrackDescription readTrack(const nlohmann::json& track, const std::filesystem::path& base_dir, const std::string& file,
                           const std::string& pointer = "");

// The `track` object of a scenario file (errors below "/track"): as readTrack, but a track without a route
// runs on a straight line of `length` (the scenario's default track).
TrackDescription readScenarioTrack(const nlohmann::json& track, const std::filesystem::path& base_dir,
                                   const std::string& file);
// The scenario's rule on its own: `track` with a straight route of its `length` (100 m without one) when it
// has no route elements and no table file; otherwise unchanged.
nlohmann::json withScenarioRoute(const nlohmann::json& track);

}  // namespace railflex::track
