#include "core/fe/import/calculix.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/fe/import/line_reader.h"

namespace railflex::fe::io {
namespace {

// At most this many numbers in a node set (a *NSET, GENERATE range, sets of sets) beyond the nodes defined
// before it.
constexpr unsigned long kMaxGeneratedSet = 10000000;

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (!out.empty() && out.back().empty()) out.pop_back();  // trailing comma
  return out;
}

struct Keyword {
  std::string name;                           // "*NODE"
  std::map<std::string, std::string> params;  // upper-case keys, values as written
  bool has(const std::string& key) const { return params.count(key) > 0; }
};

Keyword parseKeyword(const std::string& line) {
  Keyword k;
  const auto parts = splitCommas(line);
  k.name = upper(parts.empty() ? line : parts[0]);
  for (size_t i = 1; i < parts.size(); ++i) {
    const auto eq = parts[i].find('=');
    if (eq == std::string::npos)
      k.params[upper(parts[i])] = "";
    else
      k.params[upper(trim(parts[i].substr(0, eq)))] = trim(parts[i].substr(eq + 1));
  }
  return k;
}

double toDouble(const std::string& s, const LineReader& in, const char* what) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (trim(s.substr(used)).empty() && std::isfinite(v)) return v;  // stod reads "nan" and "inf"
  } catch (const std::exception&) {
  }
  in.fail(fmt::format("expected a number for {}, got \"{}\"", what, s));
}

long toLong(const std::string& s, const LineReader& in, const char* what) {
  long v = 0;
  const auto t = trim(s);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    in.fail(fmt::format("expected an integer for {}, got \"{}\"", what, s));
  return v;
}

struct InpState {
  Mesh mesh;
  std::unordered_map<long, int> node_index;
  std::vector<std::pair<long, std::vector<long>>> raw_elements;  // element node numbers, resolved at the end
  std::vector<ElementType> raw_types;
  std::vector<int> raw_lines;
  std::map<std::string, std::vector<long>> raw_sets;
  std::vector<std::filesystem::path> reading;  // the deck and the *INCLUDE files open now, outermost first
};

