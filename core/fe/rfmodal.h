#pragma once
// The reduced elastic body file `.rfmodal` (HDF5, DESIGN.md section 5): mesh, node sets, section
// structure (section index, predecessor p(k), profile nodes), lumped masses, modes H (mass-normalized),
// frequencies, modal damping, nodal stress modes, interface points, invariants for the multibody engine
// and provenance with the hash of the inputs, so that unchanged inputs reuse the file. Layout in docs/rfmodal.md.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/craig_bampton.h"
#include "core/fe/mesh.h"

namespace railflex::fe {

struct ModalBody {
  Mesh mesh;
  Eigen::VectorXd lumped_mass;  // per node [kg]
  Eigen::MatrixXd H;            // 3N x modes
  Eigen::VectorXd frequencies_hz;
  Eigen::VectorXd damping_ratio;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6>> stress_modes;  // per mode, N x 6 [Pa per unit w]
  std::vector<std::string> interface_sets;
  std::vector<Eigen::Vector3d> interface_points;
  // Static correction of the set (CraigBamptonOptions::static_correction): its load set ("none",
  // "tread"; "custom" when only given loads) and the correction vectors it added (mixed into H by the
  // orthogonalization: they are part of the modes, not separate columns). Files without it: "none", 0.
  std::string static_correction = "none";
  int correction_vectors = 0;
  // Invariants (lumped masses): total mass, centre of mass, inertia about the centre of mass (body frame),
  // and for revolved meshes X_p = sum_k m_k H_k^T dA H_p(k) (Euler approach, DESIGN.md section 6).
  double mass = 0;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::MatrixXd X_p;
  std::string input_hash;  // hash of everything the reduction depended on
  std::string provenance;  // JSON text: source files, options, program version
};

// Fills mass, centre_of_mass, inertia and X_p from mesh, lumped_mass and H.
void computeInvariants(ModalBody& body);

// Writes atomically (temporary file, then rename); throws SystemError on failure.
void writeRfmodal(const std::filesystem::path& file, const ModalBody& body);
// Throws InputError naming the file and the missing/invalid dataset.
ModalBody readRfmodal(const std::filesystem::path& file);
// The input hash stored in a file, or "" if the file is missing or not an .rfmodal file.
std::string rfmodalInputHash(const std::filesystem::path& file);

// 64-bit FNV-1a of a canonical text of the inputs, as 16 hex digits.
std::string hashText(const std::string& canonical);
// Hash of a file's bytes (for source meshes); "" if unreadable.
std::string hashFile(const std::filesystem::path& file);

}  // namespace railflex::fe
