#include "core/fe/import/import_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <unordered_map>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/fe/import/ansys.h"
#include "core/fe/import/calculix.h"
#include "core/fe/import/matrix_files.h"
#include "core/fe/import/mesh_fixup.h"
#include "core/fe/import/nastran.h"
#include "core/fe/import/text_fields.h"
#include "core/fe/import/unv.h"

namespace railflex::fe::io {
namespace {

std::string lowerExtension(const std::filesystem::path& file) {
  auto ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Format from the first meaningful lines of the file.
std::string sniffFormat(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  for (int n = 0; n < 200 && std::getline(in, line); ++n) {
    const auto t = upperCase(trimmed(line));
    if (t.empty() || t.rfind("**", 0) == 0 || t[0] == '$' || t[0] == '!') continue;
    if (t == "-1") return "unv";
    if (t.rfind("*NODE", 0) == 0 || t.rfind("*HEADING", 0) == 0 || t.rfind("*ELEMENT", 0) == 0) return "calculix";
    if (t.rfind("NBLOCK", 0) == 0 || t.rfind("/PREP7", 0) == 0 || t.rfind("ET,", 0) == 0) return "ansys";
    if (t.rfind("BEGIN BULK", 0) == 0 || t.rfind("GRID", 0) == 0 || t.rfind("SOL ", 0) == 0 || t.rfind("CEND", 0) == 0)
      return "nastran";
  }
  return {};
}

std::filesystem::path besideWithExtension(const std::filesystem::path& file, const char* ext) {
  auto p = file;
  p.replace_extension(ext);
  return p;
}

void requireFile(const std::filesystem::path& file, const char* what) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "", fmt::format("{} not found", what));
}

SparseMatrix readMatrix(const std::filesystem::path& file, const std::string& format, const ImportRequest& r,
                        const Mesh& mesh, std::vector<bool>& fixed, std::vector<std::string>& files) {
  const auto ext = lowerExtension(file);
  if (ext == ".mtx") return readAbaqusMtx(file, mesh, fixed);
  if (ext == ".sti" || ext == ".mas" || (format == "calculix" && ext != ".hb" && ext != ".rsa")) {
    const auto dof = r.dof_map.empty() ? besideWithExtension(file, ".dof") : r.dof_map;
    requireFile(dof, "the CalculiX equation file (.dof) of the matrices");
    if (std::find(files.begin(), files.end(), dof.string()) == files.end()) files.push_back(dof.string());
    const auto map = readCalculixDofFile(dof, mesh);
    fixed = dofsNotIn(map, mesh);
    return readCalculixMatrix(file, map, mesh);
  }
  if (format == "ansys" || ext == ".hb" || ext == ".rsa" || ext == ".rua") {
    const auto mapping = r.dof_map.empty() ? besideWithExtension(file, ".mapping") : r.dof_map;
    requireFile(mapping, "the ANSYS equation mapping file (.mapping) of the Harwell-Boeing matrix");
    if (std::find(files.begin(), files.end(), mapping.string()) == files.end()) files.push_back(mapping.string());
    const auto map = readAnsysMapping(mapping, mesh);
    fixed = dofsNotIn(map, mesh);
    return readHarwellBoeing(file, map, mesh);
  }
  throw InputError(file.string(), "",
                   "cannot tell the matrix format: expected .sti/.mas (CalculiX), .mtx (Abaqus) or a "
                   "Harwell-Boeing file with an ANSYS mesh");
}

std::string skippedText(const std::map<int, int>& skipped, const char* kind) {
  std::string s;
  for (const auto& [type, count] : skipped) s += fmt::format("{}{} of {} {}", s.empty() ? "" : ", ", count, kind, type);
  return s;
}

}  // namespace

std::string detectMeshFormat(const std::filesystem::path& file, const std::string& format) {
  if (format != "auto") return format;
  const auto ext = lowerExtension(file);
  if (ext == ".inp") return "calculix";
  if (ext == ".bdf" || ext == ".nas" || ext == ".blk" || ext == ".dat" || ext == ".fem") return "nastran";
  if (ext == ".cdb") return "ansys";
  if (ext == ".unv" || ext == ".uff") return "unv";
  requireFile(file, "the mesh file");
  const auto sniffed = sniffFormat(file);
  if (sniffed.empty())
    throw InputError(file.string(), "",
                     "cannot tell the format from the extension or the content; expected .inp, .bdf, .cdb or "
                     ".unv, or give --format");
  return sniffed;
}

