#pragma once
// The one way the GUI runs a long computation (modal import and reduction, wheelset meshing, contact
// geometry sweeps, track synthesis and statics) on a worker thread, so that the GUI thread never waits for
// it. The work may report progress and look whether it was cancelled between its steps (JobControl); the
// solvers themselves cannot be interrupted, so cancel() also detaches: the caller is released at once and
// the result is discarded when the thread comes back. Destroying the job (closing its window) cancels and
// detaches likewise, without waiting: a thread still running finishes on its own and is joined then (or at
// program exit), so the work must not touch the widget (it returns a delivery that runs on the GUI thread,
// only while the job lives); an exception in the work becomes failed(message). A newer start supersedes
// the running work: with Overlap::Parallel it starts at once; with Overlap::Serial (work that would only
// compete for the cores) it starts when the running one comes back. The engine's run is the one exception:
// it has its own thread (run_controller.h, DESIGN.md section 3).
#include <functional>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>

class QThread;

namespace railflex::widgets {

class BackgroundJob;

// The worker's side of a job: thread-safe.
class JobControl {
 public:
  // Reported as progress(percent, step) on the GUI thread (percent < 0: no fraction known).
  virtual void report(int percent, const QString& step) = 0;
  virtual bool cancelRequested() const = 0;
  // Throws JobCancelled when cancel was requested: call between steps.
  void checkCancelled() const;

 protected:
  ~JobControl() = default;
};

struct JobCancelled {};

class BackgroundJob : public QObject {
  Q_OBJECT
 public:
  using Delivery = std::function<void()>;
  enum class Overlap { Parallel, Serial };
  explicit BackgroundJob(QObject* parent = nullptr, Overlap overlap = Overlap::Parallel);
  ~BackgroundJob() override;  // cancels and detaches the running work, does not wait

  void start(std::function<Delivery()> work);
  void start(std::function<Delivery(JobControl&)> work);
  void cancel();
  bool isRunning() const { return running_; }
  // Threads of this job not yet back (a cancelled one included).
  int threadCount() const { return static_cast<int>(threads_.size()); }
  // Threads of destroyed jobs still running in the background (all jobs of the process).
  static int detachedThreadCount();

 signals:
  void finished();  // result delivered
  void failed(const QString& message);
  void cancelled();
  void progress(int percent, const QString& step);

 private:
  struct Control;  // shared by the job and its worker thread
  struct Running {
    QThread* thread;
    std::shared_ptr<Control> control;
  };
  void launch(std::function<Delivery(JobControl&)> work, int generation);
  std::vector<Running> threads_;
  int generation_ = 0;
  bool running_ = false;
  Overlap overlap_;
  std::function<Delivery(JobControl&)> pending_;  // Serial: the newest start, waiting for the running work
  int pending_generation_ = 0;
};

}  // namespace railflex::widgets
