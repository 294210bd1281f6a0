#include "core/engine/recorder.h"

#include <hdf5.h>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/base/version.h"
#include "core/engine/model.h"

namespace railflex::engine {

namespace {
constexpr size_t kBufferSamples = 256;
constexpr hsize_t kChunk = 1024;
constexpr size_t kStatusLength = 16;

void check(herr_t status, const char* what, const std::filesystem::path& file) {
  if (status < 0) throw SystemError(fmt::format("{}: HDF5 error in {}", file.string(), what));
}

struct StatField {
  const char* name;
  const char* unit;
};
constexpr StatField kStats[] = {
    {"steps", ""},
    {"rejected_steps", ""},
    {"newton_iterations", ""},
    {"newton_failures", ""},
    {"rhs_evaluations", ""},
    {"jacobian_evaluations", ""},
    {"factorizations", ""},
    {"last_step", "s"},
    {"rhs_seconds", "s"},
    {"solver_seconds", "s"},
    {"jacobian_rhs_evaluations", ""},
    {"jacobian_seconds", "s"},
    {"linear_solver_seconds", "s"},
};

std::vector<double> statValues(const solver::SolverStats& s) {
  return {double(s.steps),
          double(s.rejected_steps),
          double(s.newton_iterations),
          double(s.newton_failures),
          double(s.rhs_evaluations),
          double(s.jacobian_evaluations),
          double(s.factorizations),
          s.last_step,
          s.rhs_seconds,
          s.solver_seconds,
          double(s.jacobian_rhs_evaluations),
          s.jacobian_seconds,
          s.linear_solver_seconds};
}
}  // namespace

struct Recorder::Impl {
  std::filesystem::path file;
  hid_t fid = -1;
  hid_t lcpl = -1;
  std::vector<hid_t> datasets;  // time first, then channels
  std::vector<hid_t> stats;
  hid_t status = -1, message = -1, wall = -1;

  ~Impl() {
    for (hid_t d : datasets) H5Dclose(d);
    for (hid_t d : stats) H5Dclose(d);
    for (hid_t d : {status, message, wall})
      if (d >= 0) H5Dclose(d);
    if (lcpl >= 0) H5Pclose(lcpl);
    if (fid >= 0) H5Fclose(fid);
  }

  void textAttribute(hid_t obj, const char* name, const std::string& value) {
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::max<size_t>(1, value.size()));
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    check(H5Awrite(attr, type, value.data()), "attribute write", file);
    H5Aclose(attr), H5Sclose(space), H5Tclose(type);
  }

  hid_t extendible(const std::string& path, const std::string& unit, const std::string& description) {
    const hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {kChunk};
    hid_t space = H5Screate_simple(1, dims, maxdims);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 1, chunk);
    hid_t d = H5Dcreate2(fid, path.c_str(), H5T_IEEE_F64LE, space, lcpl, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl), H5Sclose(space);
    if (d < 0) throw SystemError(fmt::format("{}: cannot create dataset {}", file.string(), path));
    textAttribute(d, "unit", unit);
    textAttribute(d, "description", description);
    return d;
  }

  hid_t fixedText(const std::string& path, size_t length, const std::string& value) {
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, length);
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t d = H5Dcreate2(fid, path.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0) throw SystemError(fmt::format("{}: cannot create dataset {}", file.string(), path));
    writeText(d, length, value);
    H5Sclose(space), H5Tclose(type);
    return d;
  }

  void writeText(hid_t d, size_t length, const std::string& value) {
    std::string padded = value.substr(0, length);
    padded.resize(length, '\0');
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, length);
    check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data()), "text write", file);
    H5Tclose(type);
  }

  hid_t scalar(const std::string& path, const std::string& unit) {
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t d = H5Dcreate2(fid, path.c_str(), H5T_IEEE_F64LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Sclose(space);
    if (d < 0) throw SystemError(fmt::format("{}: cannot create dataset {}", file.string(), path));
    if (!unit.empty()) textAttribute(d, "unit", unit);
    writeScalar(d, 0.0);
    return d;
  }

  void writeScalar(hid_t d, double v) {
    check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v), "write", file);
  }
};

