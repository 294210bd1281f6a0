#pragma once
// Element matrices of the 3D solid elements: 8-node hexahedron with incompatible modes (Wilson-Taylor,
// default, free of shear locking in bending), plain 8-node hexahedron (2x2x2 Gauss), 6-node wedge
// (3-point triangle x 2-point Gauss). Consistent or lumped (row-sum) mass. Nodal stresses extrapolated from
// the Gauss points.
#include <Eigen/Core>

#include "core/fe/material.h"
#include "core/fe/mesh.h"

namespace railflex::fe {

enum class HexFormulation { Incompatible, Standard };  // hex8i (CalculiX C3D8I) or hex8 (C3D8)
enum class MassType { Consistent, Lumped };
// What the consistent mass of hex8i holds. Condensed (default): the kinetic energy of the nodal field and
// of the incompatible modes, whose amplitudes follow the nodal DOFs by the static condensation relation
// (as CalculiX's C3D8I gives its internal DOFs mass). Omitted: the trilinear field only (a plain hex8
// mass; RailFlex's hex8i mass before December 2026). Lumped mass is the row sum of the trilinear mass.
enum class IncompatibleModeMass { Condensed, Omitted };

struct ElementOptions {
  HexFormulation formulation = HexFormulation::Incompatible;
  MassType mass = MassType::Consistent;
  IncompatibleModeMass incompatible_mass = IncompatibleModeMass::Condensed;
};

// Node coordinates of one element (rows = element nodes).
using ElementCoords = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 8, 3>;
// Square element matrix (3 DOFs per node, node-major: u0x u0y u0z u1x ...).
using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 24, 24>;
// Element DOF vector.
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 24, 1>;
// Stress at the element nodes (rows = nodes, Voigt columns xx yy zz xy yz zx).
using ElementStress = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 8, 6>;

// Shape functions N (1 x nodes) and their derivatives by the natural coordinates (3 x nodes).
using ShapeValues = Eigen::Matrix<double, 1, Eigen::Dynamic, 1, 1, 8>;
using ShapeDerivatives = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 8>;

ElementCoords elementCoords(const Mesh& mesh, const Element& element);

// The element's shape functions at natural coordinates xi: hex8 N_a = 1/8 (1 + xi xi_a)(1 + eta eta_a)
// (1 + zeta zeta_a) on [-1, 1]^3; wedge6 area coordinates (1 - r - s, r, s) times (1 -+ t) / 2.
void shapeFunctions(ElementType type, const Eigen::Vector3d& xi, ShapeValues& N, ShapeDerivatives& dN);

void elementStiffness(ElementType type, const ElementCoords& X, const IsotropicMaterial& material,
                      HexFormulation formulation, ElementMatrix& K);
// Mass of the compatible (trilinear / wedge) field only, consistent or row-sum lumped.
void elementMass(ElementType type, const ElementCoords& X, double rho, MassType mass_type, ElementMatrix& M);
// Stiffness and mass as the assembly uses them (for hex8i the mass includes the incompatible modes
// unless options say otherwise).
void elementMatrices(ElementType type, const ElementCoords& X, const IsotropicMaterial& material,
                     const ElementOptions& options, ElementMatrix& K, ElementMatrix& M);

// The uncondensed hex8i: nodal DOFs u (24, node-major) and the 9 incompatible-mode amplitudes a
// (mode-major: a_{i,d} = 3 i + d for the bubble 1 - xi_i^2 in direction d), all blocks integrated with
// 2x2x2 Gauss as CalculiX does. For checks against codes that keep the modes as DOFs (CalculiX C3D8I).
struct Hex8iBlocks {
  Eigen::Matrix<double, 24, 24> Kuu, Muu;
  Eigen::Matrix<double, 24, 9> Kua, Mua;
  Eigen::Matrix<double, 9, 9> Kaa, Maa;
};
Hex8iBlocks hex8iBlocks(const ElementCoords& X, const IsotropicMaterial& material);

// Smallest Jacobian determinant over the integration points (<= 0: inverted or degenerate element).
double minJacobian(ElementType type, const ElementCoords& X);
// Stress at the element nodes for element displacements u (Gauss-point stresses extrapolated).
void elementNodalStress(ElementType type, const ElementCoords& X, const IsotropicMaterial& material,
                        HexFormulation formulation, const ElementVector& u, ElementStress& stress);

}  // namespace railflex::fe
