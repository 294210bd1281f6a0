#pragma once
// Element conventions differ between FE tools (face orientation, degenerate elements): bring every
// element of an imported mesh to RailFlex's positive orientation (CalculiX order) and check it.
#include <string>
#include <vector>

#include "core/fe/mesh.h"

namespace railflex::fe::io {

// A 4-node tetrahedron as the collapsed wedge (a, b, c, d, d, d) (RailFlex has no tetra element).
Element tetraAsWedge(int a, int b, int c, int d);

// Mirrors every element whose Jacobian is negative at its integration points (swaps its two faces'
// winding). Returns the number of elements reordered.
int orientElements(Mesh& mesh);

// Removes the nodes no element uses (a deck's shell, beam or mass nodes beside its solids), which would
// leave the stiffness singular, and takes them out of the node sets (a set left empty is removed). The
// external numbers stay (node_ids is filled with k + 1 first if it was empty). Returns the former index
// of every node kept.
std::vector<int> dropUnusedNodes(Mesh& mesh);

}  // namespace railflex::fe::io
