// railflex modal MESH: eigenfrequencies of a solid mesh (free, or with a node set clamped), from
// RailFlex's own matrices or from the stiffness/mass matrices of an FE tool, with the checks of
// imported mode shapes (core/fe/import).
#include <algorithm>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/command.h"
#include "core/base/error.h"
#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/import/import_model.h"
#include "core/fe/model_input.h"

namespace railflex::cli {
namespace {

struct ModalOptions {
  std::string mesh;
  std::string format = "auto";
  std::string units = "m-kg-s";  // of the FE files (fe::io::UnitSystem)
  double E = 2.1e11, nu = 0.3, rho = 7850;
  bool material_given = false;
  std::string element = "hex8i";
  std::string mass = "consistent";
  int modes = 0;
  double fmax = 0;
  std::string clamp;
  std::string stiffness_matrix, mass_matrix, dof_map, shapes;
  bool json = false;
};

std::vector<double> toVector(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

bool isWheelset(const ModalOptions& o) {
  const auto ext = std::filesystem::path(o.mesh).extension();
  return o.format == "wheelset" || (o.format == "auto" && ext == ".json");
}

int runModal(const ModalOptions& o) {
  if (o.modes > 0 && o.fmax > 0) throw InputError("", "--modes/--fmax", "give either --modes or --fmax, not both");
  fe::io::ImportedModel model;
  if (isWheelset(o)) {
    if (!o.stiffness_matrix.empty() || !o.mass_matrix.empty() || !o.shapes.empty())
      throw InputError(o.mesh, "--stiffness-matrix/--mass-matrix/--shapes", "matrices and shapes need an FE mesh file");
    if (o.units != "m-kg-s")
      throw InputError(o.mesh, "--units", "a wheelset file is in SI (m-kg-s); --units applies to FE files");
    model.mesh = fe::loadMesh(o.mesh, o.format);
  } else {
    fe::io::ImportRequest req;
    req.mesh = o.mesh;
    req.format = o.format;
    req.units = fe::io::parseUnitSystem(o.units, o.mesh, "--units");
    req.stiffness = o.stiffness_matrix;
    req.mass = o.mass_matrix;
    req.dof_map = o.dof_map;
    req.shapes = o.shapes;
    model = fe::io::importModel(req);
  }
  const auto& mesh = model.mesh;
  fe::IsotropicMaterial mat{o.E, o.nu, o.rho};
  std::vector<std::string> notes;
  if (!o.material_given && model.material) {
    mat = *model.material;
    notes.push_back(
        fmt::format("material from the file: E = {:.4g} Pa, nu = {:.3g}, rho = {:.5g} kg/m^3", mat.E, mat.nu, mat.rho));
  }
  fe::AssemblyOptions ao;
  ao.formulation = o.element == "hex8" ? fe::HexFormulation::Standard : fe::HexFormulation::Incompatible;
  ao.mass = o.mass == "lumped" ? fe::MassType::Lumped : fe::MassType::Consistent;
  const auto sys = fe::io::analysisMatrices(model, mat, ao);
  std::vector<bool> fixed = model.fixed;
  fixed.resize(mesh.dofCount(), false);
  if (!o.clamp.empty()) {
    const auto* set = fe::findNodeSet(mesh, o.clamp);
    if (!set) {
      std::string known;
      for (const auto& [n, v] : mesh.node_sets) known += (known.empty() ? "" : ", ") + n;
      throw InputError(o.mesh, "--clamp",
                       fmt::format("no node set \"{}\"; the mesh has: {}", o.clamp, known.empty() ? "none" : known));
    }
    for (int k : *set)
      for (int d = 0; d < 3; ++d) fixed[3 * k + d] = true;
  }
  fe::EigenOptions eo;
  eo.modes = o.modes > 0 ? o.modes : (o.fmax > 0 ? 20 : 12);
  eo.fmax = o.fmax;
  const auto r = fe::solveEigenConstrained(sys, fixed, eo);
  const auto check = fe::io::checkImport(model, sys.K, sys.M);
  for (const auto& w : check.warnings) std::cerr << "warning: " << w << '\n';
  for (const auto& n : notes) std::cerr << "note: " << n << '\n';
  if (o.json) {
    nlohmann::json j;
    j["frequencies"] = toVector(r.frequencies_hz);
    j["rigid_modes"] = r.rigid_modes;
    j["nodes"] = mesh.nodeCount();
    j["elements"] = mesh.elementCount();
    j["dofs"] = mesh.dofCount();
    j["fixed_dofs"] = static_cast<int>(std::count(fixed.begin(), fixed.end(), true));
    j["units"] = o.units;
    j["stiffness"] = model.hasStiffness() ? "imported" : "railflex";
    j["mass"] = model.hasMass() ? "imported" : "railflex";
    j["warnings"] = check.warnings;
    if (check.modes > 0) {
      nlohmann::json m;
      m["count"] = check.modes;
      m["frequencies"] = toVector(model.frequencies_hz);
      m["rayleigh_frequencies"] = toVector(check.rayleigh_hz);
      m["mass_normalization_error"] = check.mass_normalization_error;
      j["imported_modes"] = m;
    }
    std::cout << j.dump(2) << '\n';
    return kOk;
  }
  std::cout << fmt::format(
      "{}: {} nodes, {} elements ({} hex8, {} wedge6), {} DOFs, stiffness {}, mass {}{}\n", o.mesh, mesh.nodeCount(),
      mesh.elementCount(), mesh.countOf(fe::ElementType::Hex8), mesh.countOf(fe::ElementType::Wedge6), mesh.dofCount(),
      model.hasStiffness() ? "imported" : o.element, model.hasMass() ? "imported" : o.mass,
      o.clamp.empty() ? (model.fixedCount() > 0 ? ", DOFs fixed by the imported matrices" : ", free")
                      : ", clamped at " + o.clamp);
  std::cout << fmt::format("rigid-body modes: {}\n mode   frequency [Hz]{}\n", r.rigid_modes,
                           check.modes > 0 ? "   imported [Hz]   Rayleigh [Hz]" : "");
  const int rows = std::max<int>(static_cast<int>(r.frequencies_hz.size()), check.modes);
  for (int i = 0; i < rows; ++i) {
    std::string line = fmt::format("{:5d} {:>16}", i + 1,
                                   i < r.frequencies_hz.size() ? fmt::format("{:.4f}", r.frequencies_hz[i]) : "-");
    if (i < check.modes)
      line += fmt::format(" {:16.4f} {:15.4f}", i < model.frequencies_hz.size() ? model.frequencies_hz[i] : 0.0,
                          check.rayleigh_hz[i]);
    std::cout << line << '\n';
  }
  if (check.modes > 0)
    std::cout << fmt::format("imported modes: {}, max |Phi^T M Phi - I| = {:.3g}\n", check.modes,
                             check.mass_normalization_error);
  return kOk;
}

const RegisterCommand registration{
    "modal",
    "Eigenfrequencies of a solid FE mesh (.inp, .bdf, .cdb, .unv) or wheelset (.json): free or with a node set "
    "clamped; optionally with the stiffness/mass matrices and mode shapes of an FE tool",
    [](CLI::App& app) {
      auto o = std::make_shared<ModalOptions>();
      const auto material = [o](const std::string&) { o->material_given = true; };
      app.add_option("MESH", o->mesh, "Mesh file (.inp, .bdf/.nas, .cdb, .unv) or wheelset file (.json)")->required();
      app.add_option("--format", o->format, "auto|calculix|abaqus|nastran|ansys|unv|wheelset")
          ->check(CLI::IsMember({"auto", "calculix", "abaqus", "nastran", "ansys", "unv", "wheelset"}));
      app.add_option("--units", o->units,
                     fmt::format("unit system the FE files are written in ({}; default m-kg-s), converted to SI; "
                                 "--E and --rho stay in SI",
                                 fmt::join(fe::io::unitSystemNames(), ", ")));
      app.add_option("--E", o->E, "Young's modulus [Pa] (default: the file's MAT1, else steel)")
          ->check(CLI::PositiveNumber)
          ->each(material);
      app.add_option("--nu", o->nu, "Poisson's ratio [-]")->check(CLI::Range(0.0, 0.49))->each(material);
      app.add_option("--rho", o->rho, "density [kg/m^3]")->check(CLI::PositiveNumber)->each(material);
      app.add_option("--element", o->element, "hex8i (incompatible modes) or hex8")
          ->check(CLI::IsMember({"hex8i", "hex8"}));
      app.add_option("--mass", o->mass, "consistent or lumped")->check(CLI::IsMember({"consistent", "lumped"}));
      app.add_option("--modes", o->modes, "number of modes (incl. rigid-body modes)")->check(CLI::PositiveNumber);
      app.add_option("--fmax", o->fmax, "all modes up to this frequency [Hz]")->check(CLI::PositiveNumber);
      app.add_option("--clamp", o->clamp, "node set held fixed");
      app.add_option("--stiffness-matrix", o->stiffness_matrix,
                     "stiffness of the FE tool: CalculiX .sti, Abaqus .mtx, ANSYS Harwell-Boeing");
      app.add_option("--mass-matrix", o->mass_matrix, "mass of the FE tool: CalculiX .mas, Abaqus .mtx, ANSYS HB");
      app.add_option("--dof-map", o->dof_map,
                     "equation map of the matrices: CalculiX .dof, ANSYS .mapping (default: beside the matrix)");
      app.add_option("--shapes", o->shapes, "mode shapes of the FE tool to check: CalculiX .frd, NASTRAN .pch, .unv");
      app.add_flag("--json", o->json,
                   "print JSON {frequencies, rigid_modes, nodes, elements, dofs, ..., imported_modes}");
      return [o] { return runModal(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
