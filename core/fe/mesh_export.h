#pragma once
// Mesh export: CalculiX / Abaqus input deck (.inp) and VTK unstructured grid (.vtu, ASCII XML).
#include <array>
#include <filesystem>
#include <string>

#include "core/fe/element.h"
#include "core/fe/material.h"
#include "core/fe/mesh.h"

namespace railflex::fe {

struct InpOptions {
  HexFormulation formulation = HexFormulation::Incompatible;  // C3D8I or C3D8
  bool with_material = false;                                 // *MATERIAL + *SOLID SECTION over all elements
  IsotropicMaterial material;
  int frequency_modes = 0;  // > 0: append a *FREQUENCY step for this many modes
  std::string clamp_set;    // node set held fixed in that step (empty: free body)
};

// The deck text: *NODE, *ELEMENT (C3D8I/C3D8 and C3D6, 1-based ids), *NSET for every node set, then the
// optional material and frequency step.
std::string inpText(const Mesh& mesh, const InpOptions& options);
void writeInp(const std::filesystem::path& file, const Mesh& mesh, const InpOptions& options);

// VTK's cell type of an element (VTK_HEXAHEDRON 12, VTK_WEDGE 13) and its node order: VTK cell node a is
// element node vtkNodeOrder(type)[a] (VTK's wedge lists its first triangle with the normal pointing away from
// the second, CalculiX's C3D6 towards it).
int vtkCellType(ElementType type);
const std::array<int, 8>& vtkNodeOrder(ElementType type);

// VTK XML unstructured grid with point data "section" and "predecessor" when the mesh was revolved.
void writeVtu(const std::filesystem::path& file, const Mesh& mesh);

}  // namespace railflex::fe
