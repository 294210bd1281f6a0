#pragma once
// Element conventions differ between FE tools (face orientation, degenerate elements): bring every
// element of an imported mesh to RailFlex's positive orientation (CalculiX order) and check it.
#include <string>

#include "core/fe/mesh.h"

namespace railflex::fe::io {

// A 4-node tetrahedron as the collapsed wedge (a, b, c, d, d, d) (RailFlex has no tetra element).
Element tetraAsWedge(int a, int b, int c, int d);

// Mirrors every element whose Jacobian is negative at its integration points (swaps its two faces'
// winding). Returns the number of elements reordered.
int orientElements(Mesh& mesh);

}  // namespace railflex::fe::io
