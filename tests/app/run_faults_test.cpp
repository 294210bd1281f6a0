// Results survive faults (issue 15 item 4): `railflex run` killed with SIGKILL, a disk that fills up (the
// file size limit of `ulimit -f`) and a second run on the same output path. Each leaves a result file that
// h5dump, a plain h5py.File and ResultFile open as it is, with every sample up to the last flush.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <span>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/model/scenario.h"
#include "core/results/result_file.h"
#include "test_support.h"

namespace fs = std::filesystem;
using railflex::testing::binaryDir;
using railflex::testing::scratchDir;
using railflex::testing::sourceDir;

namespace {

// The bogie example made long enough (about 5 s of wall time) to be killed or stopped in the middle,
// with a flush every 0.1 s.
fs::path longScenario(const fs::path& dir, double end_time = 40.0) {
  auto document = railflex::readJsonFile(sourceDir() / "examples" / "bogie.json");
  document["simulation"]["end_time"] = end_time;
  document["simulation"]["output_rate"] = 50.0;
  document["output"] = {{"file", "results.h5"}, {"flush_interval", 0.1}};
  const auto file = dir / (end_time == 40.0 ? "long.json" : "short.json");
  std::ofstream(file) << document.dump(1);
  return file;
}

// Starts `railflex run SCENARIO --out OUT --quiet` with stdout and stderr to `log`; `file_limit` > 0 sets
// RLIMIT_FSIZE in the child. SIGXFSZ keeps its default: the program must ignore it itself.
pid_t startRun(const fs::path& scenario, const fs::path& out, const fs::path& log, rlim_t file_limit = 0) {
  const std::string program = (binaryDir() / "bin" / "railflex").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (file_limit > 0) {
      const rlimit limit{file_limit, file_limit};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f) ::dup2(STDOUT_FILENO, STDERR_FILENO);
    ::execl(program.c_str(), program.c_str(), "run", scenario.c_str(), "--out", out.c_str(), "--quiet", nullptr);
    ::_exit(127);
  }
  return pid;
}

