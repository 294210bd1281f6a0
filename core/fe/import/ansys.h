#pragma once
// ANSYS archive (.cdb, CDWRITE): NBLOCK (nodes, Fortran format from the block's format line), EBLOCK
// (solid format: SOLID185/SOLID45 8-node bricks, their degenerate prism and tetrahedron forms), ET
// (element type numbers), CMBLOCK node components (as node sets). Streamed; errors name file and line.
// The Harwell-Boeing stiffness/mass export (HBMAT) and its .mapping file are read by matrix_files.h.
#include <filesystem>
#include <map>

#include "core/fe/mesh.h"

namespace railflex::fe::io {

struct AnsysArchive {
  Mesh mesh;                   // node_ids = ANSYS node numbers; node sets = CMBLOCK node components
  std::map<int, int> skipped;  // element type number -> elements skipped (not 3D linear solids)
  int reoriented = 0;
};

AnsysArchive readAnsysCdb(const std::filesystem::path& file);

}  // namespace railflex::fe::io
