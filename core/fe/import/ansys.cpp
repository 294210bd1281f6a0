#include "core/fe/import/ansys.h"

#include <regex>
#include <unordered_map>

#include "core/fe/import/line_reader.h"
#include "core/fe/import/mesh_fixup.h"
#include "core/fe/import/text_fields.h"

namespace railflex::fe::io {
namespace {

// Integer and real field widths of a block format such as "(3i9,6e21.13e3)" or "(19i9)" or "(8i10)".
struct BlockFormat {
  int int_count = 0, int_width = 0, real_count = 0, real_width = 0;
};

// A repeat count or field width of a Fortran format (1..9999).
int smallInteger(const std::string& digits, const LineReader& in) {
  if (digits.empty() || digits.size() > 4)
    in.fail(fmt::format("implausible count or width \"{}\" in a Fortran format", digits));
  return std::stoi(digits);
}

BlockFormat parseBlockFormat(const std::string& text, const LineReader& in) {
  static const std::regex ints(R"(\(\s*(\d+)\s*I\s*(\d+))", std::regex::icase);
  static const std::regex reals(R"(,\s*(\d+)\s*[EDG]\s*(\d+))", std::regex::icase);
  std::smatch m;
  BlockFormat f;
  if (!std::regex_search(text, m, ints))
    in.fail(fmt::format("expected a Fortran format like (3i9,6e21.13e3) or (19i9), got \"{}\"", trimmed(text)));
  f.int_count = smallInteger(m[1].str(), in);
  f.int_width = smallInteger(m[2].str(), in);
  if (std::regex_search(text, m, reals)) {
    f.real_count = smallInteger(m[1].str(), in);
    f.real_width = smallInteger(m[2].str(), in);
  }
  if (f.int_width <= 0) in.fail("format with zero field width");
  return f;
}

// Solid element types RailFlex can take (3D 8-node linear solids), by ANSYS element number.
bool isLinearSolid(int ansys_type) {
  return ansys_type == 185 || ansys_type == 45 || ansys_type == 164 || ansys_type == 65;
}
bool isQuadraticSolid(int ansys_type) {
  return ansys_type == 186 || ansys_type == 187 || ansys_type == 95 || ansys_type == 92 || ansys_type == 285;
}

// Node numbers first..last of a CMBLOCK (one node: first == last), read at `line`.
struct NodeRange {
  long first, last;
  int line;
};

struct RawElement {
  long number;
  std::array<long, 8> nodes;
  int line;
};

}  // namespace

AnsysArchive readAnsysCdb(const std::filesystem::path& file) {
  AnsysArchive a;
  auto& mesh = a.mesh;
  std::unordered_map<long, int> index;
  std::map<long, int> type_of;  // ET number -> ANSYS element number
  std::vector<RawElement> elements;
  std::map<std::string, std::vector<NodeRange>> components;
  LineReader in(file);
  std::string line;
  while (in.next(line)) {
    // A command line may end in a "!" comment (CDWRITE writes "CMBLOCK,NAME,NODE,  7  ! users node ...").
    const auto t = trimmed(std::string_view(line).substr(0, line.find('!')));
    const auto u = upperCase(t);
    if (u.rfind("ET,", 0) == 0) {
      const auto f = splitFields(t, ',');
      if (f.size() < 3) in.fail("expected \"ET, type number, element number\"");
      std::string name = upperCase(f[2]);
      const auto digits = name.find_first_of("0123456789");
      type_of[integerField(f[1], in, "the type number")] = static_cast<int>(
          integerField(digits == std::string::npos ? name : name.substr(digits), in, "the element number"));
    } else if (u.rfind("NBLOCK", 0) == 0) {
      if (!in.next(line)) in.fail("expected the NBLOCK format line");
      const auto fmt = parseBlockFormat(line, in);
      if (fmt.real_count < 3 && fmt.real_count != 0) in.fail("NBLOCK format with fewer than 3 coordinates");
      for (;;) {
        if (!in.next(line)) in.fail("the file ends inside NBLOCK; expected \"N,R5.3,LOC, -1\" or -1");
        const auto first = fixedField(line, 0, static_cast<size_t>(fmt.int_width));
        if (upperCase(trimmed(line)).rfind("N,", 0) == 0 || first == "-1") break;
        const long id = integerField(first, in, "the node number");
        Eigen::Vector3d x = Eigen::Vector3d::Zero();  // trailing zero coordinates may be left out
        const size_t start = static_cast<size_t>(fmt.int_count) * fmt.int_width;
        for (int d = 0; d < 3; ++d) {
          const auto field = fixedField(line, start + static_cast<size_t>(d) * fmt.real_width, fmt.real_width);
          if (!field.empty()) x[d] = realField(field, in, d == 0 ? "x" : d == 1 ? "y" : "z");
        }
        if (!index.emplace(id, mesh.nodeCount()).second) in.fail(fmt::format("node {} defined twice", id));
        mesh.nodes.push_back(x);
        mesh.node_ids.push_back(id);
      }
    } else if (u.rfind("EBLOCK", 0) == 0) {
      const auto head = splitFields(u, ',');
      if (head.size() < 3 || head[2] != "SOLID")
        in.fail("only the solid EBLOCK format (\"EBLOCK,19,SOLID,...\") is supported");
      if (!in.next(line)) in.fail("expected the EBLOCK format line");
      const auto fmt = parseBlockFormat(line, in);
      const auto w = static_cast<size_t>(fmt.int_width);
      for (;;) {
        if (!in.next(line)) in.fail("the file ends inside EBLOCK; expected -1");
        std::vector<long> f;
        for (size_t i = 0; i * w < line.size() && static_cast<int>(i) < fmt.int_count; ++i) {
          const auto s = fixedField(line, i * w, w);
          if (s.empty()) break;
          f.push_back(integerField(s, in, "an EBLOCK field"));
        }
        if (!f.empty() && f[0] == -1) break;
        if (f.size() < 11) in.fail("expected at least 11 fields (attributes, node count, element number)");
        const long node_count = f[8], number = f[10];
        std::vector<long> nodes(f.begin() + 11, f.end());
        while (static_cast<long>(nodes.size()) < node_count) {  // 20-node elements continue on the next line
          if (!in.next(line)) in.fail("the file ends inside an element's node list");
          for (size_t i = 0; i * w < line.size(); ++i) {
            const auto s = fixedField(line, i * w, w);
            if (!s.empty()) nodes.push_back(integerField(s, in, "a node number"));
          }
        }
        const long et = f[1];
        const auto known = type_of.find(et);
        const int ansys_type = known == type_of.end() ? 0 : known->second;
        if (isQuadraticSolid(ansys_type) || (ansys_type == 0 && node_count > 8))
          in.fail(
              fmt::format("element {}: quadratic solid (type {}, {} nodes) is not supported; mesh with "
                          "SOLID185 or SOLID45",
                          number, ansys_type, node_count));
        if ((ansys_type != 0 && !isLinearSolid(ansys_type)) || node_count != 8) {
          ++a.skipped[ansys_type != 0 ? ansys_type : static_cast<int>(-node_count)];
          continue;
        }
        RawElement e{number, {}, in.lineNumber()};
        for (int i = 0; i < 8; ++i) e.nodes[i] = nodes[i];
        elements.push_back(e);
      }
    } else if (u.rfind("CMBLOCK", 0) == 0) {
      const auto head = splitFields(t, ',');
      if (head.size() < 4) in.fail("expected \"CMBLOCK, name, NODE|ELEM, count\"");
      const auto kind = upperCase(head[2]);
      const long count = integerField(head[3], in, "the entry count");
      if (!in.next(line)) in.fail("expected the CMBLOCK format line");
      const auto fmt = parseBlockFormat(line, in);
      std::vector<long> entries;
      while (static_cast<long>(entries.size()) < count) {
        if (!in.next(line)) in.fail("the file ends inside CMBLOCK");
        const auto w = static_cast<size_t>(fmt.int_width);
        for (size_t i = 0; i * w < line.size() && static_cast<long>(entries.size()) < count; ++i) {
          const auto s = fixedField(line, i * w, w);
          if (!s.empty()) entries.push_back(integerField(s, in, "a component entry"));
        }
      }
      if (kind != "NODE") continue;
      // Ranges are kept as first..last and expanded once every node is known: a range can be no longer
      // than the file has nodes, and "1 -1000000000000" must not be expanded before that is checked.
      auto& set = components[upperCase(head[1])];
      for (size_t i = 0; i < entries.size(); ++i) {
        if (entries[i] < 0) {  // "a -b": a through b
          if (set.empty()) in.fail("a range (negative entry) without a start");
          if (-entries[i] < set.back().last)
            in.fail(fmt::format("range {} {}: the end is below the start", set.back().last, entries[i]));
          set.back().last = -entries[i];
          set.back().line = in.lineNumber();
        } else {
          set.push_back({entries[i], entries[i], in.lineNumber()});
        }
      }
    }
  }
  const std::string name = file.string();
  for (const auto& e : elements) {
    std::array<int, 8> n{};
    for (int i = 0; i < 8; ++i) {
      const auto it = index.find(e.nodes[i]);
      if (it == index.end())
        throw InputError(name, fmt::format("line {}", e.line),
                         fmt::format("element {} refers to node {}, which is not defined", e.number, e.nodes[i]));
      n[i] = it->second;
    }
    // Degenerate SOLID185 forms: prism I J K K M N O O, tetrahedron I J K K L L L L.
    Element el;
    if (n[2] == n[3] && n[4] == n[5] && n[5] == n[6] && n[6] == n[7]) {
      el = tetraAsWedge(n[0], n[1], n[2], n[4]);
    } else if (n[2] == n[3] && n[6] == n[7]) {
      el.type = ElementType::Wedge6;
      el.nodes = {n[0], n[1], n[2], n[4], n[5], n[6], -1, -1};
    } else {
      el.nodes = n;  // brick, or pyramid as a collapsed brick
    }
    mesh.elements.push_back(el);
  }
  for (const auto& [set_name, ranges] : components) {
    auto& out = mesh.node_sets[set_name];
    for (const auto& r : ranges) {
      if (static_cast<unsigned long>(r.last) - static_cast<unsigned long>(r.first) >= index.size())
        throw InputError(name, fmt::format("line {}", r.line),
                         fmt::format("CMBLOCK {}: the range {} to {} has more nodes than the file's {}", set_name,
                                     r.first, r.last, index.size()));
      for (long id = r.first; id <= r.last; ++id) {
        const auto it = index.find(id);
        if (it == index.end()) throw InputError(name, "CMBLOCK " + set_name, fmt::format("node {} is not defined", id));
        out.push_back(it->second);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  if (mesh.elements.empty()) throw InputError(name, "", "no 8-node solid element (SOLID185/SOLID45) in any EBLOCK");
  a.reoriented = orientElements(mesh);
  checkMesh(mesh, name);
  return a;
}

}  // namespace railflex::fe::io
