#include "ui/widgets/run_controller.h"

namespace railflex::widgets {

class RunController::Observer final : public engine::RunObserver {
 public:
  // Engine thread.
  void onSample(double t, std::span<const double> values) override {
    std::lock_guard lock(mutex_);
    queue_.push_back({t, std::vector<double>(values.begin(), values.end())});
  }
  void onTrackDeformation(double t, double origin, const Eigen::VectorXd& q) override {
    std::lock_guard lock(mutex_);
    deformation_.t = t;
    deformation_.origin = origin;
    deformation_.q.assign(q.data(), q.data() + q.size());  // keeps its capacity: no allocation after the first
    has_deformation_ = true;
  }
  void onProgress(const Progress& p) override {
    std::lock_guard lock(mutex_);
    progress_ = p;
    has_progress_ = true;
  }
  bool stopRequested() const override { return control_.stopRequested(); }
  void waitWhilePaused() override { control_.waitWhilePaused(); }
  void finish(engine::RunOutcome outcome) {
    std::lock_guard lock(mutex_);
    outcome_ = std::move(outcome);
    done_ = true;
  }

  // GUI thread.
  bool takeDeformation(TrackDeformationSample& out) {
    std::lock_guard lock(mutex_);
    if (!has_deformation_) return false;
    out.t = deformation_.t;
    out.origin = deformation_.origin;
    out.q = deformation_.q;
    has_deformation_ = false;
    return true;
  }
  bool take(std::vector<RunSample>& samples, Progress& progress, bool& has_progress, engine::RunOutcome& outcome) {
    std::lock_guard lock(mutex_);
    samples.swap(queue_);
    queue_.clear();
    progress = progress_;
    has_progress = has_progress_;
    has_progress_ = false;
    if (done_) outcome = outcome_;
    return done_;
  }
  ControlledMonitor control_;

 private:
  mutable std::mutex mutex_;
  std::vector<RunSample> queue_;
  Progress progress_;
  bool has_progress_ = false;
  TrackDeformationSample deformation_;
  bool has_deformation_ = false;
  bool done_ = false;
  engine::RunOutcome outcome_;
};

RunController::RunController(QObject* parent) : QObject(parent) {
  timer_.setInterval(40);
  connect(&timer_, &QTimer::timeout, this, &RunController::drain);
}

RunController::~RunController() {
  if (observer_) observer_->control_.requestStop();
  if (worker_.joinable()) worker_.join();
}

void RunController::start(std::shared_ptr<const engine::Model> model, const std::filesystem::path& result_file) {
  if (isRunning()) return;
  model_ = std::move(model);
  observer_ = std::make_unique<Observer>();
  Observer* observer = observer_.get();
  const engine::Model* m = model_.get();
  worker_ = std::thread([m, observer, result_file] {
    engine::RunOutcome outcome;
    outcome.result_file = result_file;
    try {
      outcome = engine::runModel(*m, result_file, *observer);
    } catch (const std::exception& e) {
      outcome.status = engine::RunStatus::Failed;
      outcome.message = e.what();
    }
    observer->finish(std::move(outcome));
  });
  timer_.start();
}

void RunController::setPaused(bool paused) {
  if (observer_) observer_->control_.setPaused(paused);
}

bool RunController::isPaused() const {
  return observer_ && observer_->control_.paused();
}

void RunController::stop() {
  if (observer_) observer_->control_.requestStop();
}

void RunController::drain() {
  if (!observer_) return;
  std::vector<RunSample> samples;
  Progress progress;
  bool has_progress = false;
  engine::RunOutcome outcome;
  const bool done = observer_->take(samples, progress, has_progress, outcome);
  if (!samples.empty()) emit samplesArrived(samples);
  TrackDeformationSample deformation;
  if (observer_->takeDeformation(deformation)) emit trackDeformationArrived(deformation);
  if (has_progress) emit progressed(progress);
  if (done) {
    timer_.stop();
    worker_.join();  // the engine has returned: this does not wait
    emit finished(outcome);
  }
}

}  // namespace railflex::widgets
