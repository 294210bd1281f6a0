#pragma once
// Craig-Bampton reduction (DESIGN.md section 6): every interface node set is tied by a rigid multipoint
// constraint to a 6-DOF interface point at its centroid (u_k = u_p + theta_p x (x_k - x_p)); static modes
// for every interface DOF (unit displacement / rotation, interior relaxed), fixed-interface eigenmodes by
// count or up to a frequency; the combined set is orthogonalized through the generalized eigenproblem of
// its reduced K and M, the six rigid-body modes are dropped (so the remaining modes are M-orthogonal to
// rigid motion of the body frame), H^T M H = I; modal damping per mode; nodal stress modes.
// Optionally a static correction (residual attachment modes, docs/fe.md "Static correction"): the
// fixed-interface static response to given unit loads, M-orthogonalized against the set, joins it before
// the orthogonalization, so that loads between the interfaces (wheel-rail forces on the treads) reach the
// interfaces and stresses as in the full model.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/mesh.h"

namespace railflex::fe {

// Static correction of the set for the wheel-rail loads of a revolved wheelset mesh.
enum class StaticCorrection {
  None,   // constraint and fixed-interface modes only
  Tread,  // per running surface the rim-pose loads (axial, radial, roll, tangential) as the circumferential
          // harmonics n = 0 and n = 1 that carry a resultant (docs/fe.md "Static correction")
};
const char* toString(StaticCorrection correction);
// "none" | "tread"; throws InputError naming `field` otherwise.
StaticCorrection parseStaticCorrection(const std::string& text, const std::string& field = "static_correction");

// The rim loads of a revolved wheelset mesh (Mesh::revolved), in the section plane of every section j at
// angle a_j = j d_alpha: on the running surface's profile nodes, the loads conjugate to the profile pose
// the wheel-rail contact fits (core/wheelrail/elastic_rim.h) per unit generalized force, weighted round the
// rim by the harmonic cos(n a_j) or sin(n a_j) (n = 0: 1). Only n = 0 and 1 carry a resultant to the axle.
enum class RimLoadDirection {
  Axial,       // along the axle (+y)
  Radial,      // outwards from the axle
  Roll,        // moment about the tangential axis through the profile nodes' centroid
  Tangential,  // along the rim, d e_r / d alpha
};
struct RimHarmonicLoad {
  int surface = 0;  // running surface (Mesh::revolved.profile_sizes order: left wheel, then right)
  RimLoadDirection direction = RimLoadDirection::Radial;
  int harmonic = 0;   // n, 0 <= n <= sections / 2
  bool sine = false;  // sin(n a_j) instead of cos(n a_j)
};
// 3N x loads. Throws InputError when the mesh is not a revolved mesh with running surfaces.
Eigen::MatrixXd rimHarmonicLoads(const Mesh& mesh, const std::vector<RimHarmonicLoad>& loads);
// The load set of a static correction (empty for None), one column per load vector.
std::vector<RimHarmonicLoad> staticCorrectionSet(const Mesh& mesh, StaticCorrection correction);

struct CraigBamptonOptions {
  std::vector<std::string> interface_sets;  // node sets, one 6-DOF interface point each
  int fixed_interface_modes = 20;           // when fmax <= 0
  double fmax = 0.0;                        // > 0: every fixed-interface mode up to this frequency [Hz]
  double damping_ratio = 0.01;              // modal damping of every retained mode (fraction of critical)
  bool compute_stress = true;
  bool compare_full_model = false;  // also solve the full model (same rigid interface ties, free) ...
  double compare_band_hz = 0.0;     // ... up to this frequency (0: the highest retained one) [Hz]
  StaticCorrection static_correction = StaticCorrection::None;
  // Further unit loads (3N x c, over the mesh's DOFs) whose fixed-interface static responses join the set
  // like the static correction's (e.g. other attachment points; empty: none).
  Eigen::MatrixXd correction_loads;
  // A correction vector whose M-norm is below this fraction of its own after the projection on the rest
  // of the set adds nothing and is dropped.
  double correction_tolerance = 1e-6;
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
  double rigid_coupling = 0;   // max |H^T M R| over the 6 unit rigid motions (relative)
  int correction_loads = 0;    // load vectors of the static correction (incl. correction_loads)
  int correction_vectors = 0;  // of them kept (non-negligible residual), each one more mode of H
  // Wall time of the steps [s]: fixed-interface eigen-solution (incl. the factorization of K_ii), the
  // static solutions with that factorization (constraint modes and correction), the correction's
  // loads and M-orthogonalization, the stress modes.
  struct Timing {
    double eigen = 0, static_solutions = 0, correction = 0, stress = 0;
  } seconds;
};

CraigBamptonResult craigBampton(const Mesh& mesh, const IsotropicMaterial& material, const AssemblyOptions& assembly,
                                const CraigBamptonOptions& options);

// The same with given (e.g. imported) full stiffness and mass matrices over the mesh's DOFs; `material`
// and `formulation` serve only the stress modes.
CraigBamptonResult craigBampton(const Mesh& mesh, const SystemMatrices& system, const IsotropicMaterial& material,
                                HexFormulation formulation, const CraigBamptonOptions& options);

// The rigid multipoint ties of the interface sets: u = T q, q = [3 DOFs of every node of no interface set,
// in node order; 6 per interface point (translation, rotation)], the points at the sets' centroids. The
// full model with the same ties (K_r = T^T K T) is what the reduction approximates. Throws InputError for
// a missing or empty set or a node in two sets.
struct InterfaceTies {
  SparseMatrix T;                       // 3N x (3 n_interior + 6 n_interface)
  std::vector<Eigen::Vector3d> points;  // centroids of the interface sets [m]
};
InterfaceTies interfaceTies(const Mesh& mesh, const std::vector<std::string>& interface_sets);

// The six rigid-body motions (translations x, y, z; rotations about x, y, z through the origin), 3N x 6.
Eigen::MatrixXd rigidBodyModes(const Mesh& mesh);

}  // namespace railflex::fe
