#pragma once
// Craig-Bampton reduction (DESIGN.md section 6): every interface node set is tied by a rigid multipoint
// constraint to a 6-DOF interface point at its centroid (u_k = u_p + theta_p x (x_k - x_p)); static modes
// for every interface DOF (unit displacement / rotation, interior relaxed), fixed-interface eigenmodes by
// count or up to a frequency; the combined set is orthogonalized through the generalized eigenproblem of
// its reduced K and M, the six rigid-body modes are dropped (so the remaining modes are M-orthogonal to
// rigid motion of the body frame), H^T M H = I; modal damping per mode; nodal stress modes.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/mesh.h"

namespace railflex::fe {

struct CraigBamptonOptions {
  std::vector<std::string> interface_sets;  // node sets, one 6-DOF interface point each
  int fixed_interface_modes = 20;           // when fmax <= 0
  double fmax = 0.0;                        // > 0: every fixed-interface mode up to this frequency [Hz]
  double damping_ratio = 0.01;              // modal damping of every retained mode (fraction of critical)
  bool compute_stress = true;
  bool compare_full_model = false;  // also solve the full model (same rigid interface ties, free) ...
  double compare_band_hz = 0.0;     // ... up to this frequency (0: the highest retained one) [Hz]
};

struct CraigBamptonResult {
  Eigen::MatrixXd H;                              // 3N x modes, H^T M H = I
  Eigen::VectorXd frequencies_hz;                 // of the orthogonalized set
  Eigen::VectorXd damping_ratio;                  // per mode
  Eigen::VectorXd fixed_interface_hz;             // of the fixed-interface modes used
  Eigen::VectorXd full_model_hz;                  // full model in the band (if asked), rigid modes excluded
  std::vector<Eigen::Vector3d> interface_points;  // centroids of the interface sets [m]
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6>> stress_modes;  // per mode, nodal stress [Pa per unit w]
  double orthonormality_error = 0;                                     // max |H^T M H - I|
  double rigid_coupling = 0;  // max |H^T M R| over the 6 unit rigid motions (relative)
};

CraigBamptonResult craigBampton(const Mesh& mesh, const IsotropicMaterial& material, const AssemblyOptions& assembly,
                                const CraigBamptonOptions& options);

// The same with given (e.g. imported) full stiffness and mass matrices over the mesh's DOFs; `material`
// and `formulation` serve only the stress modes.
CraigBamptonResult craigBampton(const Mesh& mesh, const SystemMatrices& system, const IsotropicMaterial& material,
                                HexFormulation formulation, const CraigBamptonOptions& options);

// The six rigid-body motions (translations x, y, z; rotations about x, y, z through the origin), 3N x 6.
Eigen::MatrixXd rigidBodyModes(const Mesh& mesh);

}  // namespace railflex::fe
