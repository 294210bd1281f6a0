#include "core/engine/wheelset_reduction.h"

#include <cstdlib>
#include <sstream>

#include <fmt/format.h>
#include <unistd.h>

#include "core/base/error.h"
#include "core/fe/model_input.h"
#include "core/fe/wheelset_geometry.h"

namespace railflex::engine {

std::filesystem::path reductionCacheDir() {
  if (const char* dir = std::getenv("RAILFLEX_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "railflex" / "reductions";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "railflex" / "reductions";
  return std::filesystem::temp_directory_path() / "railflex-reductions";
}

namespace {

// Everything of the reduction but the mesh (the hash does not need it).
fe::ReductionInputs reductionInputs(const std::filesystem::path& geometry, const model::WheelsetReductionSpec& spec) {
  fe::ReductionInputs in;
  in.material = fe::readWheelsetFile(geometry).material;
  in.assembly.mass = fe::MassType::Lumped;  // the multibody engine lumps the masses at the nodes
  std::istringstream names(spec.interfaces);
  for (std::string name; std::getline(names, name, ',');)
    if (!name.empty()) in.cb.interface_sets.push_back(name);
  in.cb.fixed_interface_modes = spec.fixed_interface_modes;
  in.cb.fmax = spec.fmax;
  in.cb.damping_ratio = spec.damping_ratio;
  in.cb.static_correction = fe::parseStaticCorrection(spec.static_correction, "reduction/static_correction");
  in.source = geometry.string();
  in.source_hash = fe::hashFile(geometry);
  return in;
}

std::filesystem::path cacheFile(const std::filesystem::path& geometry, const std::string& hash) {
  return reductionCacheDir() / fmt::format("{}-{}.rfmodal", geometry.stem().string(), hash.substr(0, 16));
}

}  // namespace

CachedReduction cachedReduction(const std::filesystem::path& geometry, const model::WheelsetReductionSpec& spec) {
  const std::string hash = fe::reductionHash(reductionInputs(geometry, spec));
  CachedReduction c{cacheFile(geometry, hash)};
  c.ready = fe::rfmodalInputHash(c.file) == hash;
  return c;
}

std::filesystem::path wheelsetGeometryFile(const model::Scenario& s, size_t index) {
  return s.file.parent_path() / s.wheelsets[index].elastic.geometry;
}

std::vector<size_t> pendingReductions(const model::Scenario& s) {
  std::vector<size_t> pending;
  for (size_t i = 0; i < s.wheelsets.size(); ++i) {
    const auto& w = s.wheelsets[i];
    if (w.type != "elastic" || w.elastic.geometry.empty()) continue;
    try {
      if (!cachedReduction(wheelsetGeometryFile(s, i), w.elastic.reduction).ready) pending.push_back(i);
    } catch (const std::exception&) {
    }
  }
  return pending;
}

fe::ModalBody reducedWheelset(const std::filesystem::path& geometry, const model::WheelsetReductionSpec& spec,
                              std::filesystem::path& cached) {
  fe::ReductionInputs in = reductionInputs(geometry, spec);
  in.mesh = fe::loadMesh(geometry, "wheelset");
  for (const auto& name : in.cb.interface_sets)
    if (!fe::findNodeSet(in.mesh, name))
      throw InputError(geometry.string(), "reduction/interfaces",
                       fmt::format("the wheelset mesh has no node set \"{}\" (its axle segments name them)", name));
  const std::string hash = fe::reductionHash(in);
  cached = cacheFile(geometry, hash);
  std::filesystem::create_directories(cached.parent_path());
  if (fe::rfmodalInputHash(cached) == hash) return fe::readRfmodal(cached);
  const auto own =
      cached.parent_path() / fmt::format("{}.{}.part", cached.filename().string(), static_cast<long>(::getpid()));
  fe::ModalBody body;
  fe::reduceOrReuse(in, own, body, true);
  std::filesystem::rename(own, cached);
  return body;
}

fe::ModalBody elasticWheelsetModal(const model::Scenario& s, size_t index) {
  const auto& spec = s.wheelsets.at(index).elastic;
  if (!spec.geometry.empty()) {
    std::filesystem::path cached;
    return reducedWheelset(wheelsetGeometryFile(s, index), spec.reduction, cached);
  }
  return fe::readRfmodal(s.file.parent_path() / spec.modal);
}

}  // namespace railflex::engine
