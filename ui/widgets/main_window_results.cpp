// The main window's results (docs/gui.md "Results"): opening result files in the background, the runs of the
// open scenario, the plot docks and their picture and data export. Kept apart from main_window.cpp, which
// builds the editor itself.
#include <limits>

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>

#include "core/engine/model.h"
#include "core/results/result_display.h"
#include "ui/widgets/action_icons.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_plot_panel.h"
#include "ui/widgets/scenario_document.h"

namespace railflex::widgets {

void MainWindow::createResultActions(QMenu* file_menu) {
  open_result_action_ = file_menu->addAction(actionIcon("open-result"), tr("Open R&esult..."), this, [this] {
    const QString dir = document_->file().empty() ? QDir::currentPath() : toQString(document_->file().parent_path());
    const QString f = QFileDialog::getOpenFileName(this, tr("Open result file"), dir,
                                                   tr("Result files (*.h5 *.hdf5);;All files (*)"));
    if (!f.isEmpty()) openResult(f);
  });
  open_result_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  open_result_action_->setToolTip(tr("Open a result file for plotting and playback (Ctrl+Shift+O)"));
  close_result_action_ = file_menu->addAction(tr("C&lose Result"), this, [this] {
    if (const int id = browser_->currentResultId(); id >= 0) closeResult(id);
  });
  close_result_action_->setToolTip(tr("Close the result selected in the Results panel"));
  close_result_action_->setEnabled(false);
  connect(browser_, &ResultBrowser::closeRequested, this, &MainWindow::closeResult);
  connect(browser_, &ResultBrowser::xAxisRequested, this, [this](const QString& path) {
    PlotPanel* plot = current_plot_ ? current_plot_.data() : newPlot();
    plot->setXAxis(path.toStdString());
  });
  live_timer_ = new QTimer(this);
  live_timer_->setInterval(1000);
  connect(live_timer_, &QTimer::timeout, this, &MainWindow::refreshLiveResults);
  live_timer_->start();
  connect(playback_job_, &BackgroundJob::failed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("No 3D playback of the result: %1").arg(message), 15000);
  });
}

std::filesystem::path MainWindow::runFolder(QString* why) const {
  const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss-zzz");
  const std::string stem = document_->file().empty() ? "untitled" : document_->file().stem().string();
  const QByteArray root = qgetenv("RAILFLEX_RESULTS_ROOT");
  if (!root.isEmpty()) return std::filesystem::path(root.toStdString()) / (stem + "-" + stamp.toStdString());
  if (!document_->file().empty()) {
    const auto folder = results::runFolder(document_->file(), stamp.toStdString());
    if (QDir().mkpath(toQString(folder.parent_path())) && QFileInfo(toQString(folder.parent_path())).isWritable())
      return folder;
    if (why) *why = tr("%1 cannot be written: the results go to the temp folder").arg(toQString(folder.parent_path()));
  } else if (why) {
    *why = tr("The scenario is not saved: the results go to the temp folder (save it to keep them beside it)");
  }
  return std::filesystem::path(QDir::temp().filePath("railflex-runs").toStdString()) /
         (stem + "-" + stamp.toStdString());
}

void MainWindow::openResult(const QString& file) {
  showEditor();  // the result opens beside the scenario shown
  loadResultFile(file, true);
}

void MainWindow::loadResultFile(const QString& file, bool announce) {
  const std::filesystem::path path = QFileInfo(file).absoluteFilePath().toStdString();
  const int id = next_result_id_++;
  if (announce) status_text_->setText(tr("Reading %1...").arg(file));
  result_job_->start([this, path, id, announce]() -> BackgroundJob::Delivery {
    std::shared_ptr<const OpenResult> result = loadResult(path, id);
    return [this, result, announce] { onResultLoaded(result, announce); };
  });
}

void MainWindow::onResultLoaded(std::shared_ptr<const OpenResult> result, bool announce) {
  // The same file opened again replaces the older copy (a running file shows what was flushed since).
  for (const auto& old : std::vector(results_))
    if (old->file == result->file) closeResult(old->id);
  results_.push_back(result);
  close_result_action_->setEnabled(true);
  browser_->addResult(result);
  results_dock_->show();
  QString text = tr("Opened %1: %2, %3 channels, %4 samples")
                     .arg(result->label, QString::fromStdString(result->info.status))
                     .arg(result->channels.size())
                     .arg(result->time.size());
  if (result->isRunning()) text += tr(" (the run is still being written or was killed: what was flushed is shown)");
  if (announce) status_text_->setText(text);
  applyPlotLayout(result);
  // With no run of its own shown, the playback slider plays the opened result (3D view and time marker).
  if (samples_.empty() && !result->time.empty()) playResult(result);
}

