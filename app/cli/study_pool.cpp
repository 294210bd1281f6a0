#include "app/cli/study_pool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <thread>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/study/study_folder.h"

extern char** environ;

namespace railflex::cli {
namespace {

std::atomic<int> g_stop_signal{0};
extern "C" void onStopSignal(int signal) {
  g_stop_signal.store(signal);
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string clockText(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

// Installs the handler without SA_RESTART, so that waitpid returns at the signal; restores on destruction.
struct StopSignals {
  struct sigaction old_int {
  }, old_term{};
  StopSignals() {
    g_stop_signal.store(0);
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    sigaction(SIGINT, &action, &old_int);
    sigaction(SIGTERM, &action, &old_term);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

pid_t spawnTask(const std::filesystem::path& program, const std::filesystem::path& dir, size_t index) {
  const std::filesystem::path folder = study::runFolder(dir, index);
  const std::string log = (folder / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const std::string program_text = program.string(), dir_text = dir.string(), index_text = std::to_string(index);
  std::vector<char*> argv = {const_cast<char*>(program_text.c_str()),
                             const_cast<char*>("study"),
                             const_cast<char*>("task"),
                             const_cast<char*>(dir_text.c_str()),
                             const_cast<char*>(index_text.c_str()),
                             const_cast<char*>("--quiet"),
                             nullptr};
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program_text.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0)
    throw SystemError(fmt::format("cannot start {} for run {}: {}", program_text, index, std::strerror(error)));
  return pid;
}

// A fork of this (single-threaded) process that runs the task in place.
pid_t forkTask(const std::filesystem::path& dir, size_t index, const std::function<int(size_t)>& task) {
  const std::string log = (study::runFolder(dir, index) / "log.txt").string();
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw SystemError(fmt::format("cannot start run {}: fork: {}", index, std::strerror(errno)));
  if (pid > 0) return pid;
  // The child: the pool's signal handling off, output to the run's log.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const int null = ::open("/dev/null", O_RDONLY);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (null < 0 || out < 0) _exit(1);
  dup2(null, STDIN_FILENO), dup2(out, STDOUT_FILENO), dup2(out, STDERR_FILENO);
  ::close(null), ::close(out);
  int code = 1;
  try {
    code = task(index);
  } catch (...) {
    code = 1;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(code);  // not exit(): the parent's static objects and atexit handlers are the parent's
}

}  // namespace

int threadCount() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("Threads:", 0) == 0) return std::atoi(line.c_str() + 8);
  return 0;
}

std::filesystem::path selfProgram() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw SystemError("cannot find this program's path (/proc/self/exe): " + ec.message());
  return path;
}

PoolOutcome runPool(const std::filesystem::path& program, const std::filesystem::path& dir,
                    const std::vector<size_t>& indices, int jobs, bool progress, const std::function<int(size_t)>& task,
                    int load_threads) {
  const StopSignals signals;
  PoolOutcome outcome;
  const int threads = threadCount();
  outcome.forked = task && threads > 0 && threads <= std::max(1, load_threads);
  const auto start = Clock::now();
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;
  size_t next = 0;
  double launch = 0;
  auto report = [&] {
    if (!progress) return;
    const size_t done = outcome.runs.size() - outcome.failed;
    const size_t remaining = indices.size() - next;
    std::string eta = "--";
    if (!outcome.runs.empty()) {
      const double per_run = secondsSince(start) / static_cast<double>(outcome.runs.size());
      eta = clockText(per_run * static_cast<double>(remaining + running.size()));
    }
    fmt::print(stderr, "study: {} done, {} running, {} failed, {} remaining of {} (elapsed {}, ETA {})\n", done,
               running.size(), outcome.failed, remaining, indices.size(), clockText(secondsSince(start)), eta);
  };
  auto stopping = [] { return g_stop_signal.load() != 0; };
  constexpr double kKillAfter = 10;  // [s] from the stop request
  Clock::time_point stop_time;
  bool killed = false;

  while ((next < indices.size() && !stopping()) || !running.empty()) {
    bool started = false;
    while (next < indices.size() && static_cast<int>(running.size()) < jobs && !stopping()) {
      const auto t0 = Clock::now();
      const size_t index = indices[next];
      const pid_t pid = outcome.forked ? forkTask(dir, index, task) : spawnTask(program, dir, index);
      running[pid] = {index, t0};
      ++next;
      launch += secondsSince(t0);
      started = true;
    }
    if (started) report();
    if (stopping() && !outcome.interrupted) {
      outcome.interrupted = true;
      if (progress)
        fmt::print(stderr, "study: interrupted, stopping {} run(s); finished runs are kept\n", running.size());
      for (const auto& [pid, run] : running) kill(pid, SIGINT);  // each keeps its results, marked cancelled
      stop_time = Clock::now();
    }
    int status = 0;
    pid_t pid = 0;
    if (!outcome.interrupted) {
      pid = waitpid(-1, &status, 0);
    } else {  // the stopped children get kKillAfter to end, then they are killed
      pid = waitpid(-1, &status, WNOHANG);
      if (pid == 0) {
        if (!killed && secondsSince(stop_time) > kKillAfter) {
          if (progress)
            fmt::print(stderr, "study: {} run(s) did not stop within {} s: killed\n", running.size(), kKillAfter);
          for (const auto& [child, run] : running) kill(child, SIGKILL);
          killed = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
    }
    if (pid < 0) {
      if (errno == EINTR) continue;  // a stop signal: handled at the top
      break;                         // no children left
    }
    const auto t0 = Clock::now();
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    PoolRun run;
    run.index = it->second.first;
    run.wall_seconds = std::chrono::duration<double>(t0 - it->second.second).count();
    if (WIFEXITED(status))
      run.exit_code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
      run.signal = WTERMSIG(status);
    running.erase(it);
    const bool ok = run.exit_code == 0;
    if (!ok) {
      ++outcome.failed;
      if (progress) {
        std::string message;
        const std::string state = study::runStatus(dir, run.index, &message);
        fmt::print(stderr, "study: run {} {} ({}{}), log: {}\n", run.index,
                   run.signal ? fmt::format("killed by signal {}", run.signal) : state,
                   run.signal ? "" : fmt::format("exit code {}", run.exit_code), message.empty() ? "" : ": " + message,
                   (study::runFolder(dir, run.index) / "log.txt").string());
      }
    }
    outcome.runs.push_back(run);
    launch += secondsSince(t0);
    report();
  }
  outcome.wall_seconds = secondsSince(start);
  outcome.launch_seconds = launch;
  return outcome;
}

}  // namespace railflex::cli
