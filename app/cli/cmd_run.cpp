// railflex run SCENARIO [--out DIR]: headless simulation with a terminal progress bar.
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include <fmt/format.h>

#include "app/cli/command.h"
#include "app/cli/output_folder.h"
#include "app/cli/progress_bar.h"
#include "core/engine/run.h"
#include "core/model/scenario.h"

namespace railflex::cli {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void onInterrupt(int) {
  g_interrupted.store(true);
}

class TerminalObserver final : public engine::RunObserver {
 public:
  explicit TerminalObserver(bool show) : bar_(show) {}
  void onProgress(const Progress& p) override {
    last_ = p;
    bar_.update(p);
  }
  bool stopRequested() const override { return g_interrupted.load(); }
  void finish() { bar_.finish(last_); }

 private:
  ProgressBar bar_;
  Progress last_;
};

struct Options {
  std::string scenario;
  std::string out = ".";
  bool quiet = false;
};

int run(const Options& o) {
  const auto model = engine::Model::load(o.scenario);
  const model::Scenario& scenario = model->scenario();
  const std::filesystem::path result = prepareOutputFolder(o.out) / scenario.output.file;

  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  TerminalObserver observer(!o.quiet && isatty(STDERR_FILENO));
  const auto outcome = engine::runModel(*model, result, observer);
  observer.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (outcome.equilibrium.solved) fmt::print("{}\n", outcome.equilibrium.summary());
  fmt::print("results: {}\n", std::filesystem::absolute(outcome.result_file).lexically_normal().string());
  fmt::print("status: {} ({} samples, {:.2f} s wall)\n", engine::toString(outcome.status), outcome.samples,
             outcome.wall_seconds);
  switch (outcome.status) {
    case engine::RunStatus::Completed:
      return kOk;
    case engine::RunStatus::Cancelled:
      std::cerr << "interrupted: the results computed so far are kept\n";
      return kInterrupted;
    case engine::RunStatus::Failed:
      std::cerr << "error: " << outcome.message << "\n(the results up to the failure are kept)\n";
      return kNumericalFailure;
  }
  return kOk;
}

const RegisterCommand registration{
    "run", "Run a scenario headless and write its HDF5 result file (Ctrl-C stops and keeps the results)",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("SCENARIO", o->scenario, "Scenario file (.json)")->required();
      app.add_option("--out", o->out, "Output folder (created if missing) [default: current folder]");
      app.add_flag("--quiet", o->quiet, "No progress bar");
      app.footer(
          "Exit codes: 0 success, 2 invalid input, 3 numerical failure (message says where and why), 130 "
          "interrupted.");
      return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
