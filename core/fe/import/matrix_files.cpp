#include "core/fe/import/matrix_files.h"

#include <cmath>
#include <regex>
#include <unordered_map>

#include "core/fe/import/line_reader.h"
#include "core/fe/import/text_fields.h"

namespace railflex::fe::io {
namespace {

using Triplet = Eigen::Triplet<double>;

std::unordered_map<long, int> nodeIndex(const Mesh& mesh) {
  std::unordered_map<long, int> index;
  for (int k = 0; k < mesh.nodeCount(); ++k) index[mesh.node_ids.empty() ? k + 1 : mesh.node_ids[k]] = k;
  return index;
}

int meshDof(const std::unordered_map<long, int>& index, long node, long direction, const LineReader& in) {
  const auto it = index.find(node);
  if (it == index.end()) in.fail(fmt::format("node {} is not in the mesh", node));
  if (direction >= 4 && direction <= 6)
    in.fail(fmt::format("rotational DOF {} of node {}: only solid meshes (translations 1-3) are supported", direction,
                        node));
  if (direction < 1 || direction > 6) in.fail(fmt::format("expected a DOF 1, 2 or 3, got {}", direction));
  return 3 * it->second + static_cast<int>(direction) - 1;
}

// Symmetric matrix from stored entries: one triangle is mirrored; a square (both triangles) store is
// taken as it is.
SparseMatrix symmetricMatrix(const std::vector<Triplet>& t, int n) {
  bool lower = false, upper = false;
  for (const auto& e : t) {
    lower |= e.row() > e.col();
    upper |= e.row() < e.col();
  }
  std::vector<Triplet> all = t;
  if (!(lower && upper))
    for (const auto& e : t)
      if (e.row() != e.col()) all.emplace_back(e.col(), e.row(), e.value());
  SparseMatrix A(n, n);
  A.setFromTriplets(all.begin(), all.end());
  A.prune(0.0);
  return A;
}

}  // namespace

std::vector<bool> dofsNotIn(const EquationMap& map, const Mesh& mesh) {
  std::vector<bool> absent(mesh.dofCount(), true);
  for (int d : map)
    if (d >= 0) absent[d] = false;
  return absent;
}

EquationMap readCalculixDofFile(const std::filesystem::path& file, const Mesh& mesh) {
  const auto index = nodeIndex(mesh);
  LineReader in(file);
  std::string line;
  EquationMap map;
  while (in.next(line)) {
    const auto t = trimmed(line);
    if (t.empty()) continue;
    const auto dot = t.find('.');
    if (dot == std::string::npos) in.fail(fmt::format("expected \"node.direction\", got \"{}\"", t));
    const long node = integerField(t.substr(0, dot), in, "the node number");
    const long dir = integerField(t.substr(dot + 1), in, "the direction");
    if (!index.count(node))
      in.fail(
          fmt::format("node {} is not in the mesh (CalculiX adds internal nodes for C3D8I elements: export the "
                      "matrices of C3D8 or C3D8R elements)",
                      node));
    map.push_back(meshDof(index, node, dir, in));
  }
  if (map.empty()) throw InputError(file.string(), "", "no equations in the .dof file");
  return map;
}

SparseMatrix readCalculixMatrix(const std::filesystem::path& file, const EquationMap& map, const Mesh& mesh) {
  LineReader in(file);
  std::string line;
  std::vector<Triplet> t;
  const long n = static_cast<long>(map.size());
  std::vector<std::string_view> f;
  while (in.next(line)) {
    splitWhitespace(line, f);
    if (f.empty()) continue;
    if (f.size() != 3) in.fail("expected \"row column value\"");
    const long i = integerField(f[0], in, "the row"), j = integerField(f[1], in, "the column");
    const double v = realField(f[2], in, "the value");
    if (i < 1 || i > n || j < 1 || j > n)
      in.fail(fmt::format("equation {} or {} is outside 1..{} (the .dof file's equations)", i, j, n));
    if (map[i - 1] >= 0 && map[j - 1] >= 0) t.emplace_back(map[i - 1], map[j - 1], v);
  }
  if (t.empty()) throw InputError(file.string(), "", "no matrix entries");
  return symmetricMatrix(t, mesh.dofCount());
}

SparseMatrix readAbaqusMtx(const std::filesystem::path& file, const Mesh& mesh, std::vector<bool>& fixed) {
  const auto index = nodeIndex(mesh);
  // COORDINATE format: equations over the nodes in ascending number order, 3 per node.
  std::vector<std::pair<long, int>> sorted;
  for (const auto& [id, k] : index) sorted.emplace_back(id, k);
  std::sort(sorted.begin(), sorted.end());
  LineReader in(file);
  std::string line;
  std::vector<Triplet> t;
  fixed.assign(mesh.dofCount(), false);
  constexpr double kPenalty = 1e35;  // Abaqus writes 1e36 on the diagonal of a constrained DOF
  while (in.next(line)) {
    const auto s = trimmed(line);
    if (s.empty() || s[0] == '*') continue;  // "**" comments, "*MATRIX" headers
    // Abaqus/CAE writes the rows separated by commas or, for FORMAT=COORDINATE, by spaces ("1 1  8.2e+09").
    const auto f = s.find(',') != std::string::npos ? splitFields(s, ',') : splitWhitespace(s);
    int r = -1, c = -1;
    double v = 0;
    if (f.size() == 5) {
      const long rn = integerField(f[0], in, "the row node"), cn = integerField(f[2], in, "the column node");
      if (rn <= 0 || cn <= 0)
        in.fail(
            fmt::format("internal node {} (Lagrange multiplier or internal element DOF): only nodal DOFs of "
                        "solid elements can be imported",
                        rn <= 0 ? rn : cn));
      r = meshDof(index, rn, integerField(f[1], in, "the row DOF"), in);
      c = meshDof(index, cn, integerField(f[3], in, "the column DOF"), in);
      v = realField(f[4], in, "the value");
    } else if (f.size() == 3) {
      const long i = integerField(f[0], in, "the row"), j = integerField(f[1], in, "the column");
      const long n = 3 * static_cast<long>(sorted.size());
      if (i < 1 || i > n || j < 1 || j > n)
        in.fail(fmt::format("equation {} or {} is outside 1..{} (3 per mesh node)", i, j, n));
      r = 3 * sorted[(i - 1) / 3].second + static_cast<int>((i - 1) % 3);
      c = 3 * sorted[(j - 1) / 3].second + static_cast<int>((j - 1) % 3);
      v = realField(f[2], in, "the value");
    } else {
      in.fail(
          "expected \"node, dof, node, dof, value\" (FORMAT=MATRIX INPUT) or \"row, column, value\" "
          "(FORMAT=COORDINATE)");
    }
    if (r == c && std::abs(v) >= kPenalty) {
      fixed[r] = true;
      continue;
    }
    t.emplace_back(r, c, v);
  }
  if (t.empty()) throw InputError(file.string(), "", "no matrix entries");
  std::vector<Triplet> kept;
  kept.reserve(t.size());
  for (const auto& e : t)
    if (!fixed[e.row()] && !fixed[e.col()]) kept.push_back(e);
  return symmetricMatrix(kept, mesh.dofCount());
}

EquationMap readAnsysMapping(const std::filesystem::path& file, const Mesh& mesh) {
  const auto index = nodeIndex(mesh);
  LineReader in(file);
  std::string line;
  EquationMap map;
  bool header = false;
  while (in.next(line)) {
    const auto f = splitWhitespace(line);
    if (f.empty()) continue;
    if (!header) {
      if (upperCase(line).find("EQN") == std::string::npos) in.fail("expected the header \"Matrix Eqn   Node   DOF\"");
      header = true;
      continue;
    }
    if (f.size() != 3) in.fail("expected \"equation node DOF\" (e.g. \"12  4  UY\")");
    const long eq = integerField(f[0], in, "the equation number");
    if (eq != static_cast<long>(map.size()) + 1)
      in.fail(fmt::format("expected equation {}, got {}", map.size() + 1, eq));
    const long node = integerField(f[1], in, "the node number");
    const auto dof = upperCase(f[2]);
    long dir = 0;
    if (dof == "UX")
      dir = 1;
    else if (dof == "UY")
      dir = 2;
    else if (dof == "UZ")
      dir = 3;
    else if (dof == "ROTX" || dof == "ROTY" || dof == "ROTZ")
      dir = 4;
    else
      in.fail(fmt::format("DOF \"{}\" is not supported; expected UX, UY or UZ", f[2]));
    map.push_back(meshDof(index, node, dir, in));
  }
  if (map.empty()) throw InputError(file.string(), "", "no equations in the mapping file");
  return map;
}

namespace {

// One Fortran edit descriptor of a Harwell-Boeing header, e.g. "(8I10)", "(1P,4E20.12)", "(3D26.16)".
struct FortranFormat {
  int per_line = 0;
  int width = 0;
};

// A repeat count or field width of a Fortran format (1..9999).
int smallInteger(const std::string& digits, const LineReader& in) {
  if (digits.empty() || digits.size() > 4)
    in.fail(fmt::format("implausible count or width \"{}\" in a Fortran format", digits));
  return std::stoi(digits);
}

FortranFormat parseFormat(const std::string& text, const LineReader& in) {
  static const std::regex re(R"(\(\s*(?:\d*P\s*,?\s*)?(\d*)\s*[IEDFG](\d+)(?:\.\d+)?(?:E\d+)?\s*\))",
                             std::regex::icase);
  std::smatch m;
  const auto t = upperCase(trimmed(text));
  if (!std::regex_search(t, m, re))
    in.fail(fmt::format("expected a Fortran format like (8I10) or (4E20.12), got \"{}\"", t));
  FortranFormat f;
  f.per_line = m[1].str().empty() ? 1 : smallInteger(m[1].str(), in);
  f.width = smallInteger(m[2].str(), in);
  if (f.per_line <= 0 || f.width <= 0) in.fail("format with zero fields or width");
  return f;
}

// Reads `count` fixed-width fields, `format.per_line` per line.
template <typename T, typename Parse>
void readFields(LineReader& in, const FortranFormat& format, long count, std::vector<T>& out, Parse parse) {
  std::string line;
  out.clear();
  out.reserve(static_cast<size_t>(count));
  while (static_cast<long>(out.size()) < count) {
    if (!in.next(line)) in.fail(fmt::format("the file ends after {} of {} values", out.size(), count));
    // Writers that miscount the declared width (scipy writes E25.16 fields 24 wide) still separate the
    // values by blanks: take the blank-separated tokens when they are exactly the line's share.
    const auto expected = std::min<long>(format.per_line, count - static_cast<long>(out.size()));
    const auto tokens = splitWhitespace(line);
    if (static_cast<long>(tokens.size()) == expected && line.size() != static_cast<size_t>(expected) * format.width) {
      for (const auto& s : tokens) out.push_back(parse(s));
      continue;
    }
    for (int i = 0; i < format.per_line && static_cast<long>(out.size()) < count; ++i) {
      const auto field = fixedField(line, static_cast<size_t>(i) * format.width, format.width);
      if (field.empty()) {
        if (i == 0) in.fail("expected a value, got an empty line");
        break;
      }
      out.push_back(parse(field));
    }
  }
}

}  // namespace

SparseMatrix readHarwellBoeing(const std::filesystem::path& file, const EquationMap& map, const Mesh& mesh) {
  LineReader in(file);
  std::string line;
  if (!in.next(line)) throw InputError(file.string(), "line 1", "empty file; expected a Harwell-Boeing header");
  if (!in.next(line)) in.fail("expected the card counts TOTCRD PTRCRD INDCRD VALCRD RHSCRD");
  const auto cards = splitWhitespace(line);
  if (cards.size() < 4) in.fail("expected the card counts TOTCRD PTRCRD INDCRD VALCRD [RHSCRD]");
  const long rhs_cards = cards.size() > 4 ? integerField(cards[4], in, "RHSCRD") : 0;
  if (!in.next(line)) in.fail("expected MXTYPE NROW NCOL NNZERO");
  const auto type = upperCase(fixedField(line, 0, 3));
  const auto dims = splitWhitespace(line.size() > 3 ? line.substr(3) : std::string());
  if (type.size() != 3 || type[0] != 'R' || (type[1] != 'S' && type[1] != 'U') || type[2] != 'A')
    in.fail(fmt::format("matrix type \"{}\" is not supported; expected RSA or RUA (real, assembled)", type));
  if (dims.size() < 3) in.fail("expected NROW NCOL NNZERO after the matrix type");
  const long nrow = integerField(dims[0], in, "NROW"), ncol = integerField(dims[1], in, "NCOL");
  const long nnz = integerField(dims[2], in, "NNZERO");
  if (nrow != ncol) in.fail(fmt::format("expected a square matrix, got {} x {}", nrow, ncol));
  if (nrow != static_cast<long>(map.size()))
    in.fail(fmt::format("the matrix has {} equations, the mapping file {}", nrow, map.size()));
  if (!in.next(line)) in.fail("expected the formats PTRFMT INDFMT VALFMT");
  const auto ptr_format = parseFormat(line.substr(0, std::min<size_t>(16, line.size())), in);
  const auto ind_format = parseFormat(line.size() > 16 ? line.substr(16, 16) : "", in);
  const auto val_format = parseFormat(line.size() > 32 ? line.substr(32, 20) : "", in);
  if (rhs_cards > 0 && !in.next(line)) in.fail("expected the right-hand side header");
  std::vector<long> ptr, ind;
  std::vector<double> val;
  const auto asInteger = [&](const std::string& s) { return integerField(s, in, "an index"); };
  readFields(in, ptr_format, ncol + 1, ptr, asInteger);
  readFields(in, ind_format, nnz, ind, asInteger);
  readFields(in, val_format, nnz, val, [&](const std::string& s) { return realField(s, in, "a matrix value"); });
  if (ptr.front() != 1 || ptr.back() != nnz + 1) in.fail("column pointers do not run from 1 to NNZERO + 1");
  // All pointers before any is used: one too large in the middle (followed by a smaller one) would index
  // the rows past NNZERO.
  for (long c = 0; c < ncol; ++c)
    if (ptr[c + 1] < ptr[c])
      in.fail(
          fmt::format("column pointer {} ({}) is below the one before it ({}): expected non-decreasing pointers "
                      "from 1 to NNZERO + 1",
                      c + 2, ptr[c + 1], ptr[c]));
  std::vector<Triplet> t;
  t.reserve(static_cast<size_t>(nnz));
  for (long c = 0; c < ncol; ++c) {
    for (long p = ptr[c] - 1; p < ptr[c + 1] - 1; ++p) {
      const long r = ind[p];
      if (r < 1 || r > nrow) in.fail(fmt::format("row index {} outside 1..{}", r, nrow));
      if (map[r - 1] >= 0 && map[c] >= 0) t.emplace_back(map[r - 1], map[c], val[p]);
    }
  }
  if (type[1] == 'S') return symmetricMatrix(t, mesh.dofCount());
  SparseMatrix A(mesh.dofCount(), mesh.dofCount());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace railflex::fe::io
