#pragma once
// One long computation of the modal import wizard (import, eigen-solution, Craig-Bampton reduction) on a
// worker thread, so that the GUI never waits for it. The work may report progress and look whether it
// was cancelled between its steps (ModalJobControl); the solvers themselves cannot be interrupted, so
// cancel() also detaches: the page is released at once and the result is discarded when the thread comes
// back. Destroying the job (closing the wizard) cancels and detaches likewise, without waiting: a thread
// still running finishes on its own and is joined then (or at program exit). The work returns a delivery
// that runs on the GUI thread; an exception in the work becomes failed(message).
#include <functional>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>

class QThread;

namespace railflex::widgets {

class ModalBackgroundJob;

// The worker's side of a job: thread-safe.
class ModalJobControl {
 public:
  // Reported as progress(percent, step) on the GUI thread (percent < 0: no fraction known).
  virtual void report(int percent, const QString& step) = 0;
  virtual bool cancelRequested() const = 0;
  // Throws ModalJobCancelled when cancel was requested: call between steps.
  void checkCancelled() const;

 protected:
  ~ModalJobControl() = default;
};

struct ModalJobCancelled {};

class ModalBackgroundJob : public QObject {
  Q_OBJECT
 public:
  using Delivery = std::function<void()>;
  explicit ModalBackgroundJob(QObject* parent = nullptr);
  ~ModalBackgroundJob() override;  // cancels and detaches the running work, does not wait

  void start(std::function<Delivery()> work);
  void start(std::function<Delivery(ModalJobControl&)> work);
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
  std::vector<Running> threads_;
  int generation_ = 0;
  bool running_ = false;
};

}  // namespace railflex::widgets
