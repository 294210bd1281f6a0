#include "core/fe/import/nastran.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

#include "core/fe/import/line_reader.h"
#include "core/fe/import/mesh_fixup.h"
#include "core/fe/import/text_fields.h"

namespace railflex::fe::io {
namespace {

struct Card {
  std::string name;                 // upper case, without the large-field "*"
  std::vector<std::string> fields;  // data fields 2..9 of every line, in order
  int line = 0;                     // line of the card's first line
};

bool isContinuation(const std::string& line) {
  if (line.empty()) return false;
  const char c = line[0];
  if (c == '+' || c == '*' || c == ',') return true;
  return c == ' ' && trimmed(line.substr(0, std::min<size_t>(8, line.size()))).empty() && !trimmed(line).empty();
}

// Data fields of one physical line (fields 2..9; the continuation field 10 dropped).
void lineFields(const std::string& line, bool first, bool& large, std::vector<std::string>& out, std::string* name) {
  std::string head;
  if (line.find(',') != std::string::npos) {  // free field
    auto f = splitFields(line, ',');
    head = upperCase(f[0]);
    large = !head.empty() && head.back() == '*';
    const size_t per_line = large ? 4 : 8;
    const size_t start = out.size();
    if (f.size() > per_line + 2) {
      // A long free-field line runs on into the continuation's fields; "+" markers are dropped.
      for (size_t i = 1; i < f.size(); ++i)
        if (f[i].empty() || f[i][0] != '+') out.push_back(f[i]);
    } else {
      for (size_t i = 1; i < f.size() && i <= per_line; ++i) out.push_back(f[i]);
      out.resize(start + per_line);  // a short free-field line still spans all its fields
    }
  } else {
    head = upperCase(fixedField(line, 0, 8));
    large = !head.empty() && head.back() == '*';
    const size_t width = large ? 16 : 8, count = large ? 4 : 8;
    for (size_t i = 0; i < count; ++i) out.push_back(fixedField(line, 8 + i * width, width));
  }
  if (first && name) {
    if (!head.empty() && head.back() == '*') head.pop_back();
    *name = head;
  }
}

// Drops trailing blank fields (short lines, free-field cards ending early).
void trimTrailing(std::vector<std::string>& f) {
  while (!f.empty() && f.back().empty()) f.pop_back();
}

// Where a card starts: errors found while interpreting it name its first line.
struct CardPlace {
  std::string file;
  int line = 0;
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(file, fmt::format("line {}", line), message);
  }
};

struct BulkState {
  NastranDeck deck;
  std::unordered_map<long, int> index;
  struct RawElement {
    long id;
    ElementType type;
    std::vector<long> grids;
    int line;
  };
  std::vector<RawElement> elements;
  // Grid points first..last (THRU ranges; one point: first == last) of every SPC1 / SET1, card by card.
  struct Range {
    long first, last;
    int line;
  };
  std::map<std::string, std::vector<Range>> sets;
};

long intField(const Card& c, size_t i, const CardPlace& in, const char* what) {
  if (i >= c.fields.size() || c.fields[i].empty())
    in.fail(fmt::format("{} {}: field {} ({}) is missing", c.name, c.fields.empty() ? "" : c.fields[0], i + 2, what));
  long v = 0;
  if (!parseInteger(c.fields[i], v))
    in.fail(fmt::format("{}: expected an integer for {} (field {}), got \"{}\"", c.name, what, i + 2, c.fields[i]));
  return v;
}

double realAt(const Card& c, size_t i, const CardPlace& in, const char* what, double fallback) {
  if (i >= c.fields.size() || c.fields[i].empty()) return fallback;
  double v = 0;
  if (!parseReal(c.fields[i], v))
    in.fail(fmt::format("{}: expected a number for {} (field {}), got \"{}\"", c.name, what, i + 2, c.fields[i]));
  return v;
}

void processCard(const Card& c, BulkState& st, const CardPlace& in) {
  if (c.name == "GRID") {
    const long id = intField(c, 0, in, "ID");
    const long cp = c.fields.size() > 1 && !c.fields[1].empty() ? intField(c, 1, in, "CP") : 0;
    if (cp != 0)
      in.fail(fmt::format("GRID {}: coordinate system CP = {} is not supported (basic system only)", id, cp));
    const Eigen::Vector3d x(realAt(c, 2, in, "X1", 0), realAt(c, 3, in, "X2", 0), realAt(c, 4, in, "X3", 0));
    if (!st.index.emplace(id, st.deck.mesh.nodeCount()).second) in.fail(fmt::format("GRID {} defined twice", id));
    st.deck.mesh.nodes.push_back(x);
    st.deck.mesh.node_ids.push_back(id);
    return;
  }
  const auto element = [&](ElementType type, size_t corner_count, size_t max_count, const char* higher) {
    BulkState::RawElement e{intField(c, 0, in, "EID"), type, {}, in.line};
    size_t given = 0;
    for (size_t i = 2; i < c.fields.size(); ++i)
      if (!c.fields[i].empty()) given = i - 1;
    if (given > corner_count) {
      if (given <= max_count)
        in.fail(fmt::format("{} {}: {}-node {} elements are not supported (linear elements only)", c.name, e.id, given,
                            higher));
      in.fail(fmt::format("{} {}: too many grid points", c.name, e.id));
    }
    for (size_t i = 0; i < corner_count; ++i) e.grids.push_back(intField(c, 2 + i, in, "a grid point"));
    st.elements.push_back(std::move(e));
  };
  if (c.name == "CHEXA") return element(ElementType::Hex8, 8, 20, "quadratic");
  if (c.name == "CPENTA") return element(ElementType::Wedge6, 6, 15, "quadratic");
  if (c.name == "CTETRA") return element(ElementType::Wedge6, 4, 10, "quadratic");
  if (c.name == "SPC1" || c.name == "SET1") {
    const long sid = intField(c, 0, in, "SID");
    auto& set = st.sets[fmt::format("{}_{}", c.name, sid)];
    const size_t first = c.name == "SPC1" ? 2 : 1;  // SPC1: SID C G1 ...; SET1: SID G1 ...
    for (size_t i = first; i < c.fields.size(); ++i) {
      if (c.fields[i].empty()) continue;
      if (upperCase(c.fields[i]) == "THRU") {
        if (set.empty() || i + 1 >= c.fields.size()) in.fail(c.name + ": THRU needs a grid point on both sides");
        const long to = intField(c, i + 1, in, "the end of THRU");
        if (to < set.back().last)
          in.fail(fmt::format("{}: {} THRU {}: the end is below the start", c.name, set.back().last, to));
        set.back().last = to;  // expanded once the grid points are known (a range no longer than the deck's)
        ++i;
        continue;
      }
      const long g = intField(c, i, in, "a grid point");
      set.push_back({g, g, in.line});
    }
    return;
  }
  if (c.name == "MAT1" && !st.deck.material) {
    IsotropicMaterial m;
    m.E = realAt(c, 1, in, "E", 0);
    const double G = realAt(c, 2, in, "G", 0);
    m.nu = realAt(c, 3, in, "NU", 0);
    if (m.nu == 0 && G > 0 && m.E > 0) m.nu = m.E / (2 * G) - 1;
    m.rho = realAt(c, 4, in, "RHO", 0);
    if (m.E > 0 && m.rho > 0) st.deck.material = m;
  }
}

}  // namespace