ImportedModel importModel(const ImportRequest& r) {
  const auto format = detectMeshFormat(r.mesh, r.format);
  ImportedModel m;
  m.files.push_back(r.mesh.string());
  if (format == "calculix" || format == "abaqus") {
    m.mesh = readCalculixInp(r.mesh);
  } else if (format == "nastran") {
    auto deck = readNastranBulk(r.mesh);
    m.mesh = std::move(deck.mesh);
    m.material = deck.material;
    if (deck.reoriented > 0)
      m.warnings.push_back(fmt::format("{} elements had their node order mirrored", deck.reoriented));
  } else if (format == "ansys") {
    auto cdb = readAnsysCdb(r.mesh);
    m.mesh = std::move(cdb.mesh);
    if (!cdb.skipped.empty()) m.warnings.push_back("skipped elements: " + skippedText(cdb.skipped, "type"));
    if (cdb.reoriented > 0)
      m.warnings.push_back(fmt::format("{} elements had their node order mirrored", cdb.reoriented));
  } else if (format == "unv") {
    auto u = readUnv(r.mesh);
    m.mesh = std::move(u.mesh);
    m.modes = std::move(u.modes);
    m.frequencies_hz = std::move(u.frequencies_hz);
    if (!u.skipped.empty()) m.warnings.push_back("skipped elements: " + skippedText(u.skipped, "FE descriptor"));
    if (u.skipped_result_sets > 0)
      m.warnings.push_back(fmt::format("{} result datasets (55/2414) skipped: not real normal-mode displacements",
                                       u.skipped_result_sets));
    if (u.reoriented > 0) m.warnings.push_back(fmt::format("{} elements had their node order mirrored", u.reoriented));
  } else {
    throw InputError(
        r.mesh.string(), "--format",
        fmt::format("unknown format \"{}\"; expected auto, calculix, abaqus, nastran, ansys or unv", format));
  }
  m.fixed.assign(m.mesh.dofCount(), false);
  std::vector<bool> fixed;
  if (!r.stiffness.empty()) {
    m.files.push_back(r.stiffness.string());
    m.K = readMatrix(r.stiffness, format, r, m.mesh, fixed, m.files);
    for (size_t i = 0; i < fixed.size(); ++i) m.fixed[i] = m.fixed[i] || fixed[i];
  }
  if (!r.mass.empty()) {
    m.files.push_back(r.mass.string());
    m.M = readMatrix(r.mass, format, r, m.mesh, fixed, m.files);
    for (size_t i = 0; i < fixed.size(); ++i) m.fixed[i] = m.fixed[i] || fixed[i];
  }
  if (m.hasStiffness() && !m.hasMass())
    m.warnings.push_back("no mass matrix given: RailFlex's own mass matrix of the mesh is used with the stiffness");
  if (m.hasMass() && !m.hasStiffness())
    m.warnings.push_back("no stiffness matrix given: RailFlex's own stiffness of the mesh is used with the mass");
  if (!r.shapes.empty()) {
    m.files.push_back(r.shapes.string());
    const auto ext = lowerExtension(r.shapes);
    if (ext == ".frd") {
      auto frd = readCalculixFrd(r.shapes, m.mesh);
      m.modes = std::move(frd.modes);
      m.frequencies_hz =
          Eigen::Map<Eigen::VectorXd>(frd.frequencies_hz.data(), static_cast<Eigen::Index>(frd.frequencies_hz.size()));
    } else if (ext == ".pch" || ext == ".punch") {
      auto pch = readNastranPunch(r.shapes, m.mesh);
      m.modes = std::move(pch.modes);
      m.frequencies_hz = std::move(pch.frequencies_hz);
      if (pch.missing_nodes > 0)
        m.warnings.push_back(fmt::format("{} mesh nodes have no eigenvector value (left zero)", pch.missing_nodes));
    } else if (ext == ".unv" || ext == ".uff") {
      const auto u = readUnv(r.shapes);
      // Map by node number onto the mesh (the files may list the nodes in different orders).
      std::unordered_map<long, int> index;
      for (int k = 0; k < m.mesh.nodeCount(); ++k) index[m.mesh.node_ids.empty() ? k + 1 : m.mesh.node_ids[k]] = k;
      m.modes = Eigen::MatrixXd::Zero(m.mesh.dofCount(), u.modes.cols());
      for (int k = 0; k < u.mesh.nodeCount(); ++k) {
        const auto it = index.find(u.mesh.node_ids[k]);
        if (it == index.end())
          throw InputError(r.shapes.string(), "", fmt::format("node {} is not in the mesh", u.mesh.node_ids[k]));
        m.modes.middleRows(3 * it->second, 3) = u.modes.middleRows(3 * k, 3);
      }
      m.frequencies_hz = u.frequencies_hz;
    } else {
      throw InputError(r.shapes.string(), "", "expected mode shapes in a .frd, .pch or .unv file");
    }
  }
  // Nodes on no solid element (a deck's shells, beams, masses) have no stiffness of RailFlex's own: without
  // the tool's matrices (which hold theirs) they are left out, and with them their rows of the modes.
  if (!m.hasStiffness() && !m.hasMass()) {
    const int before = m.mesh.nodeCount();
    const auto kept = dropUnusedNodes(m.mesh);
    if (static_cast<int>(kept.size()) < before) {
      m.warnings.push_back(
          fmt::format("{} of {} nodes are on no solid element (shell, beam or point nodes of the "
                      "file): left out",
                      before - static_cast<int>(kept.size()), before));
      std::vector<int> dofs;
      for (int k : kept)
        for (int d = 0; d < 3; ++d) dofs.push_back(3 * k + d);
      if (m.modes.size() > 0) m.modes = Eigen::MatrixXd(m.modes(dofs, Eigen::all));
      m.fixed.assign(m.mesh.dofCount(), false);
    }
  }
  convertToSi(m, r.units);
  return m;
}

