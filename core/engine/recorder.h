#pragma once
// Writes a run's results to HDF5 as the run goes. Layout (docs/results.md):
//   /time                         [s]  sample times
//   /<wheelset>/<channel>, /<wheelset>/contact/<side>/<channel>   one dataset per channel,
//                                      attributes "unit" and "description"
//   /run/status   "running" | "completed" | "cancelled" | "failed"   (a file left "running" by a
//                 process that is gone was killed: it holds everything up to its last flush)
//   /run/message, /run/program_version, /run/scenario (the scenario JSON it ran), /run/wall_seconds
//   /solver/<statistic>           integrator statistics, updated at every flush
//   /track_solver/<statistic>     elastic track: steps, solves, shifts, seconds (docs/track.md 9.5)
//   /run/initial_state            "equilibrium" | "given" (simulation.initial_state)
//   /equilibrium/<statistic>      the static equilibrium the run started from (docs/methods/equilibrium.md)
//   /track_deformation/...        elastic track: the DOF vector q per deformation sample with time and
//                                 section origin, and the index maps of rail nodes and sleepers (docs/results.md)
// The file (HDF5 superblock version 2) is complete on disk after every flush and locked against a
// second writer, so it opens in any HDF5 reader while the run goes on and after a kill or a full disk, with
// everything up to the last flush (docs/reliability.md).
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/solver/solver_stats.h"

namespace railflex::wheelrail {
struct TrackDeformationSample;
struct ElasticTrackStats;
}  // namespace railflex::wheelrail

namespace railflex::engine {

class Model;
struct EquilibriumReport;

class Recorder {
 public:
  // Creates (or replaces) `file`; throws SystemError when it cannot.
  Recorder(const std::filesystem::path& file, const Model& model, double flush_interval_seconds);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Buffers one sample; writes and flushes when the buffer is full or the flush interval passed.
  void append(double t, const Eigen::VectorXd& values, const solver::SolverStats& stats);
  // Writes buffered samples, statistics and status, and flushes the file.
  void finish(const std::string& status, const std::string& message, const solver::SolverStats& stats,
              double wall_seconds);
  // After a failure to write (a full disk): drops the buffered samples and marks the file "failed" with
  // `message` by writes in place only (they need no new space); never throws.
  void abandon(const std::string& message, const solver::SolverStats& stats, double wall_seconds) noexcept;
  long samples() const { return written_ + static_cast<long>(buffered_); }
  // Elastic track: one deformation sample (written at once; they are few), the track's statistics.
  void appendDeformation(const wheelrail::TrackDeformationSample& sample);
  void recordTrackStats(const wheelrail::ElasticTrackStats& stats);
  // The static equilibrium's statistics (written at once; a run with initial_state "given" has none).
  void recordEquilibrium(const EquilibriumReport& report);
  long deformationSamples() const { return deformation_written_; }

 private:
  void writeBuffer();
  void writeStats(const solver::SolverStats& stats);
  void flush();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<double> buffer_;  // row-major: samples x (1 + channels)
  size_t buffered_ = 0;
  long written_ = 0;
  long deformation_written_ = 0;
  double flush_interval_;
  std::chrono::steady_clock::time_point last_flush_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace railflex::engine