int exitCode(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Samples in the file as a reader finds it now (0 while the file is not there yet).
size_t samplesNow(const fs::path& file) {
  try {
    return railflex::results::ResultFile(file).read("/time").size();
  } catch (const std::exception&) {
    return 0;
  }
}

void waitForSamples(const fs::path& file, size_t samples) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (samplesNow(file) < samples && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(samplesNow(file), samples) << file;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs a shell command; its exit code and output (stdout and stderr).
std::pair<int, std::string> shell(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// The two readers that refused a killed run's file before (superblock 3 with its "open for write" flag).
void expectPlainReadersOpen(const fs::path& file, const std::string& status, size_t samples) {
  const auto dump = shell("h5dump -d /run/status " + file.string());
  EXPECT_EQ(dump.first, 0) << dump.second;
  EXPECT_NE(dump.second.find('"' + status + '"'), std::string::npos) << dump.second;
  // Debian's h5py is for Debian's python3 (not one that PATH may find first).
  const auto py = shell(
      "/usr/bin/python3 -c \"import h5py, sys; f = h5py.File(sys.argv[1]); "
      "print(len(f['/time']), f['/run/status'][()].decode())\" " +
      file.string());
  EXPECT_EQ(py.first, 0) << py.second;
  EXPECT_EQ(py.second, std::to_string(samples) + " " + status + "\n");
}

}  // namespace

TEST(RunFaults, AKilledRunLeavesAFileEveryReaderOpensWithItsSamples) {
  const auto dir = scratchDir();
  const auto result = dir / "out" / "results.h5";
  const pid_t pid = startRun(longScenario(dir), dir / "out", dir / "run.log");
  waitForSamples(result, 200);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  EXPECT_EQ(exitCode(pid), -SIGKILL);

  const railflex::results::ResultFile file(result);
  EXPECT_EQ(file.runInfo().status, "running");
  const auto time = file.read("/time");
  ASSERT_GE(time.size(), 200u);
  for (size_t i = 0; i < time.size(); ++i) ASSERT_DOUBLE_EQ(time[i], static_cast<double>(i) / 50.0) << i;
  // Every channel has every sample up to the last flush, bit for bit those of a run that was not killed.
  ASSERT_EQ(exitCode(startRun(longScenario(dir, 4.0), dir / "reference", dir / "reference.log")), 0);
  const railflex::results::ResultFile reference(dir / "reference" / "results.h5");
  ASSERT_EQ(reference.read("/time").size(), 201u);
  for (const auto& channel : file.channels()) {
    const auto values = file.read(channel.path);
    const auto expected = reference.read(channel.path);
    ASSERT_EQ(values.size(), time.size()) << channel.path;
    for (size_t i = 0; i < 200; ++i) ASSERT_EQ(values[i], expected[i]) << channel.path << " sample " << i;
  }
  expectPlainReadersOpen(result, "running", time.size());
}

// `ulimit -f` below what the complete file takes: refused before the file is created, with the estimate.
TEST(RunFaults, AFileSizeLimitBelowTheResultFileStopsTheRunBeforeItStarts) {
  const auto dir = scratchDir();
  const auto result = dir / "out" / "results.h5";
  constexpr rlim_t kLimit = 4 << 20;  // 4 MiB: the complete file takes about 5 MiB
  const pid_t pid = startRun(longScenario(dir), dir / "out", dir / "run.log", kLimit);
  EXPECT_EQ(exitCode(pid), 1);
  const auto log = slurp(dir / "run.log");
  EXPECT_NE(log.find(result.string() + ": the result file would take about 5 MiB"), std::string::npos) << log;
  EXPECT_NE(log.find("more than the 4 MiB its folder has"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(result));
}

namespace {
// Lowers the process's file size limit once the run has written `samples` samples: a disk that fills up
// while the run goes (the check before the run saw room enough).
class FillingDisk final : public railflex::engine::RunObserver {
 public:
  FillingDisk(fs::path file, size_t samples) : file_(std::move(file)), samples_(samples) {}
  void onSample(double, std::span<const double>) override {
    if (++seen_ != samples_) return;
    const auto size = static_cast<rlim_t>(fs::file_size(file_));
    rlimit limit{};
    ::getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = size + (64 << 10);  // 64 KiB more: less than the next flush needs
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }

 private:
  fs::path file_;
  size_t samples_, seen_ = 0;
};
}  // namespace

TEST(RunFaults, ADiskThatFillsDuringTheRunStopsItNamingTheFileAndKeepsAReadableFile) {
  const auto dir = scratchDir();
  const auto result = dir / "results.h5";
  auto document = railflex::readJsonFile(longScenario(dir));
  document["simulation"]["end_time"] = 10.0;
  document["output"]["flush_interval"] = 1e-3;  // a flush at every sample
  const auto model =
      railflex::engine::Model::finalize(railflex::model::scenarioFromJson(document, (dir / "long.json").string()));
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  FillingDisk observer(result, 100);
  std::string message;
  try {
    railflex::engine::runModel(*model, result, observer);
  } catch (const railflex::SystemError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(message.rfind(result.string() + ": the disk is full", 0), 0u) << message;

  const railflex::results::ResultFile file(result);
  const auto info = file.runInfo();
  EXPECT_EQ(info.status, "failed");
  EXPECT_NE(info.message.find("the disk is full"), std::string::npos) << info.message;
  const auto time = file.read("/time");
  EXPECT_GE(time.size(), 99u);
  EXPECT_LT(time.size(), 501u);
  EXPECT_EQ(file.read(file.channels().back().path).size(), time.size());
  expectPlainReadersOpen(result, "failed", time.size());
}

TEST(RunFaults, ASecondRunOnTheSameFileIsRefusedAndTheFirstGoesOn) {
  const auto dir = scratchDir();
  const auto scenario = longScenario(dir);
  const auto result = dir / "out" / "results.h5";
  const pid_t first = startRun(scenario, dir / "out", dir / "first.log");
  waitForSamples(result, 100);
  const pid_t second = startRun(scenario, dir / "out", dir / "second.log");
  EXPECT_EQ(exitCode(second), 1);
  const auto log = slurp(dir / "second.log");
  EXPECT_NE(log.find(result.string() + ": another run is writing this result file"), std::string::npos) << log;
  // The first run's file was not truncated: it still grows.
  const size_t before = samplesNow(result);
  EXPECT_GE(before, 100u);
  waitForSamples(result, before + 50);
  ::kill(first, SIGKILL);
  exitCode(first);
  // A killed run leaves no lock behind: the next run may write the file.
  EXPECT_EQ(exitCode(startRun(longScenario(dir, 0.2), dir / "out", dir / "third.log")), 0) << slurp(dir / "third.log");
  EXPECT_EQ(railflex::results::ResultFile(result).runInfo().status, "completed");
}

// Resource limits (issue 15 item 5): a result file larger than the disk is refused before it is created.
TEST(RunFaults, AnAbsurdOutputRateIsRefusedBeforeTheRun) {
  const auto dir = scratchDir();
  auto document = railflex::readJsonFile(longScenario(dir));
  document["simulation"]["output_rate"] = 1e6;
  document["simulation"]["end_time"] = 1e5;
  std::ofstream(dir / "rate.json") << document.dump(1);
  EXPECT_EQ(exitCode(startRun(dir / "rate.json", dir / "out", dir / "run.log")), 1);
  const auto log = slurp(dir / "run.log");
  EXPECT_NE(log.find((dir / "out" / "results.h5").string() + ": the result file would take about"), std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.h5"));
}
