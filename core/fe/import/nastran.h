#pragma once
// NASTRAN input: bulk data (GRID, CHEXA, CPENTA, CTETRA, SPC1/SET1 as node sets, MAT1 as the material)
// in small field (8 characters), large field (16 characters, "GRID*" with "*" continuations) and free
// field (commas), with continuation lines; and SOL 103 eigenvectors from the punch file (.pch,
// $EIGENVECTOR blocks with "$EIGENVALUE = ... MODE = n" headers). Streamed; errors name file and line.
#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "core/fe/material.h"
#include "core/fe/mesh.h"

namespace railflex::fe::io {

struct NastranDeck {
  Mesh mesh;                                  // node_ids = GRID ids; node sets "SPC1_<sid>", "SET1_<sid>"
  std::optional<IsotropicMaterial> material;  // the first MAT1 (with RHO) if any
  int reoriented = 0;                         // elements whose node order was mirrored
};

NastranDeck readNastranBulk(const std::filesystem::path& file);

struct PunchModes {
  Eigen::VectorXd eigenvalues;     // [1/s^2]
  Eigen::VectorXd frequencies_hz;  // sqrt(eigenvalue) / 2 pi
  Eigen::MatrixXd modes;           // 3N x m over `mesh` (translations T1-T3)
  int missing_nodes = 0;           // mesh nodes without a value in some mode (left zero)
};

PunchModes readNastranPunch(const std::filesystem::path& file, const Mesh& mesh);

}  // namespace railflex::fe::io
