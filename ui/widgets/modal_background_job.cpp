#include "ui/widgets/modal_background_job.h"

#include <algorithm>
#include <exception>
#include <memory>

#include <QThread>

namespace railflex::widgets {

ModalBackgroundJob::ModalBackgroundJob(QObject* parent) : QObject(parent) {}

ModalBackgroundJob::~ModalBackgroundJob() {
  for (QThread* t : threads_) {
    t->wait();
    delete t;
  }
}

void ModalBackgroundJob::start(std::function<Delivery()> work) {
  const int generation = ++generation_;
  running_ = true;
  auto delivery = std::make_shared<Delivery>();
  auto error = std::make_shared<QString>();
  QThread* thread = QThread::create([work = std::move(work), delivery, error] {
    try {
      *delivery = work();
    } catch (const std::exception& e) {
      *error = QString::fromStdString(e.what());
    } catch (...) {
      *error = QStringLiteral("unknown error");
    }
  });
  threads_.push_back(thread);
  connect(thread, &QThread::finished, this, [this, thread, generation, delivery, error] {
    threads_.erase(std::remove(threads_.begin(), threads_.end(), thread), threads_.end());
    thread->deleteLater();
    if (generation != generation_) return;  // cancelled, or superseded by a newer start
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

void ModalBackgroundJob::cancel() {
  if (!running_) return;
  ++generation_;
  running_ = false;
  emit cancelled();
}

}  // namespace railflex::widgets
