// railflex study validate|run|task|status|collect|submit: parameter studies (docs/study.md).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "app/cli/command.h"
#include "app/cli/output_folder.h"
#include "app/cli/study_pool.h"
#include "core/base/json_file.h"
#include "core/base/writer_lock.h"
#include "core/engine/run.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/scenario.h"
#include "core/study/study.h"
#include "core/study/study_folder.h"

namespace railflex::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void printIssues(const std::string& what, const std::vector<Issue>& issues) {
  std::cerr << what << ": " << issues.size() << " problem(s)\n";
  for (const auto& issue : issues) std::cerr << "  " << issue.toString() << '\n';
}

// The study, its variants and every problem of them; false (problems printed) when there is any.
bool planStudy(const std::string& file, study::Study& s, std::vector<std::vector<nlohmann::json>>& variants) {
  try {
    s = study::loadStudy(file);
  } catch (const InputError& e) {
    printIssues(file, e.issues());
    return false;
  }
  variants = study::expandVariants(s);
  const auto issues = study::validateVariants(s, variants, 20);
  if (!issues.empty()) {
    printIssues(file, issues);
    return false;
  }
  return true;
}

int validateStudy(const std::string& file) {
  study::Study s;
  std::vector<std::vector<nlohmann::json>> variants;
  if (!planStudy(file, s, variants)) return kInvalidInput;
  fmt::print("{}: valid, {} variant(s) of {} ({}), {} quantit{}\n", file, variants.size(), s.scenario_file.string(),
             study::toString(s.sampling.method), s.quantities.size(), s.quantities.size() == 1 ? "y" : "ies");
  return kOk;
}

void printTableSummary(const study::Table& table, const fs::path& dir) {
  fmt::print("{} run(s): {} completed, {} failed or not completed, {} not run\n", table.rows.size(), table.completed,
             table.failed, table.missing);
  for (const auto& row : table.rows)
    if (row.status != "completed" && row.status != "missing")
      fmt::print("  run {}: {}{} ({})\n", row.index, row.status, row.message.empty() ? "" : ": " + row.message,
                 (study::runFolder(dir, row.index) / "log.txt").string());
}

int collect(const fs::path& dir, const std::string& csv, bool quiet) {
  const auto t0 = Clock::now();
  const auto table = study::collectTable(dir);
  const double read_seconds = secondsSince(t0);
  study::writeTableHdf5(table, dir / "study.h5");
  const fs::path csv_file = csv.empty() ? dir / "study.csv" : fs::path(csv);
  study::writeTableCsv(table, csv_file);
  if (!quiet) {
    printTableSummary(table, dir);
    fmt::print("table: {} and {} ({} result files read in {:.3f} s, {:.2f} ms each)\n", (dir / "study.h5").string(),
               csv_file.string(), table.rows.size() - table.missing, read_seconds,
               table.rows.size() > table.missing
                   ? 1e3 * read_seconds / static_cast<double>(table.rows.size() - table.missing)
                   : 0.0);
  }
  return table.failed + table.missing == 0 ? kOk : kNumericalFailure;
}

int guardedTask(const fs::path& dir, size_t index);

struct RunOptions {
  std::string study;
  std::string out;
  int jobs = 0;
  bool quiet = false;
};

int runStudy(const RunOptions& o) {
  const auto t0 = Clock::now();
  // The threads the libraries start as they load (OpenBLAS's pool, which handles a fork itself): more at the
  // pool's start would be our own work's, and the children are then program starts (study_pool.h).
  const int load_threads = threadCount();
  study::Study s;
  std::vector<std::vector<nlohmann::json>> variants;
  if (!planStudy(o.study, s, variants)) return kInvalidInput;
  const fs::path dir = prepareOutputFolder(o.out);
  const WriterLock lock(dir / "study.lock");  // one study run per folder at a time
  study::writePlan(dir, study::makePlan(s, variants));
  std::vector<size_t> pending;
  for (size_t k = 0; k < variants.size(); ++k)
    if (study::runStatus(dir, k) != "completed") pending.push_back(k);
  const double plan_seconds = secondsSince(t0);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  fmt::print("study: {} variant(s), {} to run ({} already completed), {} job(s); planned in {:.3f} s\n",
             variants.size(), pending.size(), variants.size() - pending.size(), jobs, plan_seconds);
  std::fflush(stdout);
  const auto pool = runPool(
      selfProgram(), dir, pending, jobs, !o.quiet, [&dir](size_t k) { return guardedTask(dir, k); }, load_threads);
  const auto t1 = Clock::now();
  const int code = collect(dir, "", false);
  const double collect_seconds = secondsSince(t1);
  double child_seconds = 0;
  for (const auto& r : pool.runs) child_seconds += r.wall_seconds;
  fmt::print(
      "study: {} run(s) in {:.2f} s wall (children {:.2f} s, {}; parent: plan {:.3f} s, launch {:.3f} s, "
      "collect {:.3f} s)\n",
      pool.runs.size(), secondsSince(t0), child_seconds, pool.forked ? "forked" : "program starts", plan_seconds,
      pool.launch_seconds, collect_seconds);
  if (pool.interrupted) {
    std::cerr << "interrupted: the finished runs are kept; run the same command again to run the rest\n";
    return kInterrupted;
  }
  return code;
}