void readDeck(const std::filesystem::path& file, InpState& st, int depth) {
  if (depth > 8) throw InputError(file.string(), "", "*INCLUDE nested more than 8 levels deep");
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(file, ec);
  if (std::find(st.reading.begin(), st.reading.end(), canonical) != st.reading.end())
    throw InputError(
        st.reading.back().string(), "",
        fmt::format("*INCLUDE of {}, which is being read already (the includes form a cycle)", file.string()));
  st.reading.push_back(canonical);
  LineReader in(file);
  std::string line;
  enum class Block { None, Node, Element, Nset, Skip } block = Block::None;
  ElementType type = ElementType::Hex8;
  std::string set_name;
  bool generate = false;
  std::vector<long> pending;  // element line continued with a trailing comma
  while (in.next(line)) {
    const auto t = trim(line);
    if (t.empty() || t.rfind("**", 0) == 0) continue;
    if (t[0] == '*') {
      if (!pending.empty()) in.fail("element definition ends with a comma but no continuation line follows");
      const auto k = parseKeyword(t);
      block = Block::Skip;
      if (k.name == "*NODE" && !k.has("OUTPUT")) {
        block = Block::Node;
        set_name = k.has("NSET") ? upper(k.params.at("NSET")) : "";
      } else if (k.name == "*ELEMENT") {
        const auto ty = k.has("TYPE") ? upper(k.params.at("TYPE")) : "";
        if (ty == "C3D8" || ty == "C3D8I" || ty == "C3D8R")
          type = ElementType::Hex8;
        else if (ty == "C3D6")
          type = ElementType::Wedge6;
        else
          in.fail(fmt::format("element type \"{}\" is not supported; expected C3D8, C3D8I, C3D8R or C3D6", ty));
        block = Block::Element;
      } else if (k.name == "*NSET") {
        if (!k.has("NSET")) in.fail("*NSET without NSET=name");
        block = Block::Nset;
        set_name = upper(k.params.at("NSET"));
        generate = k.has("GENERATE");
        st.raw_sets[set_name];
      } else if (k.name == "*INCLUDE") {
        if (!k.has("INPUT")) in.fail("*INCLUDE without INPUT=file");
        readDeck(file.parent_path() / k.params.at("INPUT"), st, depth + 1);
      }
      continue;
    }
    const auto f = splitCommas(t);
    switch (block) {
      case Block::Node: {
        if (f.size() < 3) in.fail("expected a node line \"id, x, y[, z]\"");
        const long id = toLong(f[0], in, "the node number");
        Eigen::Vector3d p(toDouble(f[1], in, "x"), toDouble(f[2], in, "y"), f.size() > 3 ? toDouble(f[3], in, "z") : 0);
        if (!st.node_index.emplace(id, st.mesh.nodeCount()).second) in.fail(fmt::format("node {} defined twice", id));
        st.mesh.nodes.push_back(p);
        st.mesh.node_ids.push_back(id);
        if (!set_name.empty()) st.raw_sets[set_name].push_back(id);
        break;
      }
      case Block::Element: {
        for (const auto& s : f) pending.push_back(toLong(s, in, "an element entry"));
        if (line.find_last_not_of(" \t") != std::string::npos && line[line.find_last_not_of(" \t")] == ',') break;
        const size_t want = 1 + nodeCount(type);
        if (pending.size() != want)
          in.fail(
              fmt::format("expected {} entries (element number and {} nodes), got {}", want, want - 1, pending.size()));
        st.raw_elements.emplace_back(pending[0], std::vector<long>(pending.begin() + 1, pending.end()));
        st.raw_types.push_back(type);
        st.raw_lines.push_back(in.lineNumber());
        pending.clear();
        break;
      }
      case Block::Nset: {
        auto& set = st.raw_sets[set_name];
        if (generate) {
          if (f.size() < 2) in.fail("expected \"first, last[, step]\" after *NSET, GENERATE");
          const long a = toLong(f[0], in, "first"), b = toLong(f[1], in, "last");
          const long step = f.size() > 2 ? toLong(f[2], in, "step") : 1;
          if (step <= 0 || b < a) in.fail("expected first <= last and step > 0");
          // A range is refused before it is expanded when it holds more numbers than any deck has nodes
          // ("1, 1000000000000" would take all memory): more than the nodes defined so far and 1e7.
          const unsigned long count =
              (static_cast<unsigned long>(b) - static_cast<unsigned long>(a)) / static_cast<unsigned long>(step) + 1;
          if (count > std::max<unsigned long>(st.node_index.size(), kMaxGeneratedSet))
            in.fail(fmt::format("*NSET, GENERATE {}, {}, {}: {} node numbers, more than the {} nodes defined so far", a,
                                b, step, count, st.node_index.size()));
          for (unsigned long k = 0; k < count; ++k)
            set.push_back(a + static_cast<long>(k * static_cast<unsigned long>(step)));
        } else {
          for (const auto& s : f) {
            if (!s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) != 0)) {
              const auto it = st.raw_sets.find(upper(s));
              if (it == st.raw_sets.end()) in.fail(fmt::format("node set \"{}\" is not defined before", s));
              if (&it->second == &set) in.fail(fmt::format("node set \"{}\" refers to itself", s));
              // Sets of sets double with every line ("A" twice into B, B twice into C, ...): a set larger
              // than the deck can have nodes is refused before it is built.
              if (set.size() + it->second.size() > std::max<size_t>(st.node_index.size(), kMaxGeneratedSet))
                in.fail(fmt::format("node set \"{}\" would hold {} node numbers, more than the {} nodes defined so far",
                                    set_name, set.size() + it->second.size(), st.node_index.size()));
              set.insert(set.end(), it->second.begin(), it->second.end());
            } else {
              set.push_back(toLong(s, in, "a node number"));
            }
          }
        }
        break;
      }
      case Block::None:
        in.fail("data line before any keyword");
      case Block::Skip:
        break;
    }
  }
  if (!pending.empty()) in.fail("element definition ends with a comma at the end of the file");
  st.reading.pop_back();
}

}  // namespace

