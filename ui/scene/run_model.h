#pragma once
// The model of a run read back from its result file: the scenario text the run stored (/run/scenario),
// finalized again with its relative paths (modal files, geometry, visual meshes, track tables) resolved
// against the scenario file it was read from. Shared by `railflex export --vtk` and the GUI's playback of
// an opened result.
#include <filesystem>
#include <memory>

#include "core/engine/model.h"
#include "core/results/result_file.h"

namespace railflex::scene {

// The scenario file the run's relative paths resolve against: `given` when not empty, else
// /run/scenario_file when its folder still exists, else a file in the result file's own folder.
std::filesystem::path runScenarioFile(const std::filesystem::path& result, const results::RunInfo& info,
                                      const std::filesystem::path& given = {});

// Throws InputError naming the result file and /run/scenario (no scenario, not JSON) or the scenario's
// own problems with a hint to give the scenario file when the files have moved.
std::shared_ptr<const engine::Model> runModel(const std::filesystem::path& result, const results::RunInfo& info,
                                              const std::filesystem::path& scenario_file);

}  // namespace railflex::scene