// One variant, as the pool's child or a cluster's array task.
std::atomic<bool> g_task_interrupted{false};
extern "C" void onStudyTaskInterrupt(int) {
  g_task_interrupted.store(true);
}
class TaskObserver final : public engine::RunObserver {
 public:
  bool stopRequested() const override { return g_task_interrupted.load(); }
};

int runTask(const fs::path& dir, long index_option) {
  long index = index_option;
  if (index < 0) {
    const char* env = std::getenv("SLURM_ARRAY_TASK_ID");
    if (!env) throw InputError("", "INDEX", "give the variant's index (or run as a Slurm array task)");
    index = std::strtol(env, nullptr, 10);
  }
  const auto plan = study::readPlan(dir, false);
  if (index < 0 || static_cast<size_t>(index) >= plan.variant_count)
    throw InputError(
        dir.string(), "INDEX",
        fmt::format("no variant {} (the study has {}: 0 to {})", index, plan.variant_count, plan.variant_count - 1));
  const auto k = static_cast<size_t>(index);
  const fs::path folder = study::runFolder(dir, k);
  const auto document = readJsonFile(folder / "scenario.json");
  // Relative paths inside resolve against the base scenario's folder (docs/study.md).
  const std::string anchor = plan.scenario_file.string();
  const auto issues = engine::checkScenarioDocument(document, anchor);
  if (!issues.empty()) throw InputError(issues);
  const auto model = engine::Model::finalize(model::scenarioFromJson(document, anchor));
  std::signal(SIGINT, onStudyTaskInterrupt);
  std::signal(SIGTERM, onStudyTaskInterrupt);
  TaskObserver observer;
  const auto outcome = engine::runModel(*model, folder / "results.h5", observer);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  fmt::print("variant {}: {} ({} samples, {:.3f} s wall){}\n", k, engine::toString(outcome.status), outcome.samples,
             outcome.wall_seconds, outcome.message.empty() ? "" : ": " + outcome.message);
  switch (outcome.status) {
    case engine::RunStatus::Completed:
      return kOk;
    case engine::RunStatus::Cancelled:
      return kInterrupted;
    case engine::RunStatus::Failed:
      return kNumericalFailure;
  }
  return kOk;
}

// runTask in a forked child of the pool: the exit codes and messages main() gives a command.
int guardedTask(const fs::path& dir, size_t index) {
  try {
    return runTask(dir, static_cast<long>(index));
  } catch (const InputError& e) {
    std::cerr << "error: invalid input\n" << e.what() << '\n';
    return kInvalidInput;
  } catch (const NumericalError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kNumericalFailure;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kSystemFailure;
  }
}

int status(const fs::path& dir) {
  const auto table = study::statusTable(dir);
  printTableSummary(table, dir);
  return table.failed + table.missing == 0 ? kOk : kNumericalFailure;
}

struct SubmitOptions {
  std::string study, out, partition, time = "01:00:00";
  int array_limit = 0;
  bool slurm = false;
};

// `text` as one word for the shell, in single quotes.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The Slurm job-array script: task i runs variant i (`railflex study task DIR` reads SLURM_ARRAY_TASK_ID).
std::string slurmScript(const fs::path& program, const fs::path& dir, size_t variants, const SubmitOptions& o) {
  const std::string d = fs::absolute(dir).lexically_normal().string();
  std::string array = fmt::format("0-{}", variants - 1);
  if (o.array_limit > 0) array += fmt::format("%{}", o.array_limit);
  std::string script = "#!/bin/bash\n";
  script += fmt::format("#SBATCH --job-name=railflex-study\n#SBATCH --array={}\n#SBATCH --time={}\n", array, o.time);
  if (!o.partition.empty()) script += fmt::format("#SBATCH --partition={}\n", o.partition);
  script += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  script += fmt::format("#SBATCH --output={}/runs/%4a/log.txt\n", d);
  script += fmt::format(
      "# Written by railflex study submit (docs/study.md). Submit with: sbatch {0}/submit.sh\n"
      "# Afterwards: railflex study status {0}; railflex study collect {0}\n"
      "exec {1} study task {2} \"$SLURM_ARRAY_TASK_ID\" --quiet\n",
      d, shellQuoted(program.string()), shellQuoted(d));
  return script;
}

