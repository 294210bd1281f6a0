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

fe::ModalBody reducedWheelset(const std::filesystem::path& geometry, const model::WheelsetReductionSpec& spec,
                              std::filesystem::path& cached) {
  fe::ReductionInputs in;
  in.mesh = fe::loadMesh(geometry, "wheelset");
  in.material = fe::readWheelsetFile(geometry).material;
  in.assembly.mass = fe::MassType::Lumped;  // the multibody engine lumps the masses at the nodes
  std::istringstream names(spec.interfaces);
  for (std::string name; std::getline(names, name, ',');)
    if (!name.empty()) in.cb.interface_sets.push_back(name);
  for (const auto& name : in.cb.interface_sets)
    if (!fe::findNodeSet(in.mesh, name))
      throw InputError(geometry.string(), "reduction/interfaces",
                       fmt::format("the wheelset mesh has no node set \"{}\" (its axle segments name them)", name));
  in.cb.fixed_interface_modes = spec.fixed_interface_modes;
  in.cb.fmax = spec.fmax;
  in.cb.damping_ratio = spec.damping_ratio;
  in.source = geometry.string();
  in.source_hash = fe::hashFile(geometry);
  const std::string hash = fe::reductionHash(in);
  const auto dir = reductionCacheDir();
  std::filesystem::create_directories(dir);
  cached = dir / fmt::format("{}-{}.rfmodal", geometry.stem().string(), hash.substr(0, 16));
  fe::ModalBody body;
  if (fe::rfmodalInputHash(cached) == hash) return fe::readRfmodal(cached);
  const auto own = dir / fmt::format("{}.{}.part", cached.filename().string(), static_cast<long>(::getpid()));
  fe::reduceOrReuse(in, own, body, true);
  std::filesystem::rename(own, cached);
  return body;
}

}  // namespace railflex::engine
