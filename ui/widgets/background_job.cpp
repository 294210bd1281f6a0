#include "ui/widgets/background_job.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

#include <QCoreApplication>
#include <QThread>

namespace railflex::widgets {

void JobControl::checkCancelled() const {
  if (cancelRequested()) throw JobCancelled{};
}

struct BackgroundJob::Control final : JobControl {
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  BackgroundJob* owner = nullptr;  // null once cancelled or detached: nothing more reaches the job
  int generation = 0;

  void report(int percent, const QString& step) override {
    const std::lock_guard lock(mutex);
    if (owner == nullptr) return;
    // Queued to the job's (GUI) thread; Qt drops the call if the job is gone by then.
    QMetaObject::invokeMethod(
        owner,
        [job = owner, g = generation, percent, step] {
          if (g == job->generation_ && job->running_) emit job->progress(percent, step);
        },
        Qt::QueuedConnection);
  }
  bool cancelRequested() const override { return cancel.load(); }
  void detach() {
    cancel = true;
    const std::lock_guard lock(mutex);
    owner = nullptr;
  }
};

namespace {

// Threads of destroyed jobs: joined and deleted when they come back, the rest at program exit.
struct DetachedThreads {
  std::vector<QThread*> threads;
  ~DetachedThreads() {
    for (QThread* t : threads) {
      t->wait();
      delete t;
    }
  }
};

DetachedThreads& detachedThreads() {
  static DetachedThreads d;
  return d;
}

// The worker below the GUI thread in the scheduler's eyes (nice +4 for this thread only; Linux schedules
// threads separately): on a machine busy with other work, a long job then waits, not the user's clicks
// (QThread's priorities do nothing under Linux's default policy).
void lowerThreadPriority() {
#ifdef __linux__
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), getpriority(PRIO_PROCESS, 0) + 4);
#endif
}

// Joins and deletes a detached thread once (a second call, from a late queued signal, finds it gone).
void joinDetached(QThread* thread) {
  auto& all = detachedThreads().threads;
  const auto it = std::find(all.begin(), all.end(), thread);
  if (it == all.end()) return;
  all.erase(it);
  thread->wait();  // returns at once: the thread is past its work
  delete thread;
}

}  // namespace

BackgroundJob::BackgroundJob(QObject* parent, Overlap overlap) : QObject(parent), overlap_(overlap) {}

BackgroundJob::~BackgroundJob() {
  for (auto& r : threads_) {
    r.control->detach();
    QThread* thread = r.thread;
    disconnect(thread, nullptr, this, nullptr);
    detachedThreads().threads.push_back(thread);
    QObject::connect(thread, &QThread::finished, QCoreApplication::instance(), [thread] { joinDetached(thread); });
    // A thread that finished before the connection was made (its signal went to this job) is joined now.
    if (thread->isFinished()) joinDetached(thread);
  }
}

int BackgroundJob::detachedThreadCount() {
  return static_cast<int>(detachedThreads().threads.size());
}

void BackgroundJob::start(std::function<Delivery()> work) {
  start([work = std::move(work)](JobControl&) { return work(); });
}

void BackgroundJob::start(std::function<Delivery(JobControl&)> work) {
  for (auto& r : threads_) r.control->detach();  // a newer start supersedes work still running
  const int generation = ++generation_;
  running_ = true;
  if (overlap_ == Overlap::Serial && !threads_.empty()) {
    pending_ = std::move(work);
    pending_generation_ = generation;
    return;
  }
  launch(std::move(work), generation);
}

void BackgroundJob::launch(std::function<Delivery(JobControl&)> work, int generation) {
  auto control = std::make_shared<Control>();
  control->owner = this;
  control->generation = generation;
  auto delivery = std::make_shared<Delivery>();
  auto error = std::make_shared<QString>();
  auto was_cancelled = std::make_shared<bool>(false);
  QThread* thread = QThread::create([work = std::move(work), control, delivery, error, was_cancelled] {
    lowerThreadPriority();
    try {
      *delivery = work(*control);
    } catch (const JobCancelled&) {
      *was_cancelled = true;
    } catch (const std::exception& e) {
      *error = QString::fromStdString(e.what());
    } catch (...) {
      *error = QStringLiteral("unknown error");
    }
  });
  threads_.push_back({thread, control});
  connect(thread, &QThread::finished, this, [this, thread, generation, delivery, error, was_cancelled] {
    threads_.erase(
        std::remove_if(threads_.begin(), threads_.end(), [thread](const Running& r) { return r.thread == thread; }),
        threads_.end());
    thread->deleteLater();
    if (pending_ && threads_.empty()) {  // Serial: the newest start runs now
      auto next = std::move(pending_);
      pending_ = nullptr;
      launch(std::move(next), pending_generation_);
    }
    if (generation != generation_ || *was_cancelled) return;  // cancelled, or superseded by a newer start
    running_ = false;
    if (!error->isEmpty()) {
      emit failed(*error);
      return;
    }
    if (*delivery) (*delivery)();
    emit finished();
  });
  thread->start();
}

void BackgroundJob::cancel() {
  if (!running_) return;
  pending_ = nullptr;
  for (auto& r : threads_) r.control->detach();
  ++generation_;
  running_ = false;
  emit cancelled();
}

}  // namespace railflex::widgets
