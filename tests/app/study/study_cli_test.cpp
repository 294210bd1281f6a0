// railflex study (app/cli/cmd_study.cpp) as a user runs it: a 3-variant study of the Klingel wheelset at three
// speeds on the local pool, its table against the result files, resuming, a damaged run rerun, Ctrl-C, errors,
// and the Slurm script.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/results/result_file.h"
#include "core/study/quantity.h"
#include "core/study/study_folder.h"
#include "test_support.h"

namespace fs = std::filesystem;
using nlohmann::json;
using railflex::testing::binaryDir;
using railflex::testing::exampleScenario;
using railflex::testing::scratchDir;

namespace {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

std::string program() {
  return (binaryDir() / "bin" / "railflex").string();
}

Result runShell(const std::string& line) {
  const std::string command = line + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

Result runCli(const std::string& args) {
  return runShell(program() + " " + args);
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A study of the Klingel example (copied beside the study with a short end time) at three speeds.
fs::path writeStudy(const fs::path& dir, double end_time, const std::string& extra_quantities = "") {
  json scenario = json::parse(readText(exampleScenario()));
  scenario["simulation"]["end_time"] = end_time;
  std::ofstream(dir / "klingel.json") << scenario.dump(2);
  const std::string text = R"({"format": "railflex-study", "version": 1, "scenario": "klingel.json",
    "variables": [{"pointer": "/simulation/speed", "values": [3, 5, 7]}],
    "quantities": [{"name": "y_max", "channel": "/wheelset1/y", "statistic": "max"},
                   {"name": "y_rms_late", "channel": "/wheelset1/y", "statistic": "rms", "from": 0.1},
                   {"name": "yq_left", "derived": "nadal_ratio", "wheelset": "wheelset1", "side": "left",
                    "statistic": "abs_max"})" +
                           extra_quantities + "]}";
  std::ofstream(dir / "study.json") << text;
  return dir / "study.json";
}

std::vector<std::vector<std::string>> readCsv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

// The process that has `file` open (a run writing its result file), 0 if none.
pid_t processWithFileOpen(const fs::path& file) {
  const fs::path target = fs::weakly_canonical(file);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    for (const auto& fd : fs::directory_iterator(entry.path() / "fd", ec))
      if (fs::read_symlink(fd.path(), ec) == target) return static_cast<pid_t>(std::stol(name));
  }
  return 0;
}

}  // namespace

TEST(StudyCli, RunsTheVariantsAndTheTableHoldsTheirStatistics) {
  const fs::path dir = scratchDir();
  const fs::path study = writeStudy(dir, 0.3);
  const fs::path out = dir / "out";
  const auto first = runCli(fmt::format("study run {} --out {} --jobs 2", study.string(), out.string()));
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("3 to run"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("3 done, 0 running, 0 failed, 0 remaining"), std::string::npos) << first.output;

  const auto rows = readCsv(out / "study.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"index", "status", "/simulation/speed", "y_max", "y_rms_late", "yq_left",
                                               "message"}));
  const auto plan = railflex::study::readPlan(out);
  for (size_t k = 0; k < 3; ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[0], std::to_string(k));
    EXPECT_EQ(row[1], "completed");
    EXPECT_EQ(row[2], std::to_string(3 + 2 * k));
    // The statistics straight from the run's own result file.
    const railflex::results::ResultFile results(railflex::study::runResultFile(out, k));
    const auto time = results.read("/time");
    const auto y = results.read("/wheelset1/y");
    EXPECT_NEAR(time.back(), 0.3, 1e-9);
    double max = -1e300, sum2 = 0;
    int n = 0;
    for (size_t i = 0; i < y.size(); ++i) {
      max = std::max(max, y[i]);
      if (time[i] >= 0.1 - 1e-12) sum2 += y[i] * y[i], ++n;
    }
    EXPECT_DOUBLE_EQ(std::stod(row[3]), max);
    EXPECT_DOUBLE_EQ(std::stod(row[4]), std::sqrt(sum2 / n));
    const auto ratio = railflex::study::nadalRatio(results.read("/wheelset1/rail/left/fy"),
                                                   results.read("/wheelset1/rail/left/fz"), true);
    double yq = 0;
    for (double r : ratio) yq = std::max(yq, std::abs(r));
    EXPECT_DOUBLE_EQ(std::stod(row[5]), yq);
    EXPECT_GT(yq, 0.0);
    // The run ran at its variant's speed.
    const auto vx = results.read("/wheelset1/vx");
    EXPECT_NEAR(vx.front(), 3.0 + 2.0 * static_cast<double>(k), 1e-6);
    EXPECT_TRUE(fs::exists(railflex::study::runFolder(out, k) / "log.txt"));
  }
  EXPECT_TRUE(fs::exists(out / "study.h5"));
  // The speeds give different oscillations.
  EXPECT_NE(rows[1][4], rows[3][4]);

  // Resumed: nothing to run.
  const auto mtime = fs::last_write_time(railflex::study::runResultFile(out, 0));
  const auto second = runCli(fmt::format("study run {} --out {} --jobs 2", study.string(), out.string()));
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("0 to run (3 already completed)"), std::string::npos) << second.output;
  EXPECT_EQ(fs::last_write_time(railflex::study::runResultFile(out, 0)), mtime);

  // A damaged result (a run killed while it was created) and a missing one are run again, only they.
  std::ofstream(railflex::study::runResultFile(out, 1), std::ios::trunc) << "not HDF5";
  fs::remove(railflex::study::runResultFile(out, 2));
  const auto status = runCli("study status " + out.string());
  EXPECT_EQ(status.code, 3) << status.output;
  EXPECT_NE(status.output.find("run 1: unreadable"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("1 not run"), std::string::npos) << status.output;
  const auto third = runCli(fmt::format("study run {} --out {} --jobs 2", study.string(), out.string()));
  ASSERT_EQ(third.code, 0) << third.output;
  EXPECT_NE(third.output.find("2 to run (1 already completed)"), std::string::npos) << third.output;
  EXPECT_EQ(fs::last_write_time(railflex::study::runResultFile(out, 0)), mtime);
  EXPECT_EQ(readCsv(out / "study.csv"), rows);

  // The HDF5 table holds the same numbers (read with h5dump, as a user without RailFlex would).
  const auto dumped = runShell("h5dump -m %.17g -d /quantities/y_rms_late -y -w 0 " + (out / "study.h5").string());
  ASSERT_EQ(dumped.code, 0) << dumped.output;
  const auto data = dumped.output.find("DATA {");
  ASSERT_NE(data, std::string::npos) << dumped.output;
  std::stringstream numbers(dumped.output.substr(data + 6));
  for (size_t k = 0; k < 3; ++k) {
    double value = 0;
    numbers >> value;
    numbers.ignore(1);  // the comma
    EXPECT_DOUBLE_EQ(value, std::stod(rows[k + 1][4])) << dumped.output;
  }
  const auto pointer = runShell("h5dump -a /variables/0/pointer " + (out / "study.h5").string());
  EXPECT_NE(pointer.output.find("\"/simulation/speed\""), std::string::npos) << pointer.output;

  // collect alone gives the same table, to a CSV of one's choice.
  const auto collected = runCli(fmt::format("study collect {} --csv {}", out.string(), (dir / "t.csv").string()));
  ASSERT_EQ(collected.code, 0) << collected.output;
  EXPECT_EQ(readCsv(dir / "t.csv"), rows);
}