Mesh readCalculixInp(const std::filesystem::path& file) {
  InpState st;
  readDeck(file, st, 0);
  const std::string name = file.string();
  for (size_t e = 0; e < st.raw_elements.size(); ++e) {
    Element el;
    el.type = st.raw_types[e];
    const auto& ids = st.raw_elements[e].second;
    for (size_t a = 0; a < ids.size(); ++a) {
      const auto it = st.node_index.find(ids[a]);
      if (it == st.node_index.end())
        throw InputError(
            name, fmt::format("line {}", st.raw_lines[e]),
            fmt::format("element {} refers to node {}, which is not defined", st.raw_elements[e].first, ids[a]));
      el.nodes[a] = it->second;
    }
    st.mesh.elements.push_back(el);
  }
  for (const auto& [set_name, ids] : st.raw_sets) {
    auto& out = st.mesh.node_sets[set_name];
    for (long id : ids) {
      const auto it = st.node_index.find(id);
      if (it == st.node_index.end())
        throw InputError(name, "*NSET, NSET=" + set_name, fmt::format("node {} is not defined", id));
      out.push_back(it->second);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  if (st.mesh.elements.empty()) throw InputError(name, "", "no supported *ELEMENT block found");
  checkMesh(st.mesh, name);
  return st.mesh;
}

std::vector<double> readCalculixDatFrequencies(const std::filesystem::path& file) {
  LineReader in(file);
  std::string line;
  bool in_table = false;
  std::vector<double> f;
  while (in.next(line)) {
    if (!in_table) {
      in_table = line.find("E I G E N V A L U E   O U T P U T") != std::string::npos;
      continue;
    }
    const auto t = trim(line);
    if (t.empty() || !std::isdigit(static_cast<unsigned char>(t[0]))) {
      if (!f.empty() && (t.empty() || std::isalpha(static_cast<unsigned char>(t[0])) != 0)) break;
      continue;
    }
    std::istringstream s(t);
    long mode = 0;
    double lambda = 0, omega = 0, cycles = 0;
    if (!(s >> mode >> lambda >> omega >> cycles)) in.fail("expected \"mode eigenvalue omega frequency ...\"");
    if (mode != static_cast<long>(f.size()) + 1) in.fail(fmt::format("expected mode {}, got {}", f.size() + 1, mode));
    f.push_back(lambda < 0 ? -cycles : cycles);
  }
  if (f.empty()) throw InputError(file.string(), "", "no eigenvalue table (E I G E N V A L U E   O U T P U T) found");
  return f;
}

FrdModes readCalculixFrd(const std::filesystem::path& file, const Mesh& mesh) {
  std::unordered_map<long, int> index;
  for (int k = 0; k < mesh.nodeCount(); ++k) index[mesh.node_ids.empty() ? k + 1 : mesh.node_ids[k]] = k;
  LineReader in(file);
  std::string line;
  std::vector<Eigen::VectorXd> columns;
  double header_value = 0;
  bool in_disp = false, long_format = true;
  Eigen::VectorXd current;
  std::vector<double> frequencies;
  const auto field = [&](size_t pos, size_t width, const char* what) {
    if (line.size() < pos + 1)
      in.fail(fmt::format("line too short for {} (fixed columns {}-{})", what, pos + 1, pos + width));
    return line.substr(pos, width);
  };
  while (in.next(line)) {
    if (line.size() >= 6 && line.compare(0, 6, "  100C") == 0) {
      header_value = toDouble(field(12, 12, "the step value"), in, "the step value");
      continue;
    }
    if (trim(line).rfind("2C", 0) == 0) {
      // "2C  number_of_nodes  format": format 0 = short (I5 node numbers), 1 = long (I10).
      std::istringstream tokens(line);
      std::string tag, count, format;
      tokens >> tag >> count >> format;
      long_format = format != "0";
      continue;
    }
    if (line.rfind(" -4", 0) == 0) {
      in_disp = trim(field(3, 8, "the block name")).rfind("DISP", 0) == 0;
      if (in_disp) {
        current = Eigen::VectorXd::Zero(mesh.dofCount());
        frequencies.push_back(header_value);
      }
      continue;
    }
    if (!in_disp) continue;
    if (line.rfind(" -3", 0) == 0) {
      columns.push_back(current);
      in_disp = false;
      continue;
    }
    if (line.rfind(" -1", 0) != 0) continue;
    // Node number I5 (short format) or I10 (long), then E12.5 values: the width follows from the length.
    line.erase(line.find_last_not_of(' ') + 1);
    const size_t rest = (line.size() - 3) % 12;
    const size_t w = rest == 5 || rest == 10 ? rest : (long_format ? 10 : 5);
    const long id = toLong(field(3, w, "the node number"), in, "the node number");
    const auto it = index.find(id);
    if (it == index.end()) in.fail(fmt::format("node {} is not in the mesh", id));
    for (int d = 0; d < 3; ++d)
      current[3 * it->second + d] = toDouble(field(3 + w + 12 * d, 12, "a value"), in, "a value");
  }
  FrdModes out;
  out.frequencies_hz = frequencies;
  out.modes.resize(mesh.dofCount(), static_cast<Eigen::Index>(columns.size()));
  for (size_t i = 0; i < columns.size(); ++i) out.modes.col(static_cast<Eigen::Index>(i)) = columns[i];
  if (columns.empty()) throw InputError(file.string(), "", "no DISP result block found");
  return out;
}

}  // namespace railflex::fe::io
