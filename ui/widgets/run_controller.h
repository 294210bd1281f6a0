#pragma once
// Runs a model on a worker thread and hands its samples and progress to the GUI thread.
// The engine thread only appends to a mutex-protected queue; a timer on the GUI thread drains it,
// so the GUI never waits on the engine and the engine never touches Qt or VTK objects.
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <QObject>
#include <QTimer>

#include "core/base/monitor.h"
#include "core/engine/run.h"

namespace railflex::widgets {

struct RunSample {
  double t = 0;
  std::vector<double> values;  // in Model::channels() order
};

// The newest elastic-track deformation of a run (engine::RunObserver::onTrackDeformation).
struct TrackDeformationSample {
  double t = 0;
  double origin = 0;      // route s of the moving section's start [m]
  std::vector<double> q;  // the track DOFs (track::ElasticTrack numbering)
};

class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;  // stops and joins a running engine

  void start(std::shared_ptr<const engine::Model> model, const std::filesystem::path& result_file);
  void setPaused(bool paused);
  void stop();
  bool isRunning() const { return worker_.joinable(); }
  bool isPaused() const;

 signals:
  void samplesArrived(const std::vector<railflex::widgets::RunSample>& samples);
  void progressed(const railflex::Progress& progress);
  // Elastic track only: the newest deformation since the last one (older ones in between are skipped,
  // the view only shows the latest).
  void trackDeformationArrived(const railflex::widgets::TrackDeformationSample& sample);
  void finished(const railflex::engine::RunOutcome& outcome);

 private:
  class Observer;
  void drain();

  std::unique_ptr<Observer> observer_;
  std::shared_ptr<const engine::Model> model_;
  std::thread worker_;
  QTimer timer_;
};

}  // namespace railflex::widgets
