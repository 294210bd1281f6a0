#include "core/fe/rfmodal.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <hdf5.h>
#include <Eigen/Geometry>

#include "core/base/error.h"

namespace railflex::fe {
namespace {

constexpr const char* kFormat = "railflex-modal";
constexpr int kVersion = 1;

// RAII handle of an HDF5 object.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw SystemError("HDF5 write failed: " + what);
}

Handle group(hid_t parent, const char* name) {
  Handle g(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) throw SystemError(fmt::format("HDF5: cannot create group {}", name));
  return g;
}

template <class T>
hid_t nativeType() {
  if constexpr (std::is_same_v<T, double>)
    return H5T_NATIVE_DOUBLE;
  else
    return H5T_NATIVE_INT;
}

// Row-major dataset of dims (d0[, d1[, d2]]).
template <class T>
void writeArray(hid_t parent, const std::string& name, const T* data, std::vector<hsize_t> dims) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle set(H5Dcreate2(parent, name.c_str(), nativeType<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw SystemError("HDF5: cannot create dataset " + name);
  check(H5Dwrite(set, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

void writeVector(hid_t parent, const std::string& name, const Eigen::VectorXd& v) {
  writeArray(parent, name, v.data(), {static_cast<hsize_t>(v.size())});
}
void writeInts(hid_t parent, const std::string& name, const std::vector<int>& v) {
  const int dummy = 0;
  writeArray(parent, name, v.empty() ? &dummy : v.data(), {static_cast<hsize_t>(v.size())});
}
// Matrix stored row-major with dims rows x cols.
void writeMatrix(hid_t parent, const std::string& name, const Eigen::MatrixXd& m) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  writeArray(parent, name, r.data(), {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())});
}

void writeStringAttr(hid_t obj, const char* name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, std::max<size_t>(1, value.size()));
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(H5Awrite(attr, type, value.empty() ? "" : value.c_str()), name);
}
void writeNumberAttr(hid_t obj, const char* name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), name);
}

// Reading.
struct Reader {
  std::string file;
  hid_t root;
  std::vector<hsize_t> dims(const std::string& name) const {
    if (H5Lexists(root, name.c_str(), H5P_DEFAULT) <= 0) throw InputError(file, name, "missing dataset");
    Handle set(H5Dopen2(root, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.ok()) throw InputError(file, name, "expected a dataset");
    Handle space(H5Dget_space(set), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 0) throw InputError(file, name, "unreadable dataset");
    std::vector<hsize_t> d(static_cast<size_t>(rank));
    H5Sget_simple_extent_dims(space, d.data(), nullptr);
    return d;
  }
  // The values, after checking that the file holds them: a dataset's dimensions are only a header, and
  // one that claims more values than the file stores (a damaged or hostile file) is refused before any
  // memory is taken for it.
  template <class T>
  std::vector<T> read(const std::string& name) const {
    const auto d = dims(name);
    size_t n = 1;
    for (auto x : d) {
      if (x != 0 && n > kMaxValues / x)
        throw InputError(file, name, fmt::format("dimensions {} are beyond any modal model", fmt::join(d, " x ")));
      n *= x;
    }
    Handle set(H5Dopen2(root, name.c_str(), H5P_DEFAULT), H5Dclose);
    Handle plist(H5Dget_create_plist(set), H5Pclose);
    const bool filtered = plist.ok() && H5Pget_nfilters(plist) > 0;
    const hsize_t stored = H5Dget_storage_size(set);
    if (n > 0 && !filtered && stored < n * sizeof(T))
      throw InputError(file, name,
                       fmt::format("dimensions {} need {} bytes, the file holds {} for this dataset",
                                   fmt::join(d, " x "), n * sizeof(T), stored));
    std::vector<T> v(n);
    if (n > 0 && H5Dread(set, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      throw InputError(file, name, "unreadable dataset");
    return v;
  }
  Eigen::MatrixXd matrix(const std::string& name) const {
    const auto d = dims(name);
    if (d.size() != 2) throw InputError(file, name, "expected a 2-D dataset");
    const auto v = read<double>(name);
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        v.data(), static_cast<Eigen::Index>(d[0]), static_cast<Eigen::Index>(d[1]));
  }
  Eigen::VectorXd vector(const std::string& name) const {
    const auto v = read<double>(name);
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  // A dataset of `expected` dimensions (a 1-D one of that many values when expected has one entry).
  void requireDims(const std::string& name, const std::vector<hsize_t>& expected, const char* what) const {
    const auto d = dims(name);
    if (d != expected)
      throw InputError(file, name,
                       fmt::format("expected {} ({}), got {}", fmt::join(expected, " x "), what,
                                   d.empty() ? std::string("a scalar") : fmt::format("{}", fmt::join(d, " x "))));
  }
  void requireFinite(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& m) const {
    if (!m.allFinite()) throw InputError(file, name, "expected finite numbers (the dataset holds NaN or infinity)");
  }
  // Every entry an index of [lo, count).
  void requireIndices(const std::string& name, const std::vector<int>& v, int lo, int count, const char* what) const {
    for (size_t i = 0; i < v.size(); ++i)
      if (v[i] < lo || v[i] >= count)
        throw InputError(file, name,
                         fmt::format("entry {} is {}: expected {} from {} to {}", i, v[i], what, lo, count - 1));
  }
  // 2^28 values (2 GiB of doubles): far above any reduced body (a fine wheelset mesh with 60 modes has
  // about 1e7), below what would exhaust memory.
  static constexpr size_t kMaxValues = size_t{1} << 28;
};

std::string readStringAttr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr), H5Tclose);
  const size_t n = H5Tget_size(type);
  std::string s(n, '\0');
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem, n);
  if (H5Aread(attr, mem, s.data()) < 0) return {};
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}
double readNumberAttr(hid_t obj, const char* name) {
  double v = 0;
  if (H5Aexists(obj, name) <= 0) return v;
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  H5Aread(attr, H5T_NATIVE_DOUBLE, &v);
  return v;
}

}  // namespace

