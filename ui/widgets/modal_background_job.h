#pragma once
// One long computation of the modal import wizard (eigen-solution, Craig-Bampton reduction) on a worker
// thread. The solvers cannot be interrupted, so cancel() only detaches: the page is released at once and
// the result is discarded when the thread comes back. The work returns a delivery that runs on the GUI
// thread; an exception in the work becomes failed(message).
#include <functional>
#include <vector>

#include <QObject>
#include <QString>

class QThread;

namespace railflex::widgets {

class ModalBackgroundJob : public QObject {
  Q_OBJECT
 public:
  using Delivery = std::function<void()>;
  explicit ModalBackgroundJob(QObject* parent = nullptr);
  ~ModalBackgroundJob() override;  // waits for threads still running (their results are dropped)

  void start(std::function<Delivery()> work);
  void cancel();
  bool isRunning() const { return running_; }
  // Threads not yet back (a cancelled one included).
  int threadCount() const { return static_cast<int>(threads_.size()); }

 signals:
  void finished();  // result delivered
  void failed(const QString& message);
  void cancelled();

 private:
  std::vector<QThread*> threads_;
  int generation_ = 0;
  bool running_ = false;
};

}  // namespace railflex::widgets
