#pragma once
// Loading what the FE commands take as input: a mesh file of an FE tool (by format or by extension) or
// a RailFlex wheelset file (.json), which is meshed. Reduction of a mesh into a ModalBody, with reuse of
// an existing .rfmodal whose input hash matches.
#include <filesystem>
#include <string>

#include "core/fe/craig_bampton.h"
#include "core/fe/mesh.h"
#include "core/fe/rfmodal.h"

namespace railflex::fe {

// format: auto | calculix | abaqus | nastran | ansys | unv | wheelset (core/fe/import). Throws InputError
// for an unknown format.
Mesh loadMesh(const std::filesystem::path& file, const std::string& format = "auto");

struct ReductionInputs {
  Mesh mesh;
  IsotropicMaterial material;
  AssemblyOptions assembly;
  CraigBamptonOptions cb;
  SystemMatrices matrices;       // imported full K and M over the mesh's DOFs (empty: assembled from the material)
  std::string source_hash;       // hash of the source file(s)
  std::string source;            // source description for the provenance
  std::string units = "m-kg-s";  // unit system of the source files (already converted to SI in the mesh and matrices)
};

// Hash of everything the reduction depends on (source hash, material, element, mass, CB options).
std::string reductionHash(const ReductionInputs& in);

ModalBody reduce(const ReductionInputs& in);

// Reduces and writes `out`, unless `out` already holds a reduction with the same input hash (then it is
// only read). Returns true when the file was reused.
bool reduceOrReuse(const ReductionInputs& in, const std::filesystem::path& out, ModalBody& body, bool force = false);

}  // namespace railflex::fe
