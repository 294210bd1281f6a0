// The main window's playback of an opened result file (docs/gui.md "Results"): the run's model is rebuilt
// from the scenario the file stores (/run/scenario, its files found as `railflex export --vtk` finds them,
// ui/scene/run_model.h) on a worker, the 3D view shows it, and each slider position reads that one output
// sample of the pose channels from the file: the run is never held in memory.
#include <algorithm>
#include <cmath>

#include <QLabel>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>

#include "ui/scene/run_model.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_plot_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

std::shared_ptr<const OpenResult> MainWindow::playedResult() const {
  return playback_model_ && samples_.empty() ? playback_result_ : nullptr;
}

void MainWindow::playResult(std::shared_ptr<const OpenResult> result) {
  playback_result_ = result;
  playback_model_.reset();
  {
    const QSignalBlocker block(playback_);
    playback_->setRange(0, static_cast<int>(result->time.size()) - 1);
    playback_->setValue(playback_->maximum());
    playback_->setEnabled(true);
    playback_label_->setText(tr("t = %1 s").arg(result->time.back(), 0, 'f', 3));
  }
  playback_job_->start([this, result]() -> BackgroundJob::Delivery {
    const auto scenario_file = scene::runScenarioFile(result->file, result->info);
    std::shared_ptr<const engine::Model> model = scene::runModel(result->file, result->info, scenario_file);
    return [this, result, model] {
      // The scene is built on the GUI thread (its VTK objects belong to the view): a little later, so that
      // it does not run back to back with the first plot's delivery of the same file and the GUI breathes
      // in between (ResultsGui.AKilledRunsFileOpensAndSaysSo measures the largest gap).
      QTimer::singleShot(30, this, [this, result, model] {
        // Another result, or a run, since (a newer read of the same result, live_results, is the same).
        if (!playback_result_ || playback_result_->id != result->id || !samples_.empty()) return;
        playback_model_ = model;
        playback_paths_.clear();
        for (const auto& c : model->channels()) playback_paths_.push_back(c.path);
        scene_.build(*model);
        onPlayback(playback_->value());
        statusBar()->showMessage(tr("The 3D view plays %1").arg(result->label), 8000);
      });
    };
  });
}

void MainWindow::showResultSample(size_t index) {
  if (!playback_model_ || !playback_result_ || index >= playback_result_->time.size()) return;
  const auto values = playback_result_->reader->readSample(playback_paths_, index);
  // A file still being written may hold a sample in some datasets only: keep the last pose then.
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); })) return;
  scene_.setPose(playback_result_->time[index], values);
}

}  // namespace railflex::widgets
