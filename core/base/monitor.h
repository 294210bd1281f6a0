#pragma once
// The run monitor: the engine reports progress to it after each output sample and polls it
// for pause / stop between steps. The CLI progress bar, the GUI and tests implement it.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>

namespace railflex {

// What a run is doing: the static equilibrium solve before the first step, or the integration.
enum class RunPhase { Integration, Equilibrium };

struct Progress {
  RunPhase phase = RunPhase::Integration;
  double time = 0;          // simulated time reached [s]
  double start_time = 0;    // simulated start [s]
  double end_time = 0;      // simulated end [s]
  double wall_seconds = 0;  // wall time since the run started [s]
  long steps = 0;           // accepted integrator steps so far
  long rejected_steps = 0;
  // The equilibrium solve (phase Equilibrium): its iterations (Newton, or relaxation steps) so far and its
  // largest residual relative to its tolerance (<= 1: settled).
  int equilibrium_iterations = 0;
  double equilibrium_residual = 0;

  double fraction() const {
    const double span = end_time - start_time;
    return span > 0 ? (time - start_time) / span : 1.0;
  }
};

class Monitor {
 public:
  virtual ~Monitor() = default;
  // Called from the engine thread after each output sample.
  virtual void onProgress(const Progress& progress) { (void)progress; }
  // Polled between steps; true ends the run cleanly (results kept, marked not completed).
  virtual bool stopRequested() const { return false; }
  // Called between steps; blocks while the run is paused.
  virtual void waitWhilePaused() {}
};

// A monitor whose pause / stop are atomic flags any thread may set.
class ControlledMonitor : public Monitor {
 public:
  bool stopRequested() const override { return stop_.load(std::memory_order_relaxed); }
  void waitWhilePaused() override;

  void requestStop();
  void setPaused(bool paused);
  bool paused() const { return paused_.load(); }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> paused_{false};
  std::mutex mutex_;
  std::condition_variable resume_;
};

}  // namespace railflex
