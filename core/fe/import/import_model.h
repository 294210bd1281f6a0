#pragma once
// One entry point for everything users bring from FE tools: the mesh (CalculiX/Abaqus .inp, NASTRAN
// bulk data, ANSYS .cdb, universal file .unv), optional stiffness and mass matrices (CalculiX .sti/.mas
// + .dof, Abaqus .mtx, ANSYS Harwell-Boeing + .mapping) and optional mode shapes (CalculiX .frd,
// NASTRAN .pch, the .unv file's own 55/2414 datasets), and the checks of what was read.
#include <filesystem>
#include <string>

#include "core/fe/element.h"
#include "core/fe/import/imported_model.h"
#include "core/fe/import/unit_system.h"

namespace railflex::fe::io {

struct ImportRequest {
  std::filesystem::path mesh;
  std::string format = "auto";      // auto | calculix | abaqus | nastran | ansys | unv
  std::filesystem::path stiffness;  // matrix files (empty: none)
  std::filesystem::path mass;
  std::filesystem::path dof_map;  // CalculiX .dof / ANSYS .mapping (empty: beside the stiffness file, same stem)
  std::filesystem::path shapes;   // .frd / .pch (a .unv mesh brings its own modes)
  UnitSystem units = UnitSystem::MeterKilogramSecond;  // the files' units; the model is converted to SI
};

// The mesh format of `file`: `format` unless "auto", else by extension (.inp, .bdf/.nas/.blk/.dat,
// .cdb, .unv/.uff), else by content. Throws InputError when it cannot tell.
std::string detectMeshFormat(const std::filesystem::path& file, const std::string& format);

// Everything the request names, read and converted from `request.units` to SI.
ImportedModel importModel(const ImportRequest& request);

// K and M to analyse: the imported ones, RailFlex's own (assembled from `material`, `assembly`) where
// a matrix was not imported.
SystemMatrices analysisMatrices(const ImportedModel& model, const IsotropicMaterial& material,
                                const AssemblyOptions& assembly);

struct ImportCheck {
  int nodes = 0, elements = 0, modes = 0, dofs = 0, fixed_dofs = 0;
  bool has_stiffness = false, has_mass = false;
  double mass_normalization_error = -1;  // max |Phi^T M Phi - I| over the imported modes (-1: no modes)
  Eigen::VectorXd rayleigh_hz;           // sqrt(phi^T K phi / phi^T M phi) / 2 pi of each imported mode
  std::vector<std::string> warnings;
};

// Counts, and for imported modes their mass normalization and Rayleigh frequencies with `K`, `M` (the
// imported matrices, or RailFlex's own where a matrix is missing).
ImportCheck checkImport(const ImportedModel& model, const SparseMatrix& K, const SparseMatrix& M);

}  // namespace railflex::fe::io