void computeInvariants(ModalBody& b) {
  const auto& mesh = b.mesh;
  b.mass = b.lumped_mass.sum();
  b.centre_of_mass.setZero();
  for (int k = 0; k < mesh.nodeCount(); ++k) b.centre_of_mass += b.lumped_mass[k] * mesh.nodes[k];
  b.centre_of_mass /= b.mass;
  b.inertia.setZero();
  for (int k = 0; k < mesh.nodeCount(); ++k) {
    const Eigen::Vector3d r = mesh.nodes[k] - b.centre_of_mass;
    b.inertia += b.lumped_mass[k] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  const auto& rs = mesh.revolved;
  if (rs.predecessor.empty() || b.H.cols() == 0) {
    b.X_p.resize(0, 0);
    return;
  }
  const Eigen::Matrix3d dA = Eigen::AngleAxisd(rs.d_alpha, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const int m = static_cast<int>(b.H.cols());
  b.X_p = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd Hp(b.H.rows(), m);
  for (int k = 0; k < mesh.nodeCount(); ++k) {
    const int p = rs.predecessor[k];
    Hp.middleRows<3>(3 * k) = b.lumped_mass[k] * (dA * b.H.middleRows<3>(3 * p));
  }
  b.X_p.noalias() = b.H.transpose() * Hp;
}

void writeRfmodal(const std::filesystem::path& file, const ModalBody& b) {
  const auto tmp = file.string() + ".tmp";
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!f.ok()) throw SystemError("cannot create " + tmp);
    writeStringAttr(f, "format", kFormat);
    writeNumberAttr(f, "version", kVersion);
    writeStringAttr(f, "input_hash", b.input_hash);
    writeStringAttr(f, "provenance", b.provenance);
    const auto& mesh = b.mesh;
    const int N = mesh.nodeCount(), E = mesh.elementCount();
    {
      Handle g = group(f, "mesh");
      std::vector<double> xyz(3 * N);
      for (int k = 0; k < N; ++k)
        for (int d = 0; d < 3; ++d) xyz[3 * k + d] = mesh.nodes[k][d];
      writeArray(g, "nodes", xyz.data(), {static_cast<hsize_t>(N), 3});
      std::vector<int> conn(8 * E), types(E);
      for (int e = 0; e < E; ++e) {
        types[e] = mesh.elements[e].type == ElementType::Hex8 ? 8 : 6;
        for (int a = 0; a < 8; ++a) conn[8 * e + a] = mesh.elements[e].nodes[a];
      }
      writeArray(g, "elements", conn.data(), {static_cast<hsize_t>(E), 8});
      writeInts(g, "element_node_count", types);
      writeVector(g, "lumped_mass", b.lumped_mass);
      Handle sets = group(g, "node_sets");
      for (const auto& [name, ids] : mesh.node_sets) writeInts(sets, name, ids);
      const auto& rs = mesh.revolved;
      if (!rs.section.empty()) {
        Handle r = group(g, "revolved");
        writeNumberAttr(r, "d_alpha", rs.d_alpha);
        writeNumberAttr(r, "section_count", rs.section_count);
        writeInts(r, "section", rs.section);
        writeInts(r, "plane_node", rs.plane_node);
        writeInts(r, "predecessor", rs.predecessor);
        writeInts(r, "profile_nodes_2d", rs.profile_nodes_2d);
        writeInts(r, "profile_sizes", rs.profile_sizes);
      }
    }
    {
      Handle g = group(f, "modes");
      writeMatrix(g, "H", b.H.transpose());  // modes x DOFs: one mode is one contiguous row
      writeVector(g, "frequencies", b.frequencies_hz);
      writeVector(g, "damping_ratio", b.damping_ratio);
      if (!b.stress_modes.empty()) {
        std::vector<double> s(b.stress_modes.size() * N * 6);
        for (size_t i = 0; i < b.stress_modes.size(); ++i)
          for (int k = 0; k < N; ++k)
            for (int c = 0; c < 6; ++c) s[(i * N + k) * 6 + c] = b.stress_modes[i](k, c);
        writeArray(g, "stress", s.data(), {b.stress_modes.size(), static_cast<hsize_t>(N), 6});
      }
      Handle itf = group(g, "interface");
      for (size_t s = 0; s < b.interface_sets.size(); ++s) writeVector(itf, b.interface_sets[s], b.interface_points[s]);
      writeStringAttr(g, "static_correction", b.static_correction);
      writeNumberAttr(g, "correction_vectors", b.correction_vectors);
    }
    {
      Handle g = group(f, "invariants");
      writeNumberAttr(g, "mass", b.mass);
      writeVector(g, "centre_of_mass", b.centre_of_mass);
      writeMatrix(g, "inertia", b.inertia);
      if (b.X_p.size() > 0) writeMatrix(g, "X_p", b.X_p);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw SystemError(fmt::format("cannot rename {} to {}: {}", tmp, file.string(), ec.message()));
}

ModalBody readRfmodal(const std::filesystem::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string name = file.string();
  if (!std::filesystem::exists(file)) throw InputError(name, "", "file not found");
  Handle f(H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.ok()) throw InputError(name, "", "not an HDF5 file");
  if (readStringAttr(f, "format") != kFormat)
    throw InputError(name, "/ format", "expected the attribute format = \"railflex-modal\"");
  if (const double version = readNumberAttr(f, "version"); version != kVersion)  // as a number: 1e300 has no int
    throw InputError(name, "/ version", fmt::format("expected version {}, got {}", kVersion, version));
  Reader r{name, f};
  ModalBody b;
  b.input_hash = readStringAttr(f, "input_hash");
  b.provenance = readStringAttr(f, "provenance");
  const auto node_dims = r.dims("mesh/nodes");
  if (node_dims.size() != 2 || node_dims[1] != 3 || node_dims[0] == 0 ||
      node_dims[0] > static_cast<hsize_t>(std::numeric_limits<int>::max() / 3))
    throw InputError(name, "mesh/nodes", "expected N x 3 node coordinates with N >= 1");
  const auto N = static_cast<hsize_t>(node_dims[0]);
  const int n_nodes = static_cast<int>(N);
  const auto xyz = r.matrix("mesh/nodes");
  r.requireFinite("mesh/nodes", xyz);
  for (int k = 0; k < xyz.rows(); ++k) b.mesh.nodes.emplace_back(xyz(k, 0), xyz(k, 1), xyz(k, 2));
  const auto types = r.read<int>("mesh/element_node_count");
  const auto E = static_cast<hsize_t>(types.size());
  r.requireDims("mesh/element_node_count", {E}, "one node count per element");
  r.requireDims("mesh/elements", {E, 8}, "8 node indices per element of mesh/element_node_count");
  const auto conn = r.read<int>("mesh/elements");
  for (size_t e = 0; e < types.size(); ++e) {
    if (types[e] != 8 && types[e] != 6)
      throw InputError(name, "mesh/element_node_count",
                       fmt::format("element {} has {} nodes: expected 8 (hex8) or 6 (wedge6)", e, types[e]));
    Element el;
    el.type = types[e] == 8 ? ElementType::Hex8 : ElementType::Wedge6;
    for (int a = 0; a < 8; ++a) {
      el.nodes[a] = conn[8 * e + a];
      const bool used = a < types[e];
      if (used ? el.nodes[a] < 0 || el.nodes[a] >= n_nodes : el.nodes[a] != -1)
        throw InputError(
            name, "mesh/elements",
            used ? fmt::format("element {} node {} is {}: expected a node index from 0 to {}", e, a + 1, el.nodes[a],
                               n_nodes - 1)
                 : fmt::format("element {} entry {} is {}: expected -1 (a wedge6 has 6 nodes)", e, a + 1, el.nodes[a]));
    }
    b.mesh.elements.push_back(el);
  }
  r.requireDims("mesh/lumped_mass", {N}, "one mass per node");
  b.lumped_mass = r.vector("mesh/lumped_mass");
  r.requireFinite("mesh/lumped_mass", b.lumped_mass);
  {
    Handle sets(H5Gopen2(f, "mesh/node_sets", H5P_DEFAULT), H5Gclose);
    hsize_t n = 0;
    if (sets.ok()) H5Gget_num_objs(sets, &n);
    for (hsize_t i = 0; i < n; ++i) {
      char buf[256];
      H5Gget_objname_by_idx(sets, i, buf, sizeof buf);
      const std::string set = std::string("mesh/node_sets/") + buf;
      if (r.dims(set).size() != 1) throw InputError(name, set, "expected a 1-D list of node indices");
      b.mesh.node_sets[buf] = r.read<int>(set);
      r.requireIndices(set, b.mesh.node_sets[buf], 0, n_nodes, "a node index");
    }
  }
  if (H5Lexists(f, "mesh/revolved", H5P_DEFAULT) > 0) {
    auto& rs = b.mesh.revolved;
    Handle g(H5Gopen2(f, "mesh/revolved", H5P_DEFAULT), H5Gclose);
    rs.d_alpha = readNumberAttr(g, "d_alpha");
    const double sections = readNumberAttr(g, "section_count");
    if (!(sections >= 1 && sections <= 1e6) || sections != std::floor(sections))
      throw InputError(name, "mesh/revolved section_count",
                       fmt::format("expected a whole number from 1 to 1e6, got {}", sections));
    rs.section_count = static_cast<int>(sections);
    if (!(rs.d_alpha > 0 && std::abs(rs.d_alpha * rs.section_count - 2 * std::numbers::pi) < 1e-6))
      throw InputError(name, "mesh/revolved d_alpha",
                       fmt::format("expected 2 pi / section_count = {}, got {}",
                                   2 * std::numbers::pi / rs.section_count, rs.d_alpha));
    for (const char* per_node : {"section", "plane_node", "predecessor"})
      r.requireDims(std::string("mesh/revolved/") + per_node, {N}, "one entry per node");
    rs.section = r.read<int>("mesh/revolved/section");
    r.requireIndices("mesh/revolved/section", rs.section, -1, rs.section_count, "a section index (-1 on the axis)");
    rs.plane_node = r.read<int>("mesh/revolved/plane_node");
    r.requireIndices("mesh/revolved/plane_node", rs.plane_node, 0, n_nodes, "a plane node index");
    rs.predecessor = r.read<int>("mesh/revolved/predecessor");
    r.requireIndices("mesh/revolved/predecessor", rs.predecessor, 0, n_nodes, "a node index");
    rs.profile_nodes_2d = r.read<int>("mesh/revolved/profile_nodes_2d");
    r.requireIndices("mesh/revolved/profile_nodes_2d", rs.profile_nodes_2d, 0, n_nodes, "a plane node index");
    rs.profile_sizes = r.read<int>("mesh/revolved/profile_sizes");
    long total = 0;
    for (int size : rs.profile_sizes) {
      if (size < 0)
        throw InputError(name, "mesh/revolved/profile_sizes", fmt::format("expected counts >= 0, got {}", size));
      total += size;
    }
    if (total != static_cast<long>(rs.profile_nodes_2d.size()))
      throw InputError(name, "mesh/revolved/profile_sizes",
                       fmt::format("the counts add up to {}, mesh/revolved/profile_nodes_2d has {} nodes", total,
                                   rs.profile_nodes_2d.size()));
  }
  const auto h_dims = r.dims("modes/H");
  if (h_dims.size() != 2 || h_dims[1] != 3 * N)
    throw InputError(name, "modes/H", fmt::format("expected modes x {} (3 values per node of mesh/nodes)", 3 * N));
  const hsize_t M = h_dims[0];
  b.H = r.matrix("modes/H").transpose();
  r.requireFinite("modes/H", b.H);
  r.requireDims("modes/frequencies", {M}, "one per mode of modes/H");
  b.frequencies_hz = r.vector("modes/frequencies");
  r.requireFinite("modes/frequencies", b.frequencies_hz);
  r.requireDims("modes/damping_ratio", {M}, "one per mode of modes/H");
  b.damping_ratio = r.vector("modes/damping_ratio");
  r.requireFinite("modes/damping_ratio", b.damping_ratio);
  if (H5Lexists(f, "modes/stress", H5P_DEFAULT) > 0) {
    r.requireDims("modes/stress", {M, N, 6}, "modes x nodes x 6 stress components");
    const auto s = r.read<double>("modes/stress");
    for (hsize_t i = 0; i < M; ++i) {
      Eigen::Matrix<double, Eigen::Dynamic, 6> m(n_nodes, 6);
      for (int k = 0; k < n_nodes; ++k)
        for (int c = 0; c < 6; ++c) m(k, c) = s[(static_cast<size_t>(i) * N + k) * 6 + c];
      r.requireFinite("modes/stress", m);
      b.stress_modes.push_back(m);
    }
  }
  {
    // Older files have neither attribute: no static correction.
    Handle g(H5Gopen2(f, "modes", H5P_DEFAULT), H5Gclose);
    const auto correction = readStringAttr(g, "static_correction");
    b.static_correction = correction.empty() ? "none" : correction;
    const double vectors = readNumberAttr(g, "correction_vectors");
    if (!(vectors >= 0 && vectors <= static_cast<double>(M)) || vectors != std::floor(vectors))
      throw InputError(name, "modes correction_vectors",
                       fmt::format("expected a whole number from 0 to the {} modes, got {}", M, vectors));
    b.correction_vectors = static_cast<int>(vectors);
  }
  {
    Handle itf(H5Gopen2(f, "modes/interface", H5P_DEFAULT), H5Gclose);
    hsize_t n = 0;
    if (itf.ok()) H5Gget_num_objs(itf, &n);
    for (hsize_t i = 0; i < n; ++i) {
      char buf[256];
      H5Gget_objname_by_idx(itf, i, buf, sizeof buf);
      const std::string point = std::string("modes/interface/") + buf;
      r.requireDims(point, {3}, "a point x y z");
      b.interface_sets.push_back(buf);
      b.interface_points.push_back(r.vector(point));
      r.requireFinite(point, b.interface_points.back());
    }
  }
  {
    Handle g(H5Gopen2(f, "invariants", H5P_DEFAULT), H5Gclose);
    b.mass = readNumberAttr(g, "mass");
  }
  r.requireDims("invariants/centre_of_mass", {3}, "a point x y z");
  b.centre_of_mass = r.vector("invariants/centre_of_mass");
  r.requireDims("invariants/inertia", {3, 3}, "the 3 x 3 inertia matrix");
  b.inertia = r.matrix("invariants/inertia");
  if (H5Lexists(f, "invariants/X_p", H5P_DEFAULT) > 0) {
    r.requireDims("invariants/X_p", {M, M}, "modes x modes");
    b.X_p = r.matrix("invariants/X_p");
  }
  if (!std::isfinite(b.mass) || !b.centre_of_mass.allFinite() || !b.inertia.allFinite() || !b.X_p.allFinite())
    throw InputError(name, "invariants", "expected finite numbers (mass, centre_of_mass, inertia, X_p)");
  return b;
}

std::string rfmodalInputHash(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return {};
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle f(H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.ok() || readStringAttr(f, "format") != kFormat) return {};
  return readStringAttr(f, "input_hash");
}

std::string hashText(const std::string& canonical) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : canonical) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string hashFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return hashText(bytes);
}

}  // namespace railflex::fe
