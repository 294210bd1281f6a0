#include "core/engine/recorder.h"

#include <hdf5.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "core/base/disk_room.h"
#include "core/base/error.h"
#include "core/base/version.h"
#include "core/base/writer_lock.h"
#include "core/engine/equilibrium.h"
#include "core/engine/model.h"
#include "core/wheelrail/rail_vehicle_system.h"

namespace railflex::engine {

namespace {
constexpr size_t kBufferSamples = 1024;  // one chunk: a flush per chunk of samples at most
constexpr hsize_t kChunk = 1024;
constexpr size_t kStatusLength = 16;
// File space a flush may take beyond its samples: per dataset a chunk-index node and an object header
// update, and a reserve for the final status so that a run stopped by a full disk can still say so.
constexpr std::uintmax_t kMetadataPerDataset = 4096;
constexpr std::uintmax_t kFinishReserve = 64 * 1024;

// errno is cleared before the HDF5 call so that what it says afterwards is that call's (a full disk:
// "No space left on device", the file size limit: "File too large").
void check(herr_t status, const char* what, const std::filesystem::path& file) {
  if (status >= 0) return;
  const int error = errno;
  throw SystemError(fmt::format("{}: HDF5 error in {}{}", file.string(), what,
                                error ? fmt::format(" ({})", std::strerror(error)) : std::string()));
}

std::string bytes(std::uintmax_t n) {
  return n >= 1024 * 1024 ? fmt::format("{:.1f} MiB", n / 1048576.0) : fmt::format("{:.0f} KiB", n / 1024.0);
}

struct StatField {
  const char* name;
  const char* unit;
};
// The static equilibrium the run started from (simulation.initial_state "equilibrium", EquilibriumReport).
constexpr StatField kEquilibriumStats[] = {
    {"unknowns", ""},      {"newton_iterations", ""}, {"evaluations", ""}, {"relaxation_time", "s"},
    {"track_updates", ""}, {"residual", ""},          {"seconds", "s"},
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
    {"newton_floor_accepts", ""},
    {"split_steps", ""},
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
          s.linear_solver_seconds,
          double(s.newton_floor_accepts),
          double(s.split_steps)};
}
}  // namespace

struct Recorder::Impl {
  std::filesystem::path file;
  std::unique_ptr<WriterLock> lock;  // declared first: released after the file is closed
  hid_t fid = -1;
  hid_t lcpl = -1;
  std::vector<hid_t> datasets;  // time first, then channels
  std::vector<hid_t> stats;
  hid_t status = -1, message = -1, wall = -1;
  std::vector<hid_t> track_stats;  // steps, solves, shifts, seconds
  std::vector<hid_t> equilibrium;  // kEquilibriumStats
  hid_t deformation_time = -1, deformation_origin = -1, deformation_q = -1;
  hsize_t track_dofs = 0;

  ~Impl() {
    for (hid_t d : datasets) H5Dclose(d);
    for (hid_t d : stats) H5Dclose(d);
    for (hid_t d : track_stats) H5Dclose(d);
    for (hid_t d : equilibrium) H5Dclose(d);
    for (hid_t d : {deformation_time, deformation_origin, deformation_q})
      if (d >= 0) H5Dclose(d);
    for (hid_t d : {status, message, wall})
      if (d >= 0) H5Dclose(d);
    if (lcpl >= 0) H5Pclose(lcpl);
    if (fid >= 0) H5Fclose(fid);
  }

  // Throws SystemError before a write of `needed` bytes that the disk or the file size limit has no room
  // for: nothing of it reaches the file, which stays as it was at the last flush.
  void ensureRoom(std::uintmax_t needed) const {
    const std::uintmax_t room = roomToGrow(lock->fd(), lock->fileSize());
    if (room >= needed + kFinishReserve) return;
    throw SystemError(fmt::format(
        "{}: the disk is full: {} left for this file (free space or the file size limit), the next write needs "
        "about {}; the run stops and the file keeps every sample up to its last flush",
        file.string(), bytes(room), bytes(needed + kFinishReserve)));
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

  // A growing matrix of rows of `columns` values (one row per sample).
  hid_t extendibleRows(const std::string& path, hsize_t columns, const std::string& unit,
                       const std::string& description) {
    const hsize_t dims[2] = {0, columns}, maxdims[2] = {H5S_UNLIMITED, columns}, chunk[2] = {1, columns};
    hid_t space = H5Screate_simple(2, dims, maxdims);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 2, chunk);
    H5Pset_deflate(dcpl, 4);
    hid_t d = H5Dcreate2(fid, path.c_str(), H5T_IEEE_F64LE, space, lcpl, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl), H5Sclose(space);
    if (d < 0) throw SystemError(fmt::format("{}: cannot create dataset {}", file.string(), path));
    textAttribute(d, "unit", unit);
    textAttribute(d, "description", description);
    return d;
  }

