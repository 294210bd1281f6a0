#include "ui/widgets/modal_session.h"

#include <algorithm>

#include "core/base/error.h"

namespace railflex::widgets {

ModalSession importSession(const ModalImportInputs& inputs, const ImportStepCallback& step) {
  const auto tell = [&step](int percent, const char* what) {
    if (step) step(percent, what);
  };
  ModalSession s;
  s.inputs = inputs;
  // Rough shares of the whole for a mesh without matrices (assembly and checks dominate).
  tell(0, "reading the files");
  auto model = std::make_shared<fe::io::ImportedModel>(fe::io::importModel(inputs.request));
  s.material = model->material ? *model->material : inputs.material;
  tell(30,
       model->hasStiffness() && model->hasMass() ? "taking the imported matrices" : "assembling RailFlex's matrices");
  s.system = std::make_shared<fe::SystemMatrices>(fe::io::analysisMatrices(*model, s.material, inputs.assembly));
  tell(60, "checking the import (mass normalization, Rayleigh quotients)");
  s.check = fe::io::checkImport(*model, s.system->K, s.system->M);
  tell(90, "statistics and mass properties");

  auto& st = s.statistics;
  const auto& mesh = model->mesh;
  st.nodes = mesh.nodeCount();
  st.elements = mesh.elementCount();
  st.hex8 = mesh.countOf(fe::ElementType::Hex8);
  st.wedge6 = mesh.countOf(fe::ElementType::Wedge6);
  st.dofs = mesh.dofCount();
  st.fixed_dofs = model->fixedCount();
  st.imported_modes = model->modeCount();
  for (const auto& [name, nodes] : mesh.node_sets) st.node_sets[name] = static_cast<int>(nodes.size());
  st.stiffness_imported = model->hasStiffness();
  st.mass_imported = model->hasMass();
  st.mass_normalization_error = s.check.mass_normalization_error;
  st.material_source = model->material ? "file" : "wizard";
  st.warnings = s.check.warnings;
  for (const auto& w : model->warnings)
    if (std::find(st.warnings.begin(), st.warnings.end(), w) == st.warnings.end()) st.warnings.push_back(w);
  massProperties(s.system->M, mesh, st.mass, st.centre_of_mass);
  s.model = std::move(model);
  tell(100, "done");
  return s;
}

void massProperties(const fe::SparseMatrix& M, const fe::Mesh& mesh, double& mass, Eigen::Vector3d& centre) {
  const int n = mesh.nodeCount();
  mass = 0;
  centre.setZero();
  if (M.rows() != 3 * n) return;
  double total = 0;
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd t = Eigen::VectorXd::Zero(3 * n), x = Eigen::VectorXd::Zero(3 * n);
    for (int k = 0; k < n; ++k) {
      t[3 * k + d] = 1;
      x[3 * k + d] = mesh.nodes[k][d];
    }
    const Eigen::VectorXd Mt = M * t;
    const double m = t.dot(Mt);
    total += m / 3;
    centre[d] = m > 0 ? x.dot(Mt) / m : 0.0;
  }
  mass = total;
}

fe::EigenResult solveSession(const ModalSession& session, const std::string& clamp, int modes) {
  const auto& model = *session.model;
  std::vector<bool> fixed = model.fixed;
  fixed.resize(model.mesh.dofCount(), false);
  if (!clamp.empty()) {
    const auto* set = fe::findNodeSet(model.mesh, clamp);
    if (!set) throw InputError(session.inputs.request.mesh.string(), "clamp", "no node set \"" + clamp + "\"");
    for (int k : *set)
      for (int d = 0; d < 3; ++d) fixed[3 * k + d] = true;
  }
  fe::EigenOptions options;
  options.modes = std::max(modes, 1);
  return fe::solveEigenConstrained(*session.system, fixed, options);
}

}  // namespace railflex::widgets