TEST(StudyCli, ATaskOfABadScenarioOrIndexIsInvalidInput) {
  const fs::path dir = scratchDir();
  const fs::path study = writeStudy(dir, 0.2);
  const fs::path out = dir / "out";
  ASSERT_EQ(runCli(fmt::format("study submit {} --out {} --slurm", study.string(), out.string())).code, 0);
  std::ofstream(railflex::study::runFolder(out, 2) / "scenario.json", std::ios::trunc) << "{";
  const auto task = runCli(fmt::format("study task {} 2", out.string()));
  EXPECT_EQ(task.code, 2) << task.output;
  EXPECT_NE(task.output.find("scenario.json"), std::string::npos) << task.output;
  const auto bad_index = runCli(fmt::format("study task {} 7", out.string()));
  EXPECT_EQ(bad_index.code, 2) << bad_index.output;
  EXPECT_NE(bad_index.output.find("no variant 7 (the study has 3"), std::string::npos) << bad_index.output;
  const auto not_a_study = runCli(fmt::format("study status {}", dir.string()));
  EXPECT_EQ(not_a_study.code, 2) << not_a_study.output;
  EXPECT_NE(not_a_study.output.find("not a study folder"), std::string::npos) << not_a_study.output;
}

TEST(StudyCli, InterruptStopsTheRunsAndKeepsTheFinishedOnes) {
  const fs::path dir = scratchDir();
  const fs::path study = writeStudy(dir, 1000.0);  // long enough to be interrupted while running
  const fs::path out = dir / "out";
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string o = out.string(), s = study.string();
    const int log = ::open((dir / "study.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(log, STDOUT_FILENO), dup2(log, STDERR_FILENO);
    execl(program().c_str(), program().c_str(), "study", "run", s.c_str(), "--out", o.c_str(), "--jobs", "2",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until both children write their results, then Ctrl-C the study alone (not its children).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         !(fs::exists(railflex::study::runResultFile(out, 0)) && fs::exists(railflex::study::runResultFile(out, 1))))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // Variant 0's child killed outright (as the OOM killer would): its file stays "running", a failure.
  const pid_t child = processWithFileOpen(railflex::study::runResultFile(out, 0));
  if (child <= 0) {  // (the study not left running behind a failed test)
    kill(pid, SIGINT);
    waitpid(pid, nullptr, 0);
    FAIL() << "no process writes " << railflex::study::runResultFile(out, 0);
  }
  kill(child, SIGKILL);
  // The pool starts variant 2 in its place; then Ctrl-C.
  while (std::chrono::steady_clock::now() < deadline && !fs::exists(railflex::study::runResultFile(out, 2)))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string log = readText(dir / "study.log");
  EXPECT_NE(log.find("study: run 0 killed by signal 9"), std::string::npos) << log;
  EXPECT_NE(log.find("study: interrupted"), std::string::npos) << log;
  EXPECT_EQ(railflex::study::runStatus(out, 0), "running");  // killed: never finished its file
  EXPECT_EQ(railflex::study::runStatus(out, 1), "cancelled");
  EXPECT_EQ(railflex::study::runStatus(out, 2), "cancelled");
  EXPECT_EQ(processWithFileOpen(railflex::study::runResultFile(out, 1)), 0);  // no child is left running
  const auto again = runCli("study status " + out.string());
  EXPECT_NE(again.output.find("0 completed, 3 failed or not completed, 0 not run"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("run 0: running"), std::string::npos) << again.output;
}

TEST(StudyCli, ValidateReportsEveryProblemWithFileFieldAndVariant) {
  const fs::path dir = scratchDir();
  writeStudy(dir, 0.2, R"(, {"name": "bad", "channel": "/wheelset1/nope", "statistic": "max"})");
  auto ok = runCli("study validate " + (dir / "study.json").string());
  EXPECT_EQ(ok.code, 2) << ok.output;
  EXPECT_NE(
      ok.output.find("study.json: /quantities/3/channel: the scenario's runs have no channel \"/wheelset1/nope\""),
      std::string::npos)
      << ok.output;

  writeStudy(dir, 0.2);
  ok = runCli("study validate " + (dir / "study.json").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("valid, 3 variant(s)"), std::string::npos) << ok.output;

  std::ofstream(dir / "s2.json") << R"({"format": "railflex-study", "version": 1, "scenario": "klingel.json",
    "variables": [{"pointer": "/simulation/speed", "values": [3, 0]}, {"pointer": "/simulation/speeed", "values": [1]}],
    "quantities": [{"name": "y", "channel": "/wheelset1/y", "statistic": "maximum"}]})";
  auto bad = runCli("study validate " + (dir / "s2.json").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("s2.json: /variables/1/pointer: \"/simulation/speeed\" does not exist"), std::string::npos)
      << bad.output;
  EXPECT_NE(bad.output.find("s2.json: /quantities/0/statistic: unknown statistic \"maximum\""), std::string::npos)
      << bad.output;

  std::ofstream(dir / "s3.json") << R"({"format": "railflex-study", "version": 1, "scenario": "klingel.json",
    "variables": [{"pointer": "/simulation/speed", "values": [3, 0]}]})";
  bad = runCli("study validate " + (dir / "s3.json").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("s3.json: variant 1 (/simulation/speed = 0): /simulation/speed:"), std::string::npos)
      << bad.output;
  // run refuses before anything runs.
  bad = runCli(fmt::format("study run {} --out {}", (dir / "s3.json").string(), (dir / "o3").string()));
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "o3" / "runs"));

  std::ofstream(dir / "s4.json") << "{\"format\": \"railflex-study\",\n  \"version\": 1\n  \"scenario\": 1}";
  bad = runCli("study validate " + (dir / "s4.json").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("s4.json"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("line 3"), std::string::npos) << bad.output;
}

