// .rfmodal (HDF5) files, structure-aware: a valid file of a small revolved body (6 hex8 around the axle,
// 3 modes with stress modes and an interface point) is written once; each input is a list of edits of it
// (a dataset replaced by one of another rank, size and content, a dataset removed, a numeric or string
// attribute set) applied with HDF5, and the edited file goes through readRfmodal and the conversion the
// engine and the Campbell diagram make of it. Mutating the HDF5 bytes themselves would test HDF5's own
// parser, not RailFlex's reader.
#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/engine/modal_body.h"
#include "core/fe/revolve.h"
#include "core/fe/rfmodal.h"
#include "support.h"

namespace {

using namespace railflex;

fe::ModalBody baseBody() {
  auto plane = fe::rectanglePlaneMesh(-0.1, 0.1, 0.05, 0.1, 1, 1);
  plane.node_sets["journal"] = {0, 2};
  plane.profile_nodes = {{2, 3}};
  fe::RevolveOptions options;
  options.d_alpha = 2.0 * 3.14159265358979323846 / 6.0;
  fe::ModalBody b;
  b.mesh = fe::revolve(plane, options);
  const int n = b.mesh.nodeCount(), modes = 3;
  b.lumped_mass = Eigen::VectorXd::Constant(n, 2.0);
  b.H.resize(3 * n, modes);
  for (int i = 0; i < 3 * n; ++i)
    for (int m = 0; m < modes; ++m) b.H(i, m) = 0.01 * std::sin(1.0 + i * (m + 1));
  b.frequencies_hz = Eigen::Vector3d(110.0, 250.0, 480.0);
  b.damping_ratio = Eigen::Vector3d::Constant(0.01);
  for (int m = 0; m < modes; ++m)
    b.stress_modes.push_back(Eigen::Matrix<double, Eigen::Dynamic, 6>::Constant(n, 6, 1e6));
  b.interface_sets = {"journal"};
  b.interface_points = {Eigen::Vector3d(0.0, -0.1, 0.0)};
  b.static_correction = "tread";
  b.correction_vectors = 1;
  fe::computeInvariants(b);
  return b;
}

// Bytes of the input, taken from the front; zeros once it runs out.
struct Input {
  const uint8_t* p;
  size_t n;
  bool empty() const { return n == 0; }
  uint8_t byte() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  uint32_t u32() { return byte() | (uint32_t(byte()) << 8) | (uint32_t(byte()) << 16) | (uint32_t(byte()) << 24); }
  double number() {
    static constexpr std::array<double, 12> kSpecial = {0.0,
                                                        1.0,
                                                        -1.0,
                                                        0.5,
                                                        8.0,
                                                        6.0,
                                                        1e300,
                                                        -1e300,
                                                        1e-300,
                                                        std::numeric_limits<double>::quiet_NaN(),
                                                        std::numeric_limits<double>::infinity(),
                                                        2147483648.0};
    const uint8_t b = byte();
    if (b < 192) return static_cast<double>(static_cast<int>(b) - 64) * 0.25;
    return kSpecial[b % kSpecial.size()];
  }
  int integer() {
    const uint8_t b = byte();
    if (b < 200) return static_cast<int>(b) - 8;
    static constexpr std::array<int, 6> kSpecial = {
        -1, std::numeric_limits<int>::max(), std::numeric_limits<int>::min(), 1 << 20, 23, 24};
    return kSpecial[b % kSpecial.size()];
  }
};

struct DatasetSpec {
  const char* name;
  bool integer;
};
constexpr std::array<DatasetSpec, 17> kDatasets = {{{"mesh/nodes", false},
                                                    {"mesh/elements", true},
                                                    {"mesh/element_node_count", true},
                                                    {"mesh/lumped_mass", false},
                                                    {"mesh/node_sets/journal", true},
                                                    {"mesh/revolved/section", true},
                                                    {"mesh/revolved/plane_node", true},
                                                    {"mesh/revolved/predecessor", true},
                                                    {"mesh/revolved/profile_nodes_2d", true},
                                                    {"mesh/revolved/profile_sizes", true},
                                                    {"modes/H", false},
                                                    {"modes/frequencies", false},
                                                    {"modes/damping_ratio", false},
                                                    {"modes/stress", false},
                                                    {"modes/interface/journal", false},
                                                    {"invariants/centre_of_mass", false},
                                                    {"invariants/inertia", false}}};
constexpr std::array<std::array<const char*, 2>, 7> kNumberAttributes = {{{"/", "version"},
                                                                          {"mesh/revolved", "d_alpha"},
                                                                          {"mesh/revolved", "section_count"},
                                                                          {"modes", "correction_vectors"},
                                                                          {"invariants", "mass"},
                                                                          {"/", "format"},
                                                                          {"modes", "static_correction"}}};

void setNumberAttribute(hid_t file, const char* object, const char* name, double value) {
  const hid_t obj = H5Oopen(file, object, H5P_DEFAULT);
  if (obj < 0) return;
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(attr);
  }
  H5Sclose(space);
  H5Oclose(obj);
}