int submit(const SubmitOptions& o) {
  if (!o.slurm) throw InputError("", "--slurm", "say which scheduler: --slurm (the only one so far)");
  if (o.time.empty() || o.time.find_first_not_of("0123456789:-") != std::string::npos)
    throw InputError("", "--time",
                     fmt::format("expected a Slurm time such as 01:30:00 or 2-00:00:00, got \"{}\"", o.time));
  if (o.partition.find_first_of(" \t\n'\"$`\\") != std::string::npos)
    throw InputError("", "--partition", fmt::format("\"{}\" is not a partition name", o.partition));
  study::Study s;
  std::vector<std::vector<nlohmann::json>> variants;
  if (!planStudy(o.study, s, variants)) return kInvalidInput;
  const fs::path dir = prepareOutputFolder(o.out);
  study::writePlan(dir, study::makePlan(s, variants));
  writeTextFileAtomic(dir / "submit.sh", slurmScript(selfProgram(), dir, variants.size(), o));
  fs::permissions(dir / "submit.sh", fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  fmt::print("{} variant(s) planned in {}; submit with: sbatch {}\n", variants.size(), dir.string(),
             (dir / "submit.sh").string());
  return kOk;
}

const RegisterCommand registration{
    "study", "Parameter studies: validate, run (a local pool, resumable), status, collect the table, submit to Slurm",
    [](CLI::App& app) {
      app.require_subcommand(1);
      auto validate_file = std::make_shared<std::string>();
      auto* validate = app.add_subcommand("validate", "Check a study file and every variant of its scenario");
      validate->add_option("STUDY", *validate_file, "Study file (.json)")->required();

      auto run_options = std::make_shared<RunOptions>();
      auto* run = app.add_subcommand("run",
                                     "Run the variants on local child processes (a second call runs only "
                                     "what is missing or did not complete)");
      run->add_option("STUDY", run_options->study, "Study file (.json)")->required();
      run->add_option("--out", run_options->out, "Study folder (created if missing)")->required();
      run->add_option("--jobs", run_options->jobs, "Runs at a time [default: the number of cores]")
          ->check(CLI::Range(1, 1024));
      run->add_flag("--quiet", run_options->quiet, "No progress lines");

      auto task_dir = std::make_shared<std::string>();
      auto task_index = std::make_shared<long>(-1);
      auto task_quiet = std::make_shared<bool>(false);
      auto* task = app.add_subcommand("task",
                                      "Run one variant of a planned study folder (what the pool and a "
                                      "cluster's array tasks run)");
      task->add_option("DIR", *task_dir, "Study folder")->required();
      task->add_option("INDEX", *task_index, "Variant index [default: $SLURM_ARRAY_TASK_ID]");
      task->add_flag("--quiet", *task_quiet, "(no progress bar; accepted for symmetry)");

      auto status_dir = std::make_shared<std::string>();
      auto* status_cmd = app.add_subcommand("status", "Which runs of a study folder completed, failed or are missing");
      status_cmd->add_option("DIR", *status_dir, "Study folder")->required();

      auto collect_dir = std::make_shared<std::string>();
      auto collect_csv = std::make_shared<std::string>();
      auto* collect_cmd =
          app.add_subcommand("collect", "The table of variables and quantities: DIR/study.h5 and a CSV file");
      collect_cmd->add_option("DIR", *collect_dir, "Study folder")->required();
      collect_cmd->add_option("--csv", *collect_csv, "CSV file [default: DIR/study.csv]");

      auto submit_options = std::make_shared<SubmitOptions>();
      auto* submit_cmd =
          app.add_subcommand("submit", "Plan the study and write a Slurm job-array script DIR/submit.sh");
      submit_cmd->add_option("STUDY", submit_options->study, "Study file (.json)")->required();
      submit_cmd->add_option("--out", submit_options->out, "Study folder (created if missing)")->required();
      submit_cmd->add_flag("--slurm", submit_options->slurm, "Write a Slurm (sbatch --array) script");
      submit_cmd->add_option("--partition", submit_options->partition, "Slurm partition");
      submit_cmd->add_option("--time", submit_options->time, "Time limit per task [default: 01:00:00]");
      submit_cmd->add_option("--array-limit", submit_options->array_limit, "At most K tasks at a time (--array=...%K)")
          ->check(CLI::Range(1, 1000000));

      return [=]() -> int {
        if (validate->parsed()) return validateStudy(*validate_file);
        if (run->parsed()) return runStudy(*run_options);
        if (task->parsed()) return runTask(*task_dir, *task_index);
        if (status_cmd->parsed()) return status(*status_dir);
        if (collect_cmd->parsed()) return collect(*collect_dir, *collect_csv, false);
        if (submit_cmd->parsed()) return submit(*submit_options);
        return kInvalidInput;
      };
    }};

}  // namespace
}  // namespace railflex::cli