void MainWindow::closeResult(int result_id) {
  const auto result = openResultById(result_id);
  if (!result) return;
  browser_->removeResult(result_id);
  for (auto* p : plots()) p->removeResult(result_id);
  std::erase(results_, result);
  close_result_action_->setEnabled(!results_.empty());
  if (playback_result_ == result) {
    playback_result_.reset();
    playback_job_->cancel();
    const bool played = playback_model_ != nullptr;
    playback_model_.reset();
    playback_->setEnabled(false);
    playback_label_->setText(tr("t = -"));
    for (auto* p : plots()) p->setTimeMarker(std::numeric_limits<double>::quiet_NaN());
    if (played) rebuildScene();  // the 3D view shows the scenario again
  }
  status_text_->setText(tr("Closed %1").arg(result->label));
}

std::shared_ptr<const OpenResult> MainWindow::openResultById(int id) const {
  for (const auto& r : results_)
    if (r->id == id) return r;
  return nullptr;
}

bool MainWindow::isLoadingResults() const {
  return result_job_->isRunning() || runs_job_->isRunning();
}

PlotPanel* MainWindow::currentPlot() const {
  return current_plot_;
}

int MainWindow::runsListed() const {
  return browser_->runList()->topLevelItemCount();
}

std::vector<PlotPanel*> MainWindow::plots() const {
  std::vector<PlotPanel*> out;
  for (const auto& dock : plot_docks_)
    if (dock)
      if (auto* p = qobject_cast<PlotPanel*>(dock->widget())) out.push_back(p);
  return out;
}

PlotPanel* MainWindow::newPlot() {
  auto* panel = new PlotPanel(this);
  panel->setUnits(preferences_.units);
  panel->setResolver([this](int id) { return openResultById(id); });
  auto* dock = new QDockWidget(tr("Plot %1").arg(++plot_number_), this);
  dock->setObjectName(QString("plot-dock-%1").arg(plot_number_));
  dock->setAttribute(Qt::WA_DeleteOnClose);
  dock->setWidget(panel);
  dock->setMinimumHeight(220);
  QDockWidget* previous = nullptr;
  for (const auto& d : plot_docks_)
    if (d) previous = d;
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  if (previous) tabifyDockWidget(previous, dock);
  dock->show();
  dock->raise();
  plot_docks_.push_back(dock);
  connect(panel, &PlotPanel::activated, this, [this, panel] { setCurrentPlot(panel); });
  connect(dock, &QDockWidget::visibilityChanged, this, [this, panel](bool visible) {
    if (visible) setCurrentPlot(panel);
  });
  if (playback_->isEnabled()) {
    const QString label = playback_label_->text();
    // The marker starts where the slider stands.
    onPlayback(playback_->value());
    playback_label_->setText(label);
  }
  setCurrentPlot(panel);
  return panel;
}

void MainWindow::setCurrentPlot(PlotPanel* plot) {
  current_plot_ = plot;
  const QSignalBlocker block(psd_action_);
  psd_action_->setChecked(plot && plot->isPsd());
}

void MainWindow::plotChannel(int result_id, const QString& path) {
  auto result = openResultById(result_id);
  if (!result) return;
  PlotPanel* plot = current_plot_ ? current_plot_.data() : newPlot();
  plot->addChannel(std::move(result), path.toStdString());
}

void MainWindow::refreshRuns() {
  const auto scenario = document_->file();
  if (scenario.empty()) {
    browser_->setRuns({}, {});
    return;
  }
  const auto parsed = document_->scenario();
  const std::string output = parsed ? parsed->output.file : std::string("results.h5");
  const QString name = toQString(scenario.filename());
  const std::filesystem::path root = qEnvironmentVariable("RAILFLEX_RESULTS_ROOT").toStdString();
  runs_job_->start([this, scenario, output, name, root]() -> BackgroundJob::Delivery {
    auto runs = std::make_shared<std::vector<results::RunEntry>>(results::listRuns(scenario, output, 20, root));
    return [this, runs, name] { browser_->setRuns(*runs, name); };
  });
}

void MainWindow::exportPlotPicture() {
  if (!current_plot_) return;
  const QString f = QFileDialog::getSaveFileName(this, tr("Export plot picture"), QDir::currentPath() + "/plot.png",
                                                 tr("PNG images (*.png);;SVG drawings (*.svg)"));
  if (f.isEmpty()) return;
  const QString error =
      f.endsWith(".svg", Qt::CaseInsensitive) ? current_plot_->exportSvg(f) : current_plot_->exportPng(f);
  if (!error.isEmpty())
    QMessageBox::warning(this, tr("Cannot export"), error);
  else
    status_text_->setText(tr("Picture written to %1").arg(f));
}

void MainWindow::exportPlotData() {
  if (!current_plot_) return;
  const QString f = QFileDialog::getSaveFileName(this, tr("Export plot data"), QDir::currentPath() + "/plot.csv",
                                                 tr("CSV files (*.csv)"));
  if (f.isEmpty()) return;
  auto* plot = current_plot_.data();
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection =
      connect(plot, &PlotPanel::csvExported, this, [this, connection](const QString& file, const QString& error) {
        disconnect(*connection);
        if (!error.isEmpty())
          QMessageBox::warning(this, tr("Cannot export"), error);
        else
          status_text_->setText(tr("Data written to %1").arg(file));
      });
  plot->exportCsv(f);
}

}  // namespace railflex::widgets
