#pragma once
// What an importer brings from an FE tool: the mesh, and optionally its stiffness and mass matrices and
// its mode shapes with frequencies, all mapped onto the mesh's DOFs (3 per node, DOF 3k + d, the mesh's
// node order). DOFs that the tool's matrices leave out (held fixed there) are flagged.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/assembly.h"
#include "core/fe/material.h"
#include "core/fe/mesh.h"

namespace railflex::fe::io {

struct ImportedModel {
  Mesh mesh;
  SparseMatrix K;                             // 3N x 3N or empty
  SparseMatrix M;                             // 3N x 3N or empty
  std::vector<bool> fixed;                    // per DOF: absent from (or penalized in) the tool's matrices
  Eigen::MatrixXd modes;                      // 3N x m, as written by the tool (zeros where it wrote nothing)
  Eigen::VectorXd frequencies_hz;             // the tool's frequency of every mode [Hz]
  std::optional<IsotropicMaterial> material;  // stated in the files (NASTRAN MAT1), if any
  std::vector<std::string> warnings;
  std::vector<std::string> files;  // every file read (for hashing and provenance)

  bool hasStiffness() const { return K.rows() > 0; }
  bool hasMass() const { return M.rows() > 0; }
  int modeCount() const { return static_cast<int>(modes.cols()); }
  int fixedCount() const;
};

}  // namespace railflex::fe::io
