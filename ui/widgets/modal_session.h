#pragma once
// What the modal import wizard works on: the files and material the user chose, the imported model, the
// matrices to analyse (imported ones, RailFlex's own where a matrix is missing), the import checks and
// the statistics shown on the statistics page, RailFlex's own eigen-solution. No Qt.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/import/import_model.h"
#include "core/fe/material.h"

namespace railflex::widgets {

struct ModalImportInputs {
  fe::io::ImportRequest request;
  fe::IsotropicMaterial material{2.1e11, 0.3, 7850};  // used when the files state none
  fe::AssemblyOptions assembly;
};

struct ModalStatistics {
  int nodes = 0, elements = 0, hex8 = 0, wedge6 = 0, dofs = 0, fixed_dofs = 0, imported_modes = 0;
  std::map<std::string, int> node_sets;  // name -> node count
  bool stiffness_imported = false, mass_imported = false;
  double mass = 0;                                           // of the analysed mass matrix [kg]
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  // [m]
  double mass_normalization_error = -1;                      // of the imported modes (-1: none)
  std::string material_source;                               // "file" or "wizard"
  std::vector<std::string> warnings;
};

struct ModalSession {
  ModalImportInputs inputs;
  std::shared_ptr<const fe::io::ImportedModel> model;
  std::shared_ptr<const fe::SystemMatrices> system;
  fe::IsotropicMaterial material;  // the one used (the file's, else the inputs')
  fe::io::ImportCheck check;
  ModalStatistics statistics;
  std::shared_ptr<const fe::EigenResult> eigen;  // RailFlex's recomputed modes (null until computed)
  std::string clamp;                             // node set clamped in `eigen` ("" free)
  int revision = 0;                              // counts imports, so that pages know when to refresh
};

// Told of each step of the import as it begins, with the percentage of the whole done; may throw to stop
// the import between steps (the wizard's cancel).
using ImportStepCallback = std::function<void(int percent, const std::string& step)>;

// Imports the files and checks them; throws InputError (file, line) or NumericalError.
ModalSession importSession(const ModalImportInputs& inputs, const ImportStepCallback& step = {});

// Total mass and centre of mass of a mass matrix over the mesh DOFs, from rigid translations:
// m = t_d^T M t_d, m c_d = t_d^T M x_d (t_d: unit translation along d, x_d: coordinate d at those DOFs).
void massProperties(const fe::SparseMatrix& M, const fe::Mesh& mesh, double& mass, Eigen::Vector3d& centre);

// RailFlex's eigen-solution of the session's matrices, free or with node set `clamp` held fixed (plus
// the DOFs the imported matrices leave out). Throws InputError for an unknown node set.
fe::EigenResult solveSession(const ModalSession& session, const std::string& clamp, int modes);

}  // namespace railflex::widgets