  void fixedArray(const std::string& path, const std::vector<double>& values, const std::string& description) {
    const hsize_t dims[1] = {values.size()};
    hid_t space = H5Screate_simple(1, dims, nullptr);
    hid_t d = H5Dcreate2(fid, path.c_str(), H5T_IEEE_F64LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Sclose(space);
    if (d < 0) throw SystemError(fmt::format("{}: cannot create dataset {}", file.string(), path));
    if (!values.empty())
      check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write", file);
    textAttribute(d, "description", description);
    H5Dclose(d);
  }

  void appendRow(hid_t d, hsize_t row, hsize_t columns, const double* values) {
    const hsize_t size[2] = {row + 1, columns}, offset[2] = {row, 0}, count[2] = {1, columns};
    check(H5Dset_extent(d, size), "dataset extension", file);
    hid_t filespace = H5Dget_space(d);
    const int rank = H5Sget_simple_extent_ndims(filespace);
    hid_t memspace = H5Screate_simple(rank, count, nullptr);
    H5Sselect_hyperslab(filespace, H5S_SELECT_SET, offset, nullptr, count, nullptr);
    errno = 0;
    const herr_t written = H5Dwrite(d, H5T_NATIVE_DOUBLE, memspace, filespace, H5P_DEFAULT, values);
    H5Sclose(memspace), H5Sclose(filespace);
    check(written, "the write of results", file);
  }

  // The elastic track's datasets (docs/results.md, "Track deformation").
  void createTrackDatasets(const wheelrail::TrackSetup& track) {
    for (const char* name : {"steps", "solves", "shifts", "seconds"})
      track_stats.push_back(scalar(std::string("/track_solver/") + name, std::string(name) == "seconds" ? "s" : ""));
    if (!(track.elastic_settings.deformation_interval > 0)) return;
    const auto& t = *track.elastic;
    track_dofs = static_cast<hsize_t>(t.dofs());
    deformation_time = extendible("/track_deformation/time", "s", "time of the deformation sample (a track step)");
    deformation_origin =
        extendible("/track_deformation/origin", "m", "route s of the section start x = 0 at the sample");
    deformation_q = extendibleRows("/track_deformation/q", track_dofs, "m, rad",
                                   "elastic track DOFs per sample (rows), numbered as the index datasets say");
    std::vector<double> node_x, sleeper_x;
    for (int i = 0; i < t.railNodes(); ++i) node_x.push_back(i * t.spec().element_length);
    for (int j = 0; j < t.spec().sleepers; ++j) sleeper_x.push_back(j * t.spec().sleeper_spacing);
    fixedArray("/track_deformation/node_x", node_x, "section x of the rail nodes [m]");
    fixedArray("/track_deformation/sleeper_x", sleeper_x, "section x of the sleepers [m]");
    const char* rails[] = {"left", "right"};
    const std::pair<const char*, track::RailDof> rail_dofs[] = {{"v", track::kRailV},
                                                                {"beta_v", track::kRailBetaV},
                                                                {"w", track::kRailW},
                                                                {"beta_w", track::kRailBetaW},
                                                                {"theta_x", track::kRailRoll}};
    for (int r = 0; r < 2; ++r)
      for (const auto& [name, dof] : rail_dofs) {
        std::vector<double> index;
        for (int i = 0; i < t.railNodes(); ++i) index.push_back(t.railDof(r, i, dof));
        fixedArray(fmt::format("/track_deformation/index/rail_{}_{}", rails[r], name), index,
                   "column of q per rail node (-1: constrained, zero)");
      }
    const std::pair<const char*, track::SleeperDof> sleeper_dofs[] = {
        {"z", track::kSleeperZ}, {"y", track::kSleeperY}, {"roll", track::kSleeperRoll}};
    for (const auto& [name, dof] : sleeper_dofs) {
      std::vector<double> index;
      for (int j = 0; j < t.spec().sleepers; ++j) index.push_back(t.sleeperDof(j, dof));
      fixedArray(fmt::format("/track_deformation/index/sleeper_{}", name), index, "column of q per sleeper");
    }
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
  impl_->lock = std::make_unique<WriterLock>(file);  // before the truncation: a second run stops here
  // Superblock version 2 (the 1.8 format), not 3: version 3, which SWMR writing needs, marks the file "open
  // for write" until it is closed, and h5dump, h5py and every plain reader refuse a killed run's file then.
  // A version 2 file flushed at each flush point opens in any reader as it is (docs/reliability.md). HDF5's
  // own flock is off so that readers can open the file while the run goes; the WriterLock keeps writers out.
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18);
  H5Pset_file_locking(fapl, false, true);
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
  // Where the scenario was read from: its relative paths (profiles, meshes, modal files) resolve against it
  // when the run is post-processed (railflex export --vtk).
  const std::string scenario_file =
      model.scenario().file.empty() ? std::string() : std::filesystem::absolute(model.scenario().file).string();
  if (!scenario_file.empty()) H5Dclose(impl_->fixedText("/run/scenario_file", scenario_file.size(), scenario_file));
  impl_->wall = impl_->scalar("/run/wall_seconds", "s");
  for (const auto& s : kStats) impl_->stats.push_back(impl_->scalar(std::string("/solver/") + s.name, s.unit));
  if (model.system().track().dynamics == wheelrail::TrackDynamics::Elastic)
    impl_->createTrackDatasets(model.system().track());
  H5Dclose(impl_->fixedText("/run/initial_state", 16, model.scenario().simulation.initial_state));
  if (model.scenario().simulation.initial_state == "equilibrium")
    for (const auto& s : kEquilibriumStats)
      impl_->equilibrium.push_back(impl_->scalar(std::string("/equilibrium/") + s.name, s.unit));

  flush();  // the file is complete (with status "running" and no samples) from the start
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
  // Every write of samples is flushed at once: between two flushes the file on disk is the complete file
  // of the last one, which is what a reader, or a kill, finds.
  if (buffered_ < kBufferSamples && !due) return;
  writeBuffer();
  writeStats(stats);
  impl_->writeScalar(impl_->wall, std::chrono::duration<double>(now - started_).count());
  flush();
}

void Recorder::writeBuffer() {
  if (buffered_ == 0) return;
  const size_t columns = impl_->datasets.size();
  const auto chunks = [](std::uintmax_t samples) { return (samples + kChunk - 1) / kChunk; };
  const std::uintmax_t new_chunks =
      chunks(static_cast<std::uintmax_t>(written_) + buffered_) - chunks(static_cast<std::uintmax_t>(written_));
  impl_->ensureRoom(columns * (new_chunks * kChunk * sizeof(double) + kMetadataPerDataset));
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
    errno = 0;
    const herr_t status = H5Dwrite(d, H5T_NATIVE_DOUBLE, memspace, filespace, H5P_DEFAULT, column.data());
    H5Sclose(filespace);
    if (status < 0) H5Sclose(memspace);
    check(status, "the write of results", impl_->file);
  }
  H5Sclose(memspace);
  written_ += static_cast<long>(buffered_);
  buffered_ = 0;
  buffer_.clear();
}