void setStringAttribute(hid_t file, const char* object, const char* name, const std::string& value) {
  const hid_t obj = H5Oopen(file, object, H5P_DEFAULT);
  if (obj < 0) return;
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    std::string padded = value.empty() ? std::string(1, '\0') : value;
    H5Awrite(attr, type, padded.data());
    H5Aclose(attr);
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Oclose(obj);
}

// Replaces the dataset with one of rank 0-3 whose dimensions come from the input (up to 2^32 - 1 each:
// absurd sizes are written as a header only, HDF5 allocates nothing before a write).
void replaceDataset(hid_t file, const DatasetSpec& spec, Input& in) {
  if (H5Lexists(file, spec.name, H5P_DEFAULT) > 0) H5Ldelete(file, spec.name, H5P_DEFAULT);
  const int rank = in.byte() % 4;
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  double total = 1;
  for (auto& d : dims) {
    const uint8_t b = in.byte();
    d = b < 240 ? b % 40 : in.u32();
    total *= static_cast<double>(d);
  }
  const hid_t space = rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims.data(), nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t type = spec.integer ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
  const hid_t set = H5Dcreate2(file, spec.name, type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (set >= 0 && total <= 4096) {
    const auto n = static_cast<size_t>(total);
    if (spec.integer) {
      std::vector<int> v(n);
      for (auto& x : v) x = in.integer();
      H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    } else {
      std::vector<double> v(n);
      for (auto& x : v) x = in.number();
      H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
  }
  if (set >= 0) H5Dclose(set);
  H5Pclose(lcpl);
  H5Sclose(space);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto base = [] {
    const auto path = fuzz::scratchDir() / "base.rfmodal";
    fe::writeRfmodal(path, baseBody());
    return path;
  }();
  const auto path = fuzz::scratchDir() / "edited.rfmodal";
  std::filesystem::copy_file(base, path, std::filesystem::copy_options::overwrite_existing);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return 0;
  Input in{data, size};
  for (int edits = 0; !in.empty() && edits < 16; ++edits) {
    const uint8_t op = in.byte() % 4;
    if (op == 0) {
      replaceDataset(file, kDatasets[in.byte() % kDatasets.size()], in);
    } else if (op == 1) {
      const char* name = kDatasets[in.byte() % kDatasets.size()].name;
      if (H5Lexists(file, name, H5P_DEFAULT) > 0) H5Ldelete(file, name, H5P_DEFAULT);
    } else if (op == 2) {
      const auto& a = kNumberAttributes[in.byte() % kNumberAttributes.size()];
      setNumberAttribute(file, a[0], a[1], in.number());
    } else {
      const auto& a = kNumberAttributes[in.byte() % kNumberAttributes.size()];
      std::string value;
      for (int k = in.byte() % 24; k > 0; --k) value += static_cast<char>(in.byte());
      setStringAttribute(file, a[0], a[1], value);
    }
  }
  H5Fclose(file);
  return fuzz::guarded([&] {
    const auto body = fe::readRfmodal(path);
    (void)engine::elasticBodyData(body);
    (void)engine::circumferentialSections(body.mesh);
  });
}
