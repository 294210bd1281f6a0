#pragma once
// The local pool of `railflex study run`: each variant runs as its own child process (`railflex study task DIR
// INDEX`, the command a cluster's job array runs too), at most `jobs` at a time, its output in its run folder's
// log.txt. A crash or a kill of one child is that variant's failure, never the study's. SIGINT / SIGTERM stop the
// children (they keep what they computed, marked not completed; one that has not ended 10 s later is killed)
// and the pool returns.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace railflex::cli {

struct PoolRun {
  size_t index = 0;
  int exit_code = -1;  // of the child; -1 killed by a signal
  int signal = 0;
  double wall_seconds = 0;  // from start to exit
};

struct PoolOutcome {
  std::vector<PoolRun> runs;  // the ones that ended, in the order they ended
  size_t failed = 0;
  bool interrupted = false;
  double wall_seconds = 0;
  double launch_seconds = 0;  // spent in the parent starting children and reaping them
  bool forked = false;        // the children were forks of this process (else program starts)
};

// Runs each of `indices` as a child process, its stdout and stderr into its run folder's log.txt. While this
// process has no more threads than `load_threads` (those its libraries start as they load: OpenBLAS's pool,
// which shuts itself down and restarts around a fork, pthread_atfork), a child is a fork() of it that calls
// `task(index)` and exits with its code: no program start (railflex loads ~200 shared libraries, ~0.3 s of
// CPU). With more threads (a fork copies only the calling one: a lock another held stays locked), or without
// `task`, the child executes `program study task DIR INDEX --quiet` instead.
// `progress` prints a line per change on stderr: done / running / failed / remaining and the ETA.
PoolOutcome runPool(const std::filesystem::path& program, const std::filesystem::path& dir,
                    const std::vector<size_t>& indices, int jobs, bool progress,
                    const std::function<int(size_t)>& task = {}, int load_threads = 1);

// The number of threads of this process (/proc/self/status), 0 if unknown.
int threadCount();

// This program's own path (/proc/self/exe).
std::filesystem::path selfProgram();

}  // namespace railflex::cli
