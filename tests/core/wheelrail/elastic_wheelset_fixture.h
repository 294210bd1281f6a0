#pragma once
// The coarse elastic wheelset of the engine tests: examples/elastic-wheelset-geometry.json (15 deg
// sections, 5 cm elements) reduced once per test executable by Craig-Bampton with the journals as
// interfaces, and scenarios around it written into a scratch folder.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/fe/model_input.h"
#include "core/fe/rfmodal.h"
#include "core/fe/wheelset_geometry.h"
#include "test_support.h"

namespace railflex::testing {

// The reduced coarse wheelset (12 fixed-interface modes + 12 interface modes - 6 rigid = 18 modes),
// written once to the build tree and reused while its input hash matches. ctest runs every test case as
// its own process, several at once: each reduces into a file of its own and renames it into place
// (atomic), so a reader never sees a half-written file.
inline const std::filesystem::path& coarseWheelsetModal() {
  static const std::filesystem::path file = [] {
    const auto input = sourceDir() / "examples" / "elastic-wheelset-geometry.json";
    fe::ReductionInputs in;
    in.mesh = fe::loadMesh(input, "wheelset");
    in.material = fe::readWheelsetFile(input).material;
    in.assembly.mass = fe::MassType::Lumped;  // the multibody engine lumps the masses at the nodes
    in.cb.interface_sets = {"journal_left", "journal_right"};
    in.cb.fixed_interface_modes = 12;
    in.cb.damping_ratio = 0.01;
    in.source = input.string();
    in.source_hash = fe::hashFile(input);
    const auto dir = binaryDir() / "test-scratch" / "elastic-wheelset";
    std::filesystem::create_directories(dir);
    const auto out = dir / "coarse.rfmodal";
    if (fe::rfmodalInputHash(out) == fe::reductionHash(in)) return out;
    const auto own = dir / fmt::format("coarse-{}.rfmodal", static_cast<long>(::getpid()));
    fe::ModalBody body;
    fe::reduceOrReuse(in, own, body, true);
    std::filesystem::rename(own, out);
    return out;
  }();
  return file;
}

// A scenario with one wheelset on rigid straight track; `wheelset` fields override the defaults.
inline nlohmann::json singleWheelsetScenario(const nlohmann::json& wheelset, double end_time) {
  nlohmann::json w = {
      {"name", "ws"},    {"mass", 1000.0},          {"inertia", {500.0, 100.0, 500.0}}, {"radius", 0.46},
      {"conicity", 0.1}, {"contact_distance", 1.5}, {"initial", {{"y", 0.003}}}};
  w.update(wheelset);
  return {{"format", "railflex-scenario"},
          {"version", 1},
          {"name", "elastic wheelset test"},
          {"vehicle", {{"wheelsets", {w}}}},
          {"track", {{"length", 100}}},
          {"simulation", {{"speed", 5.0}, {"end_time", end_time}, {"output_rate", 200}, {"max_step", 0.002}}}};
}

inline std::filesystem::path writeScenario(const std::filesystem::path& dir, const std::string& name,
                                           const nlohmann::json& scenario) {
  const auto file = dir / name;
  std::ofstream(file) << scenario.dump(2);
  return file;
}

}  // namespace railflex::testing
