#include "core/fe/import/unv.h"

#include <cmath>
#include <unordered_map>

#include "core/fe/import/line_reader.h"
#include "core/fe/import/mesh_fixup.h"
#include "core/fe/import/text_fields.h"

namespace railflex::fe::io {
namespace {

bool isDelimiter(const std::string& line) {
  return trimmed(line) == "-1" && line.size() <= 6 + 74 && line.find("-1") <= 4;
}

struct RawElement {
  long label;
  int descriptor;
  std::vector<long> nodes;
  int line;
};

struct RawMode {
  long mode_number;
  double frequency;
  double modal_mass;
  std::vector<std::pair<long, Eigen::Vector3d>> values;
  int line;
};

bool nextDataLine(LineReader& in, std::string& line, const char* what) {
  if (!in.next(line)) in.fail(fmt::format("the file ends inside a dataset; expected {}", what));
  if (isDelimiter(line)) return false;
  return true;
}

void readNodes(LineReader& in, UnvFile& u, std::unordered_map<long, int>& index) {
  std::string line;
  while (nextDataLine(in, line, "a node record or -1")) {
    const auto r1 = splitWhitespace(line);
    if (r1.size() != 4) in.fail("expected record 1 of a node: label, coordinate systems, colour (4 integers)");
    const long label = integerField(r1[0], in, "the node label");
    if (!nextDataLine(in, line, "the node coordinates")) in.fail("dataset ends before the node coordinates");
    const auto r2 = splitWhitespace(line);
    if (r2.size() != 3) in.fail("expected the 3 coordinates of node " + std::to_string(label));
    if (!index.emplace(label, u.mesh.nodeCount()).second) in.fail(fmt::format("node {} defined twice", label));
    u.mesh.nodes.emplace_back(realField(r2[0], in, "x"), realField(r2[1], in, "y"), realField(r2[2], in, "z"));
    u.mesh.node_ids.push_back(label);
  }
}

bool isBeam(int descriptor) {
  return descriptor == 11 || (descriptor >= 21 && descriptor <= 24);
}

void readElements(LineReader& in, UnvFile& u, std::vector<RawElement>& out) {
  std::string line;
  while (nextDataLine(in, line, "an element record or -1")) {
    const auto r1 = splitWhitespace(line);
    if (r1.size() != 6)
      in.fail("expected record 1 of an element: label, FE descriptor, properties, material, colour, node count");
    RawElement e{integerField(r1[0], in, "the element label"),
                 static_cast<int>(integerField(r1[1], in, "the FE descriptor")),
                 {},
                 in.lineNumber()};
    const long count = integerField(r1[5], in, "the number of nodes");
    if (count <= 0 || count > 64) in.fail(fmt::format("element {}: implausible node count {}", e.label, count));
    const bool solid = e.descriptor == 115 || e.descriptor == 112 || e.descriptor == 111;
    const bool supported = (e.descriptor == 115 && count == 8) || (e.descriptor == 112 && count == 6) ||
                           (e.descriptor == 111 && count == 4);
    if (solid && !supported)
      in.fail(fmt::format("element {}: FE descriptor {} with {} nodes", e.label, e.descriptor, count));
    if (isBeam(e.descriptor) && !nextDataLine(in, line, "the beam record")) in.fail("dataset ends in a beam element");
    while (static_cast<long>(e.nodes.size()) < count) {
      if (!nextDataLine(in, line, "node labels")) in.fail(fmt::format("element {}: node labels missing", e.label));
      for (const auto& s : splitWhitespace(line)) e.nodes.push_back(integerField(s, in, "a node label"));
    }
    if (static_cast<long>(e.nodes.size()) != count)
      in.fail(fmt::format("element {}: expected {} node labels, got {}", e.label, count, e.nodes.size()));
    if (supported)
      out.push_back(std::move(e));
    else
      ++u.skipped[e.descriptor];
  }
}

// Values of one node record: `count` reals over as many lines as they take.
void readValues(LineReader& in, std::string& line, size_t count, std::vector<double>& v) {
  v.clear();
  while (v.size() < count) {
    if (!nextDataLine(in, line, "nodal values")) in.fail(fmt::format("expected {} values, got {}", count, v.size()));
    for (const auto& s : splitWhitespace(line)) v.push_back(realField(s, in, "a nodal value"));
  }
  if (v.size() != count) in.fail(fmt::format("expected {} values, got {}", count, v.size()));
}

// Header integers/reals of 55 and 2414 that decide whether the set is a real normal-mode displacement.
bool isRealModeSet(long analysis_type, long data_characteristic, long data_type) {
  return analysis_type == 2 && (data_characteristic == 2 || data_characteristic == 3) &&
         (data_type == 2 || data_type == 4);
}

void skipToDelimiter(LineReader& in, std::string& line) {
  while (nextDataLine(in, line, "-1")) {
  }
}

void readNodalData(LineReader& in, std::string& line, size_t values_per_node, RawMode& mode) {
  std::vector<double> v;
  while (nextDataLine(in, line, "a node number or -1")) {
    const long node = integerField(trimmed(line), in, "the node number");
    readValues(in, line, values_per_node, v);
    mode.values.emplace_back(node, Eigen::Vector3d(v[0], v[1], v[2]));
  }
}

// 2467 permanent groups: record 1 (group number, 6 active sets, entity count), record 2 (name), then
// entities as (type code, tag, leaf, component), two per line; type code 7 = node.
void readGroups(LineReader& in, std::map<std::string, std::vector<long>>& groups) {
  std::string line;
  while (nextDataLine(in, line, "a group record or -1")) {
    const auto r1 = splitWhitespace(line);
    if (r1.size() != 8) in.fail("expected record 1 of a group: number, 6 active sets, number of entities");
    const long count = integerField(r1[7], in, "the number of entities");
    if (!nextDataLine(in, line, "the group name")) in.fail("dataset ends before the group name");
    auto& nodes = groups[upperCase(trimmed(line))];
    long read = 0;
    while (read < count) {
      if (!nextDataLine(in, line, "group entities")) in.fail("dataset ends inside a group's entities");
      const auto f = splitWhitespace(line);
      if (f.size() != 4 && f.size() != 8) in.fail("expected 1 or 2 entities (type, tag, leaf, component) per line");
      for (size_t i = 0; i < f.size(); i += 4, ++read)
        if (integerField(f[i], in, "the entity type code") == 7)
          nodes.push_back(integerField(f[i + 1], in, "the node tag"));
    }
  }
}

void readDataset55(LineReader& in, UnvFile& u, std::vector<RawMode>& modes) {
  std::string line;
  for (int i = 0; i < 5; ++i) nextDataLine(in, line, "an ID line");
  const int header_line = in.lineNumber() + 1;
  nextDataLine(in, line, "record 6");
  const auto r6 = splitWhitespace(line);
  if (r6.size() != 6)
    in.fail(
        "expected record 6: model type, analysis type, data characteristic, specific type, data type, values per node");
  const long analysis = integerField(r6[1], in, "the analysis type"),
             characteristic = integerField(r6[2], in, "the data characteristic");
  const long data_type = integerField(r6[4], in, "the data type"),
             per_node = integerField(r6[5], in, "the values per node");
  if (!isRealModeSet(analysis, characteristic, data_type) || per_node < 3) {
    ++u.skipped_result_sets;
    return skipToDelimiter(in, line);
  }
  nextDataLine(in, line, "record 7");
  const auto r7 = splitWhitespace(line);
  if (r7.size() < 4) in.fail("expected record 7: integer count, real count, load case, mode number");
  const long n_real = integerField(r7[1], in, "the number of reals");
  if (n_real < 1 || n_real > 1000)
    in.fail(fmt::format("expected 1 to 1000 reals in record 8 (frequency first), got {}", n_real));
  RawMode mode{integerField(r7[3], in, "the mode number"), 0, 0, {}, header_line};
  std::vector<double> reals;
  readValues(in, line, static_cast<size_t>(n_real), reals);
  mode.frequency = reals.at(0);
  mode.modal_mass = reals.size() > 1 ? reals[1] : 0;
  readNodalData(in, line, static_cast<size_t>(per_node), mode);
  modes.push_back(std::move(mode));
}

void readDataset2414(LineReader& in, UnvFile& u, std::vector<RawMode>& modes) {
  std::string line;
  const int header_line = in.lineNumber() + 1;
  nextDataLine(in, line, "record 1 (label)");
  nextDataLine(in, line, "record 2 (name)");
  nextDataLine(in, line, "record 3 (dataset location)");
  const long location = integerField(trimmed(line), in, "the dataset location");
  for (int i = 0; i < 5; ++i) nextDataLine(in, line, "an ID line");
  nextDataLine(in, line, "record 9");
  const auto r9 = splitWhitespace(line);
  if (r9.size() != 6)
    in.fail("expected record 9: model type, analysis type, data characteristic, result type, data type, values");
  const long analysis = integerField(r9[1], in, "the analysis type"),
             characteristic = integerField(r9[2], in, "the data characteristic");
  const long result = integerField(r9[3], in, "the result type"), data_type = integerField(r9[4], in, "the data type");
  const long per_node = integerField(r9[5], in, "the number of data values");
  if (location != 1 || result != 8 || !isRealModeSet(analysis, characteristic, data_type) || per_node < 3) {
    ++u.skipped_result_sets;
    return skipToDelimiter(in, line);
  }
  std::vector<long> ints;
  for (int r = 0; r < 2; ++r) {
    nextDataLine(in, line, "records 10 and 11");
    for (const auto& s : splitWhitespace(line)) ints.push_back(integerField(s, in, "an integer of records 10-11"));
  }
  if (ints.size() < 6) in.fail("expected 8 integers in record 10 (mode number in field 6)");
  std::vector<double> reals;
  readValues(in, line, 12, reals);
  RawMode mode{ints[5], reals[1], reals[3], {}, header_line};
  readNodalData(in, line, static_cast<size_t>(per_node), mode);
  modes.push_back(std::move(mode));
}

}  // namespace

UnvFile readUnv(const std::filesystem::path& file) {
  UnvFile u;
  std::unordered_map<long, int> index;
  std::vector<RawElement> elements;
  std::vector<RawMode> modes;
  std::map<std::string, std::vector<long>> groups;
  LineReader in(file);
  std::string line;
  while (in.next(line)) {
    if (trimmed(line).empty()) continue;
    if (!isDelimiter(line)) in.fail("expected \"    -1\" opening a dataset");
    if (!in.next(line)) in.fail("the file ends after \"-1\"; expected a dataset number");
    const auto id_text = trimmed(line.substr(0, std::min<size_t>(6, line.size())));
    long id = 0;
    if (!parseInteger(id_text, id)) in.fail(fmt::format("expected a dataset number, got \"{}\"", trimmed(line)));
    if (line.size() > 6 && std::toupper(static_cast<unsigned char>(line[6])) == 'B')
      in.fail(fmt::format("dataset {} is binary; only ASCII universal files are supported", id));
    if (id == 2411) {
      readNodes(in, u, index);
    } else if (id == 2412) {
      readElements(in, u, elements);
    } else if (id == 2467 || id == 2477 || id == 2452 || id == 2435) {  // permanent groups (same layout)
      readGroups(in, groups);
    } else if (id == 55) {
      readDataset55(in, u, modes);
    } else if (id == 2414) {
      readDataset2414(in, u, modes);
    } else {
      ++u.other_datasets;
      skipToDelimiter(in, line);
    }
  }
  const std::string name = file.string();
  for (const auto& e : elements) {
    std::vector<int> n;
    for (long label : e.nodes) {
      const auto it = index.find(label);
      if (it == index.end())
        throw InputError(name, fmt::format("line {}", e.line),
                         fmt::format("element {} refers to node {}, which is not defined", e.label, label));
      n.push_back(it->second);
    }
    Element el;
    if (e.descriptor == 111) {
      el = tetraAsWedge(n[0], n[1], n[2], n[3]);
    } else {
      el.type = e.descriptor == 115 ? ElementType::Hex8 : ElementType::Wedge6;
      for (size_t a = 0; a < n.size(); ++a) el.nodes[a] = n[a];
    }
    u.mesh.elements.push_back(el);
  }
  if (u.mesh.elements.empty()) throw InputError(name, "", "no supported elements (2412 types 111, 112, 115) found");
  u.reoriented = orientElements(u.mesh);
  checkMesh(u.mesh, name);
  for (const auto& [group, labels] : groups) {
    if (labels.empty()) continue;  // element-only groups
    auto& set = u.mesh.node_sets[group];
    for (long label : labels) {
      const auto it = index.find(label);
      if (it == index.end()) throw InputError(name, "group " + group, fmt::format("node {} is not defined", label));
      set.push_back(it->second);
    }
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
  std::stable_sort(modes.begin(), modes.end(),
                   [](const RawMode& a, const RawMode& b) { return a.mode_number < b.mode_number; });
  // A mode given twice (as 55 and as 2414): the first one counts.
  const auto before = modes.size();
  modes.erase(std::unique(modes.begin(), modes.end(),
                          [](const RawMode& a, const RawMode& b) { return a.mode_number == b.mode_number; }),
              modes.end());
  u.skipped_result_sets += static_cast<int>(before - modes.size());
  u.modes = Eigen::MatrixXd::Zero(u.mesh.dofCount(), static_cast<Eigen::Index>(modes.size()));
  u.frequencies_hz.resize(static_cast<Eigen::Index>(modes.size()));
  for (size_t i = 0; i < modes.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    u.frequencies_hz[c] = modes[i].frequency;
    u.modal_mass.push_back(modes[i].modal_mass);
    for (const auto& [label, v] : modes[i].values) {
      const auto it = index.find(label);
      if (it == index.end())
        throw InputError(
            name, fmt::format("line {}", modes[i].line),
            fmt::format("mode {} has a value at node {}, which is not defined", modes[i].mode_number, label));
      u.modes.block<3, 1>(3 * it->second, c) = v;
    }
  }
  return u;
}

}  // namespace railflex::fe::io