Recorder::Recorder(const std::filesystem::path& file, const Model& model, double flush_interval_seconds)
    : impl_(std::make_unique<Impl>()), flush_interval_(flush_interval_seconds) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by return codes
  impl_->file = file;
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  impl_->fid = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (impl_->fid < 0)
    throw SystemError(fmt::format("{}: cannot create the result file (folder missing or not writable)", file.string()));
  impl_->lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(impl_->lcpl, 1);

  auto& d = impl_->datasets;
  d.push_back(impl_->extendible("/time", "s", "simulated time of the sample"));
  for (const auto& c : model.channels()) d.push_back(impl_->extendible(c.path, c.unit, c.description));
  impl_->status = impl_->fixedText("/run/status", kStatusLength, "running");
  impl_->message = impl_->fixedText("/run/message", 512, "");
  H5Dclose(impl_->fixedText("/run/program_version", 32, kVersion));
  std::string list;
  for (const auto& c : model.channels()) list += c.path + "\n";
  H5Dclose(impl_->fixedText("/run/channels", list.size(), list));
  const std::string scenario = model.scenarioDocument().dump(2);
  H5Dclose(impl_->fixedText("/run/scenario", scenario.size(), scenario));
  impl_->wall = impl_->scalar("/run/wall_seconds", "s");
  for (const auto& s : kStats) impl_->stats.push_back(impl_->scalar(std::string("/solver/") + s.name, s.unit));

  check(H5Fstart_swmr_write(impl_->fid), "start of SWMR writing", file);
  buffer_.reserve(kBufferSamples * (1 + model.channels().size()));
  started_ = last_flush_ = std::chrono::steady_clock::now();
}

Recorder::~Recorder() = default;

void Recorder::append(double t, const Eigen::VectorXd& values, const solver::SolverStats& stats) {
  buffer_.push_back(t);
  buffer_.insert(buffer_.end(), values.data(), values.data() + values.size());
  ++buffered_;
  const auto now = std::chrono::steady_clock::now();
  const bool due = std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_;
  if (buffered_ >= kBufferSamples || due) writeBuffer();
  if (due) {
    writeStats(stats);
    impl_->writeScalar(impl_->wall, std::chrono::duration<double>(now - started_).count());
    flush();
  }
}

void Recorder::writeBuffer() {
  if (buffered_ == 0) return;
  const size_t columns = impl_->datasets.size();
  std::vector<double> column(buffered_);
  const hsize_t offset[1] = {static_cast<hsize_t>(written_)}, count[1] = {buffered_};
  const hsize_t newSize[1] = {static_cast<hsize_t>(written_) + buffered_};
  hid_t memspace = H5Screate_simple(1, count, nullptr);
  for (size_t c = 0; c < columns; ++c) {
    for (size_t i = 0; i < buffered_; ++i) column[i] = buffer_[i * columns + c];
    hid_t d = impl_->datasets[c];
    check(H5Dset_extent(d, newSize), "dataset extension", impl_->file);
    hid_t filespace = H5Dget_space(d);
    H5Sselect_hyperslab(filespace, H5S_SELECT_SET, offset, nullptr, count, nullptr);
    const herr_t status = H5Dwrite(d, H5T_NATIVE_DOUBLE, memspace, filespace, H5P_DEFAULT, column.data());
    H5Sclose(filespace);
    if (status < 0) {
      H5Sclose(memspace);
      throw SystemError(fmt::format("{}: cannot write results (disk full?)", impl_->file.string()));
    }
  }
  H5Sclose(memspace);
  written_ += static_cast<long>(buffered_);
  buffered_ = 0;
  buffer_.clear();
}

void Recorder::writeStats(const solver::SolverStats& stats) {
  const auto values = statValues(stats);
  for (size_t i = 0; i < values.size(); ++i) impl_->writeScalar(impl_->stats[i], values[i]);
}

void Recorder::flush() {
  check(H5Fflush(impl_->fid, H5F_SCOPE_GLOBAL), "flush", impl_->file);
  last_flush_ = std::chrono::steady_clock::now();
}

void Recorder::finish(const std::string& status, const std::string& message, const solver::SolverStats& stats,
                      double wall_seconds) {
  writeBuffer();
  writeStats(stats);
  impl_->writeScalar(impl_->wall, wall_seconds);
  impl_->writeText(impl_->message, 512, message);
  impl_->writeText(impl_->status, kStatusLength, status);
  flush();
}

}  // namespace railflex::engine