TEST(StudyCli, SubmitWritesASlurmArrayScriptOverTheSameFolder) {
  // The script's text only: running it under a real Slurm is a later step.
  const fs::path dir = scratchDir();
  const fs::path study = writeStudy(dir, 0.2);
  const fs::path out = dir / "out";
  const auto r =
      runCli(fmt::format("study submit {} --out {} --slurm --partition short --time 00:20:00 --array-limit 2",
                         study.string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string script = readText(out / "submit.sh");
  const std::string abs = fs::absolute(out).lexically_normal().string();
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u) << script;
  EXPECT_NE(script.find("#SBATCH --array=0-2%2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=00:20:00\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --output=" + abs + "/runs/%4a/log.txt\n"), std::string::npos) << script;
  EXPECT_NE(script.find("study task '" + abs + "' \"$SLURM_ARRAY_TASK_ID\""), std::string::npos) << script;
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(fs::exists(railflex::study::runFolder(out, k) / "scenario.json"));
  // A task as Slurm would start it: the index from the environment.
  const auto task = runCli(fmt::format("study task {}", out.string()));
  EXPECT_EQ(task.code, 2) << task.output;
  ASSERT_EQ(::setenv("SLURM_ARRAY_TASK_ID", "1", 1), 0);
  const auto slurm_task = runCli(fmt::format("study task {} --quiet", out.string()));
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(slurm_task.code, 0) << slurm_task.output;
  EXPECT_EQ(railflex::study::runStatus(out, 1), "completed");
  EXPECT_EQ(railflex::study::runStatus(out, 0), "missing");
  const auto bad = runCli(fmt::format("study submit {} --out {} --slurm --time 'x y'", study.string(), out.string()));
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--time"), std::string::npos) << bad.output;
}
