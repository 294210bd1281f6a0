#pragma once
// The reduced body of an elastic wheelset named by its geometry (a RailFlex wheelset file, .json) instead
// of a ready .rfmodal: meshed and reduced by Craig-Bampton on first use, as `railflex reduce` does, and
// cached by the hash of every input (the geometry file, material, element, mass, reduction settings), so
// a scenario runs with `railflex run` alone and later runs read the cache. The cache folder is
// $RAILFLEX_CACHE_DIR, else $XDG_CACHE_HOME/railflex/reductions, else ~/.cache/railflex/reductions
// (the system temporary folder when there is no home). The cached file is written under a name of its own
// and renamed into place, so concurrent runs never read a half-written file.
#include <filesystem>
#include <vector>

#include "core/fe/rfmodal.h"
#include "core/model/scenario.h"

namespace railflex::engine {

std::filesystem::path reductionCacheDir();

// Where the reduction of `geometry` with `spec` is cached and whether it is there (no meshing: the hash
// covers the geometry file and the settings). Throws InputError for an unreadable geometry file.
struct CachedReduction {
  std::filesystem::path file;
  bool ready = false;
};
CachedReduction cachedReduction(const std::filesystem::path& geometry, const model::WheelsetReductionSpec& spec);

// The elastic wheelsets of `s` whose geometry is not reduced yet (index into s.wheelsets). Geometry files
// that cannot be read are left out: the model reports them.
std::vector<size_t> pendingReductions(const model::Scenario& s);
// The geometry file of elastic wheelset `index` (relative paths against the scenario's folder).
std::filesystem::path wheelsetGeometryFile(const model::Scenario& s, size_t index);

// Reduces (or reads from the cache) the wheelset geometry `geometry` with `spec`; `cached` receives the
// cache file. Throws InputError for an unreadable geometry file and for reduction settings that do not
// fit it (e.g. an interface set the mesh does not have).
// The reduced body elastic wheelset `index` of `s` runs with, all its modes: its .rfmodal file (elastic.modal)
// or its geometry reduced as above (elastic.geometry). Throws InputError naming the file.
fe::ModalBody elasticWheelsetModal(const model::Scenario& s, size_t index);

fe::ModalBody reducedWheelset(const std::filesystem::path& geometry, const model::WheelsetReductionSpec& spec,
                              std::filesystem::path& cached);

}  // namespace railflex::engine