SystemMatrices analysisMatrices(const ImportedModel& model, const IsotropicMaterial& material,
                                const AssemblyOptions& assembly) {
  if (model.hasStiffness() && model.hasMass()) return {model.K, model.M};
  auto own = assemble(model.mesh, material, assembly);
  if (model.hasStiffness()) own.K = model.K;
  if (model.hasMass()) own.M = model.M;
  return own;
}

ImportCheck checkImport(const ImportedModel& model, const SparseMatrix& K, const SparseMatrix& M) {
  ImportCheck c;
  c.nodes = model.mesh.nodeCount();
  c.elements = model.mesh.elementCount();
  c.dofs = model.mesh.dofCount();
  c.modes = model.modeCount();
  c.fixed_dofs = model.fixedCount();
  c.has_stiffness = model.hasStiffness();
  c.has_mass = model.hasMass();
  c.warnings = model.warnings;
  if (c.modes == 0) return c;
  const Eigen::MatrixXd MPhi = M * model.modes, KPhi = K * model.modes;
  const Eigen::MatrixXd G = model.modes.transpose() * MPhi;
  c.mass_normalization_error = (G - Eigen::MatrixXd::Identity(c.modes, c.modes)).cwiseAbs().maxCoeff();
  c.rayleigh_hz.resize(c.modes);
  for (int i = 0; i < c.modes; ++i) {
    const double lambda = model.modes.col(i).dot(KPhi.col(i)) / G(i, i);
    c.rayleigh_hz[i] = std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2 * std::numbers::pi);
  }
  if (c.mass_normalization_error > 1e-3)
    c.warnings.push_back(
        fmt::format("the imported modes are not mass-normalized with this mass matrix: "
                    "max |Phi^T M Phi - I| = {:.3g}",
                    c.mass_normalization_error));
  if (model.frequencies_hz.size() == c.modes)
    for (int i = 0; i < c.modes; ++i) {
      const double f = model.frequencies_hz[i], fr = c.rayleigh_hz[i];
      if (std::abs(f) > 1.0 && std::abs(fr - f) > 0.01 * std::abs(f)) {
        c.warnings.push_back(
            fmt::format("mode {}: the file states {:.4g} Hz, its Rayleigh quotient gives {:.4g} Hz", i + 1, f, fr));
        break;
      }
    }
  return c;
}

}  // namespace railflex::fe::io
