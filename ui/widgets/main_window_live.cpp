// The main window's live results (docs/gui.md "Results"): a result file a running `railflex run` (or a
// killed one) is writing says status running; every second it is opened and read again on a
// worker, and what was flushed since reaches the browser, the plots and the playback slider. The GUI thread
// only swaps the new snapshot in.
#include <QLabel>
#include <QSlider>
#include <QTimer>

#include "core/base/error.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex::widgets {

void MainWindow::refreshLiveResults() {
  if (live_job_->isRunning()) return;  // the last read has not come back: skip a beat
  std::vector<std::shared_ptr<const OpenResult>> running;
  for (const auto& r : results_)
    if (r->isRunning()) running.push_back(r);
  if (running.empty()) return;
  live_job_->start([this, running]() -> BackgroundJob::Delivery {
    auto fresh = std::make_shared<std::vector<std::shared_ptr<const OpenResult>>>();
    for (const auto& r : running) {
      try {
        auto again = reloadResult(*r);
        if (again->time.size() != r->time.size() || again->info.status != r->info.status)
          fresh->push_back(std::move(again));
      } catch (const InputError&) {
        // Caught between the writes of a flush: the snapshot shown stays, the next beat reads it again.
      }
    }
    return [this, fresh] { onLiveResults(*fresh); };
  });
}

void MainWindow::onLiveResults(const std::vector<std::shared_ptr<const OpenResult>>& fresh) {
  for (const auto& r : fresh) {
    bool open = false;
    for (auto& old : results_)
      if (old->id == r->id) old = r, open = true;
    if (!open) continue;  // closed meanwhile
    browser_->updateResult(r);
    for (auto* p : plots()) p->replaceResult(r);
    if (playback_result_ && playback_result_->id == r->id && !r->time.empty()) {
      playback_result_ = r;
      const bool at_end = playback_->value() == playback_->maximum();
      playback_->setRange(0, static_cast<int>(r->time.size()) - 1);
      if (at_end) playback_->setValue(playback_->maximum());  // follows the run
    }
  }
}

}  // namespace railflex::widgets