NastranDeck readNastranBulk(const std::filesystem::path& file) {
  BulkState st;
  LineReader in(file);
  std::string line;
  // Everything before BEGIN BULK (executive and case control) is skipped, if the deck has one.
  bool in_bulk = true, seen_begin = false;
  {
    LineReader probe(file);
    while (probe.next(line))
      if (upperCase(trimmed(line)).rfind("BEGIN BULK", 0) == 0) {
        seen_begin = true;
        break;
      }
    in_bulk = !seen_begin;
  }
  Card card;
  const auto flush = [&] {
    if (card.name.empty()) return;
    trimTrailing(card.fields);
    processCard(card, st, CardPlace{in.file(), card.line});
    card = Card{};
  };
  while (in.next(line)) {
    const auto t = trimmed(line);
    if (!in_bulk) {
      in_bulk = upperCase(t).rfind("BEGIN BULK", 0) == 0;
      continue;
    }
    if (t.empty() || t[0] == '$') continue;
    if (upperCase(t).rfind("ENDDATA", 0) == 0) break;
    if (line[0] == '\t') in.fail("tab characters are not supported in fixed-field bulk data; use spaces or commas");
    bool large = false;
    if (isContinuation(line)) {
      if (card.name.empty()) in.fail("continuation line without a card before it");
      std::vector<std::string> f;
      lineFields(line, false, large, f, nullptr);
      // A free-field or small-field line adds 8 fields, a large-field one 4; keep field positions.
      card.fields.insert(card.fields.end(), f.begin(), f.end());
      continue;
    }
    flush();
    std::vector<std::string> f;
    lineFields(line, true, large, f, &card.name);
    card.fields = f;
    card.line = in.lineNumber();
  }
  flush();
  auto& mesh = st.deck.mesh;
  const std::string name = file.string();
  for (const auto& e : st.elements) {
    std::vector<int> n;
    for (long g : e.grids) {
      const auto it = st.index.find(g);
      if (it == st.index.end())
        throw InputError(name, fmt::format("line {}", e.line),
                         fmt::format("element {} refers to GRID {}, which is not defined", e.id, g));
      n.push_back(it->second);
    }
    Element el;
    if (n.size() == 4) {
      el = tetraAsWedge(n[0], n[1], n[2], n[3]);
    } else {
      el.type = e.type;
      for (size_t a = 0; a < n.size(); ++a) el.nodes[a] = n[a];
    }
    mesh.elements.push_back(el);
  }
  for (const auto& [set_name, ranges] : st.sets) {
    auto& out = mesh.node_sets[set_name];
    for (const auto& r : ranges) {
      if (static_cast<unsigned long>(r.last) - static_cast<unsigned long>(r.first) >= st.index.size())
        throw InputError(name, fmt::format("line {}", r.line),
                         fmt::format("{}: {} THRU {} spans more grid points than the deck's {}", set_name, r.first,
                                     r.last, st.index.size()));
      for (long g = r.first; g <= r.last; ++g) {
        const auto it = st.index.find(g);
        if (it == st.index.end()) throw InputError(name, set_name, fmt::format("GRID {} is not defined", g));
        out.push_back(it->second);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  if (mesh.elements.empty()) throw InputError(name, "", "no CHEXA, CPENTA or CTETRA element found");
  st.deck.reoriented = orientElements(mesh);
  checkMesh(mesh, name);
  return st.deck;
}

PunchModes readNastranPunch(const std::filesystem::path& file, const Mesh& mesh) {
  std::unordered_map<long, int> index;
  for (int k = 0; k < mesh.nodeCount(); ++k) index[mesh.node_ids.empty() ? k + 1 : mesh.node_ids[k]] = k;
  LineReader in(file);
  std::string line;
  std::vector<double> eigenvalues;
  std::vector<Eigen::VectorXd> columns;
  std::vector<int> counts;
  bool eigenvector_block = false, in_mode = false;
  while (in.next(line)) {
    const auto body = line.substr(0, std::min<size_t>(72, line.size()));  // columns 73-80: sequence number
    const auto t = trimmed(body);
    if (t.empty()) continue;
    if (t[0] == '$') {
      const auto u = upperCase(t);
      if (u.rfind("$TITLE", 0) == 0) {
        eigenvector_block = false;
        in_mode = false;
      } else if (u.rfind("$EIGENVECTOR", 0) == 0) {
        eigenvector_block = true;
      } else if ((u.rfind("$COMPLEX", 0) == 0 || u.rfind("$REAL-IMAGINARY", 0) == 0 ||
                  u.rfind("$MAGNITUDE-PHASE", 0) == 0) &&
                 eigenvector_block) {
        // SOL 107/110 (complex eigenvalues) punch these; MSC Nastran writes "$REAL-IMAGINARY OUTPUT".
        in.fail(
            fmt::format("complex eigenvectors (\"{}\", SOL 107/110) are not supported; RailFlex reads the "
                        "real eigenvectors of SOL 103 (\"$REAL OUTPUT\")",
                        t));
      } else if (u.rfind("$EIGENVALUE", 0) == 0 && eigenvector_block) {
        const auto eq = u.find('='), mode_at = u.find("MODE");
        if (eq == std::string::npos || mode_at == std::string::npos || mode_at < eq)
          in.fail("expected \"$EIGENVALUE = value  MODE = n\"");
        eigenvalues.push_back(realField(u.substr(eq + 1, mode_at - eq - 1), in, "the eigenvalue"));
        const auto eq2 = u.find('=', mode_at);
        const long mode = integerField(eq2 == std::string::npos ? "" : u.substr(eq2 + 1), in, "the mode number");
        if (mode != static_cast<long>(columns.size()) + 1)
          in.fail(fmt::format("expected mode {}, got {}", columns.size() + 1, mode));
        columns.emplace_back(Eigen::VectorXd::Zero(mesh.dofCount()));
        counts.push_back(0);
        in_mode = true;
      } else if (u.rfind("$DISPLACEMENT", 0) == 0 || u.rfind("$VELOCITY", 0) == 0 || u.rfind("$ACCEL", 0) == 0 ||
                 u.rfind("$SPCF", 0) == 0 || u.rfind("$ELEMENT", 0) == 0 || u.rfind("$OLOAD", 0) == 0) {
        eigenvector_block = false;
        in_mode = false;
      }
      continue;
    }
    if (!in_mode) continue;
    const auto f = splitWhitespace(t);
    if (f[0] == "-CONT-") continue;  // rotations R1-R3: not used by solid meshes
    if (f.size() != 5) in.fail("expected \"grid  G  T1  T2  T3\"");
    const long id = integerField(f[0], in, "the grid point");
    if (f[1] != "G") {
      if (f[1] == "S") continue;  // scalar points carry no translation
      in.fail(fmt::format("expected point type G, got \"{}\"", f[1]));
    }
    const auto it = index.find(id);
    if (it == index.end()) in.fail(fmt::format("grid point {} is not in the mesh", id));
    for (int d = 0; d < 3; ++d) columns.back()[3 * it->second + d] = realField(f[2 + d], in, "a displacement");
    ++counts.back();
  }
  if (columns.empty()) throw InputError(file.string(), "", "no $EIGENVECTOR block with $EIGENVALUE headers found");
  PunchModes out;
  const auto m = static_cast<Eigen::Index>(columns.size());
  out.eigenvalues.resize(m);
  out.frequencies_hz.resize(m);
  out.modes.resize(mesh.dofCount(), m);
  for (Eigen::Index i = 0; i < m; ++i) {
    out.eigenvalues[i] = eigenvalues[i];
    out.frequencies_hz[i] = std::copysign(std::sqrt(std::abs(eigenvalues[i])), eigenvalues[i]) / (2 * std::numbers::pi);
    out.modes.col(i) = columns[i];
    out.missing_nodes = std::max(out.missing_nodes, mesh.nodeCount() - counts[i]);
  }
  return out;
}

}  // namespace railflex::fe::io
