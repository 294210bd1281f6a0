#pragma once
// Assembled stiffness / mass matrices written by FE tools, mapped onto a mesh's DOFs:
// * CalculiX `*FREQUENCY, SOLVER=MATRIXSTORAGE`: job.sti / job.mas ("row column value", 1-based
//   equations, upper triangle) with job.dof (one "node.direction" per equation).
// * Abaqus `*MATRIX GENERATE` + `*MATRIX OUTPUT` (.mtx, FORMAT=MATRIX INPUT, the default):
//   "row node, row dof, column node, column dof, value" (one triangle or square); FORMAT=COORDINATE
//   ("row, column, value" over equations) is read with equation e = 3 (k - 1) + d over the deck's nodes
//   in ascending node-number order, which holds for solid-only models without constraints.
// * ANSYS HBMAT: Harwell-Boeing file (assembled, symmetric RSA or unsymmetric RUA) with the .mapping
//   file ("Matrix Eqn  Node  DOF", one line per equation).
// Constrained DOFs (absent equations, or the 1e36 penalty Abaqus puts on them) are flagged in `fixed`.
// Rotational DOFs are rejected (solid meshes only). Files are streamed; errors name file and line.
#include <filesystem>
#include <vector>

#include <Eigen/SparseCore>

#include "core/fe/assembly.h"
#include "core/fe/mesh.h"

namespace railflex::fe::io {

// Mesh DOF of every equation: 3 * node index + direction, or -1 for an equation to be dropped.
using EquationMap = std::vector<int>;

EquationMap readCalculixDofFile(const std::filesystem::path& file, const Mesh& mesh);
// job.sti or job.mas over the equations of `map`; returns a 3N x 3N symmetric matrix.
SparseMatrix readCalculixMatrix(const std::filesystem::path& file, const EquationMap& map, const Mesh& mesh);

// Abaqus .mtx; `fixed` (3N) gets the DOFs that carry the 1e36 constraint penalty (their rows and
// columns are removed from the result).
SparseMatrix readAbaqusMtx(const std::filesystem::path& file, const Mesh& mesh, std::vector<bool>& fixed);

// ANSYS HBMAT: the .mapping file and the Harwell-Boeing matrix over its equations.
EquationMap readAnsysMapping(const std::filesystem::path& file, const Mesh& mesh);
SparseMatrix readHarwellBoeing(const std::filesystem::path& file, const EquationMap& map, const Mesh& mesh);

// DOFs of the mesh that no equation of `map` covers.
std::vector<bool> dofsNotIn(const EquationMap& map, const Mesh& mesh);

}  // namespace railflex::fe::io
