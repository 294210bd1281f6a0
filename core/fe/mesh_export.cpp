#include "core/fe/mesh_export.h"

#include <fmt/format.h>

#include "core/base/json_file.h"

namespace railflex::fe {
namespace {

void appendIds(std::string& out, const std::vector<int>& ids) {
  for (size_t i = 0; i < ids.size(); ++i)
    out += fmt::format("{}{}", ids[i] + 1, (i % 16 == 15 || i + 1 == ids.size()) ? ",\n" : ", ");
}

}  // namespace

std::string inpText(const Mesh& mesh, const InpOptions& options) {
  std::string out = "** RailFlex mesh export\n*NODE, NSET=NALL\n";
  for (int k = 0; k < mesh.nodeCount(); ++k) {
    const auto& p = mesh.nodes[k];
    // At most 20 characters per number: CalculiX truncates longer fields.
    out += fmt::format("{}, {:.13g}, {:.13g}, {:.13g}\n", k + 1, p.x(), p.y(), p.z());
  }
  const char* hex = options.formulation == HexFormulation::Incompatible ? "C3D8I" : "C3D8";
  for (auto type : {ElementType::Hex8, ElementType::Wedge6}) {
    if (mesh.countOf(type) == 0) continue;
    out += fmt::format("*ELEMENT, TYPE={}, ELSET=EALL\n", type == ElementType::Hex8 ? hex : "C3D6");
    for (int e = 0; e < mesh.elementCount(); ++e) {
      const auto& el = mesh.elements[e];
      if (el.type != type) continue;
      out += fmt::format("{}", e + 1);
      for (int a = 0; a < nodeCount(type); ++a) out += fmt::format(", {}", el.nodes[a] + 1);
      out += '\n';
    }
  }
  for (const auto& [name, set] : mesh.node_sets) {
    if (set.empty()) continue;
    out += fmt::format("*NSET, NSET={}\n", name);
    appendIds(out, set);
  }
  if (options.with_material || options.frequency_modes > 0) {
    const auto& m = options.material;
    out += fmt::format("*MATERIAL, NAME=STEEL\n*ELASTIC\n{:.15g}, {:.15g}\n*DENSITY\n{:.15g}\n", m.E, m.nu, m.rho);
    out += "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n";
  }
  if (!options.clamp_set.empty()) out += fmt::format("*BOUNDARY\n{}, 1, 3\n", options.clamp_set);
  if (options.frequency_modes > 0) {
    out += fmt::format("*STEP\n*FREQUENCY\n{}\n*NODE FILE\nU\n*END STEP\n", options.frequency_modes);
  }
  return out;
}

void writeInp(const std::filesystem::path& file, const Mesh& mesh, const InpOptions& options) {
  railflex::writeTextFileAtomic(file, inpText(mesh, options));
}

int vtkCellType(ElementType type) {
  return type == ElementType::Hex8 ? 12 : 13;
}

const std::array<int, 8>& vtkNodeOrder(ElementType type) {
  static constexpr std::array<int, 8> kHex = {0, 1, 2, 3, 4, 5, 6, 7}, kWedge = {0, 2, 1, 3, 5, 4, -1, -1};
  return type == ElementType::Hex8 ? kHex : kWedge;
}

void writeVtu(const std::filesystem::path& file, const Mesh& mesh) {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += fmt::format("<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", mesh.nodeCount(),
                     mesh.elementCount());
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : mesh.nodes) out += fmt::format("{:.12g} {:.12g} {:.12g}\n", p.x(), p.y(), p.z());
  out += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  long offset = 0;
  std::string offsets, types;
  for (const auto& el : mesh.elements) {
    const int n = nodeCount(el.type);
    const auto& order = vtkNodeOrder(el.type);
    for (int a = 0; a < n; ++a) out += fmt::format("{} ", el.nodes[order[a]]);
    out += '\n';
    offset += n;
    offsets += fmt::format("{}\n", offset);
    types += fmt::format("{}\n", vtkCellType(el.type));
  }
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" + offsets;
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n" + types;
  out += "</DataArray>\n</Cells>\n";
  if (!mesh.revolved.section.empty()) {
    out += "<PointData>\n<DataArray type=\"Int32\" Name=\"section\" format=\"ascii\">\n";
    for (int s : mesh.revolved.section) out += fmt::format("{}\n", s);
    out += "</DataArray>\n<DataArray type=\"Int32\" Name=\"predecessor\" format=\"ascii\">\n";
    for (int p : mesh.revolved.predecessor) out += fmt::format("{}\n", p);
    out += "</DataArray>\n</PointData>\n";
  }
  out += "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  railflex::writeTextFileAtomic(file, out);
}

}  // namespace railflex::fe