void Recorder::appendDeformation(const wheelrail::TrackDeformationSample& sample) {
  if (impl_->deformation_q < 0 || static_cast<hsize_t>(sample.q.size()) != impl_->track_dofs) return;
  const auto row = static_cast<hsize_t>(deformation_written_);
  impl_->ensureRoom((2 * kChunk + impl_->track_dofs) * sizeof(double) + 3 * kMetadataPerDataset);
  impl_->appendRow(impl_->deformation_time, row, 0, &sample.t);
  impl_->appendRow(impl_->deformation_origin, row, 0, &sample.origin);
  impl_->appendRow(impl_->deformation_q, row, impl_->track_dofs, sample.q.data());
  ++deformation_written_;
}

void Recorder::recordTrackStats(const wheelrail::ElasticTrackStats& stats) {
  if (impl_->track_stats.empty()) return;
  const double values[] = {double(stats.steps), double(stats.solves), double(stats.shifts), stats.seconds};
  for (size_t i = 0; i < impl_->track_stats.size(); ++i) impl_->writeScalar(impl_->track_stats[i], values[i]);
}

void Recorder::recordEquilibrium(const EquilibriumReport& r) {
  if (impl_->equilibrium.empty()) return;
  const double values[] = {double(r.unknowns), double(r.newton_iterations), double(r.evaluations),
                           r.relaxation_time,  double(r.track_updates),     r.residual,
                           r.seconds};
  for (size_t i = 0; i < impl_->equilibrium.size(); ++i) impl_->writeScalar(impl_->equilibrium[i], values[i]);
}

void Recorder::writeStats(const solver::SolverStats& stats) {
  const auto values = statValues(stats);
  for (size_t i = 0; i < values.size(); ++i) impl_->writeScalar(impl_->stats[i], values[i]);
}

void Recorder::flush() {
  errno = 0;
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

void Recorder::abandon(const std::string& message, const solver::SolverStats& stats, double wall_seconds) noexcept {
  buffer_.clear();
  buffered_ = 0;
  try {
    writeStats(stats);
    impl_->writeScalar(impl_->wall, wall_seconds);
    impl_->writeText(impl_->message, 512, message);
    impl_->writeText(impl_->status, kStatusLength, "failed");
    flush();
  } catch (const SystemError&) {
    // The file keeps status "running": what a reader finds is the file of the last flush.
  }
}

}  // namespace railflex::engine
