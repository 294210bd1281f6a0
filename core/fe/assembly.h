#pragma once
// Global stiffness and mass assembly (3 DOFs per node, DOF 3k+d = node k, direction d), built once
// from triplets; element loops run in parallel (TBB) when available.
#include <vector>

#include <Eigen/SparseCore>

#include "core/fe/element.h"
#include "core/fe/material.h"
#include "core/fe/mesh.h"

namespace railflex::fe {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// Element formulation, mass type and hex8i mass content (see element.h).
using AssemblyOptions = ElementOptions;

struct SystemMatrices {
  SparseMatrix K;  // full symmetric stiffness (both triangles)
  SparseMatrix M;  // full symmetric mass
};

SystemMatrices assemble(const Mesh& mesh, const IsotropicMaterial& material, const AssemblyOptions& options);

// Lumped (row-sum) nodal masses [kg], one per node.
Eigen::VectorXd lumpedNodalMasses(const Mesh& mesh, double rho);

// Nodal stresses (rows = nodes, Voigt xx yy zz xy yz zx) for the displacement field u (3 per node),
// averaged over the elements that share each node.
Eigen::Matrix<double, Eigen::Dynamic, 6> nodalStress(const Mesh& mesh, const IsotropicMaterial& material,
                                                     HexFormulation formulation, const Eigen::VectorXd& u);

// Von Mises equivalent stress of one Voigt stress row.
double vonMises(const Eigen::Matrix<double, 1, 6>& s);

}  // namespace railflex::fe
