#include "core/fe/model_input.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/fe/import/import_model.h"
#include "core/fe/wheelset_mesh.h"

namespace railflex::fe {

Mesh loadMesh(const std::filesystem::path& file, const std::string& format) {
  const bool wheelset =
      format == "wheelset" || (format == "auto" && (file.extension() == ".json" || file.extension() == ".JSON"));
  if (wheelset) return wheelsetMesh(readWheelsetFile(file));
  io::ImportRequest request;
  request.mesh = file;
  request.format = format;
  return io::importModel(request).mesh;
}

std::string reductionHash(const ReductionInputs& in) {
  nlohmann::json j;
  j["source"] = in.source_hash;
  j["E"] = in.material.E;
  j["nu"] = in.material.nu;
  j["rho"] = in.material.rho;
  j["element"] = in.assembly.formulation == HexFormulation::Incompatible ? "hex8i" : "hex8";
  j["mass"] = in.assembly.mass == MassType::Lumped ? "lumped" : "consistent";
  // hex8i's consistent mass includes its incompatible modes since this key was added: reductions made
  // before (no key) do not match and are redone.
  j["incompatible_mode_mass"] =
      in.assembly.incompatible_mass == IncompatibleModeMass::Condensed ? "condensed" : "omitted";
  j["interface"] = in.cb.interface_sets;
  j["modes"] = in.cb.fixed_interface_modes;
  j["fmax"] = in.cb.fmax;
  j["damping"] = in.cb.damping_ratio;
  j["format_version"] = 1;
  if (in.matrices.K.rows() > 0) j["imported_matrices"] = true;
  // The same files read in another unit system are another body; SI sources keep their old hash.
  if (in.units != "m-kg-s") j["units"] = in.units;
  // Keys of the static correction only when there is one: reductions without it keep their hash.
  if (in.cb.static_correction != StaticCorrection::None) {
    // The set's name and its loads (surface, direction, harmonic, sine): a changed set reduces again.
    nlohmann::json loads = nlohmann::json::array();
    for (const auto& l : staticCorrectionSet(in.mesh, in.cb.static_correction))
      loads.push_back({l.surface, static_cast<int>(l.direction), l.harmonic, l.sine});
    j["static_correction"] = {{"set", toString(in.cb.static_correction)}, {"loads", loads}};
  }
  if (in.cb.correction_loads.size() > 0) {
    const auto& F = in.cb.correction_loads;
    j["correction_loads"] = hashText(std::string(reinterpret_cast<const char*>(F.data()), F.size() * sizeof(double)));
    j["correction_load_count"] = F.cols();
  }
  if (in.cb.static_correction != StaticCorrection::None || in.cb.correction_loads.size() > 0)
    j["correction_tolerance"] = in.cb.correction_tolerance;
  return hashText(j.dump());
}

ModalBody reduce(const ReductionInputs& in) {
  const bool imported = in.matrices.K.rows() > 0;
  const auto cb = imported ? craigBampton(in.mesh, in.matrices, in.material, in.assembly.formulation, in.cb)
                           : craigBampton(in.mesh, in.material, in.assembly, in.cb);
  ModalBody b;
  b.mesh = in.mesh;
  b.lumped_mass = lumpedNodalMasses(in.mesh, in.material.rho);
  if (imported) {  // row sums of the imported mass matrix (x rows), the lumped mass it implies
    const Eigen::VectorXd rows = in.matrices.M * Eigen::VectorXd::Ones(in.mesh.dofCount());
    for (int k = 0; k < in.mesh.nodeCount(); ++k) b.lumped_mass[k] = rows[3 * k];
  }
  b.H = cb.H;
  b.frequencies_hz = cb.frequencies_hz;
  b.damping_ratio = cb.damping_ratio;
  b.stress_modes = cb.stress_modes;
  b.interface_sets = in.cb.interface_sets;
  b.interface_points = cb.interface_points;
  b.static_correction = in.cb.static_correction != StaticCorrection::None ? toString(in.cb.static_correction)
                        : in.cb.correction_loads.size() > 0               ? "custom"
                                                                          : "none";
  b.correction_vectors = cb.correction_vectors;
  computeInvariants(b);
  b.input_hash = reductionHash(in);
  nlohmann::json p;
  p["source"] = in.source;
  p["source_hash"] = in.source_hash;
  p["source_units"] = in.units;
  p["method"] = "Craig-Bampton, rigid interface ties, orthogonalized, rigid-body modes removed";
  p["fixed_interface_modes"] = cb.fixed_interface_hz.size();
  p["static_correction"] = b.static_correction;
  p["correction_loads"] = cb.correction_loads;
  p["correction_vectors"] = cb.correction_vectors;
  p["seconds"] = {{"eigen", cb.seconds.eigen},
                  {"static_solutions", cb.seconds.static_solutions},
                  {"correction", cb.seconds.correction},
                  {"stress", cb.seconds.stress}};
  p["orthonormality_error"] = cb.orthonormality_error;
  p["rigid_coupling"] = cb.rigid_coupling;
  p["fixed_interface_hz"] =
      std::vector<double>(cb.fixed_interface_hz.data(), cb.fixed_interface_hz.data() + cb.fixed_interface_hz.size());
  if (cb.full_model_hz.size() > 0)
    p["full_model_hz"] =
        std::vector<double>(cb.full_model_hz.data(), cb.full_model_hz.data() + cb.full_model_hz.size());
  b.provenance = p.dump();
  return b;
}

bool reduceOrReuse(const ReductionInputs& in, const std::filesystem::path& out, ModalBody& body, bool force) {
  const auto hash = reductionHash(in);
  if (!force && rfmodalInputHash(out) == hash) {
    body = readRfmodal(out);
    return true;
  }
  body = reduce(in);
  writeRfmodal(out, body);
  return false;
}

}  // namespace railflex::fe
