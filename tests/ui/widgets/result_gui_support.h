#pragma once
// Shared pieces of the results GUI tests (results_gui.cpp, result_*_gui.cpp): result files written by
// short headless runs of the Klingel example (engine::runModel, as `railflex run`) or by a real `railflex
// run` child process, and waiting for the main window's workers (result files, the Runs list, plot redraws)
// to come back.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include <QImage>
#include <QTest>

#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/model/scenario.h"
#include "test_support.h"
#include "ui/gui_test_support.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex::testing {

// A short headless run of the Klingel example (end time, initial lateral shift) into dir/name/results.h5.
inline std::filesystem::path shortRun(const std::filesystem::path& dir, const std::string& name, double end_time,
                                      double y0) {
  auto scenario = model::loadScenario(exampleScenario());
  scenario.simulation.end_time = end_time;
  scenario.wheelsets[0].initial.y = y0;
  const auto model = engine::Model::finalize(scenario);
  engine::RunObserver observer;
  const auto file = dir / name / "results.h5";
  std::filesystem::create_directories(file.parent_path());
  const auto outcome = engine::runModel(*model, file, observer);
  EXPECT_EQ(outcome.status, engine::RunStatus::Completed) << outcome.message;
  return file;
}

// A `railflex run` of the Klingel example lasting `end_time` simulated seconds, flushed every 0.2 s, started
// as a child process into dir/name/results.h5; returns its pid (-1 when fork failed) once the file exists.
inline pid_t startRailflexRun(const std::filesystem::path& dir, const std::string& name, double end_time) {
  auto scenario = nlohmann::json::parse(std::ifstream(exampleScenario()));
  scenario["simulation"]["end_time"] = end_time;
  scenario["output"]["flush_interval"] = 0.2;
  const auto scenario_file = dir / (name + ".json");
  std::ofstream(scenario_file) << scenario.dump(2);
  const auto out = dir / name;
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string exe = (binaryDir() / "bin" / "railflex").string();
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    execl(exe.c_str(), exe.c_str(), "run", scenario_file.c_str(), "--out", out.c_str(), "--quiet", nullptr);
    _exit(127);
  }
  for (int i = 0; pid > 0 && i < 200 && !std::filesystem::exists(out / "results.h5"); ++i) usleep(50000);
  return pid;
}

inline bool waitIdle(widgets::MainWindow& window) {
  return QTest::qWaitFor(
      [&] {
        for (auto* p : window.plots())
          if (p->isBusy()) return false;
        return !window.isLoadingResults();
      },
      20000);
}

inline std::shared_ptr<const widgets::OpenResult> openAndWait(widgets::MainWindow& window,
                                                              const std::filesystem::path& file) {
  const size_t before = window.openResults().size();
  window.openResult(QString::fromStdString(file.string()));
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.openResults().size() > before; }, 20000)) << file;
  EXPECT_TRUE(waitIdle(window));
  return window.openResults().empty() ? nullptr : window.openResults().back();
}

inline void showWindow(widgets::MainWindow& window) {
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QTest::qWait(100);
}

inline void saveScreenshot(const QImage& image, const char* name) {
  image.save(QString::fromStdString((screenshotFolder() / name).string()));
}

// The GUI thread's largest gap between the ticks of a 10 ms timer since start() or reset() [ms]: how long the
// event loop stood still.
}  // namespace railflex::testing
