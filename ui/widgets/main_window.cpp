#include "ui/widgets/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSlider>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "core/engine/model.h"
#include "core/engine/wheelset_reduction.h"
#include "core/results/result_display.h"
#include "ui/scene/track_structure_view.h"
#include "ui/widgets/about_text.h"
#include "ui/widgets/action_icons.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/example_catalog.h"
#include "ui/widgets/modal_import_wizard.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/plot_layout.h"
#include "ui/widgets/preferences_dialog.h"
#include "ui/widgets/profile_window.h"
#include "ui/widgets/property_editor.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_plot_panel.h"
#include "ui/widgets/scenario_document.h"
#include "ui/widgets/scenario_tree.h"
#include "ui/widgets/track_document.h"
#include "ui/widgets/track_layout_editor.h"
#include "ui/widgets/track_structure_panel.h"
#include "ui/widgets/vehicle_editor_actions.h"
#include "ui/widgets/vtk_opengl_widget.h"
#include "ui/widgets/welcome_page.h"
#include "ui/widgets/wheelset_editor.h"

namespace railflex::widgets {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      document_(new ScenarioDocument(this)),
      playback_job_(new BackgroundJob(this)),
      result_job_(new BackgroundJob(this)),
      runs_job_(new BackgroundJob(this, BackgroundJob::Overlap::Serial)),
      live_job_(new BackgroundJob(this, BackgroundJob::Overlap::Serial)),
      reduction_job_(new BackgroundJob(this)) {
  preferences_ = Preferences::load();
  // No window icon of its own: the application's (app/gui/main.cpp) is the one shown.
  setAcceptDrops(true);
  createLayout();
  createActions();
  connect(document_, &ScenarioDocument::documentReset, this, &MainWindow::onDocumentReset);
  // Queued: an edit arrives from inside the editor's own signal; refresh after it returns.
  connect(document_, &ScenarioDocument::valueChanged, this, &MainWindow::onValueChanged, Qt::QueuedConnection);
  connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(&runner_, &RunController::samplesArrived, this, &MainWindow::onSamples);
  connect(&runner_, &RunController::trackDeformationArrived, this, &MainWindow::onTrackDeformation);
  connect(&runner_, &RunController::progressed, this, &MainWindow::onProgress);
  connect(&runner_, &RunController::finished, this, &MainWindow::onFinished);
  resize(1440, 900);
  newPlot();  // Plot 1, empty: where channels of the Results panel go
  welcome_->setActions(new_action_, open_action_, open_result_action_);
  welcome_->setExamples(listExamples(findExamplesFolder(QCoreApplication::applicationDirPath())));
  updateRecentMenu();
  applyPreferences(preferences_);
  restoreSession();
}

MainWindow::~MainWindow() {
  runner_.stop();
  // The renderers belong to the scene objects, which outlive the views' windows.
  scene_view_->renderWindow()->RemoveRenderer(scene_.renderer());
}

void MainWindow::createLayout() {
  tree_ = new ScenarioTree(document_, this);
  properties_ = new PropertyEditor(document_, this);
  scene_view_ = new VtkOpenGLWidget(this);
  plot_view_ = new VtkOpenGLWidget(this);
  scene_view_->renderWindow()->AddRenderer(scene_.renderer());
  plot_.view()->SetRenderWindow(plot_view_->renderWindow());
  auto chart_style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  chart_style->SetScene(plot_.view()->GetScene());
  plot_view_->setInteractorStyle(chart_style);
  scene_view_->setToolTip(tr("Left drag: rotate    Middle drag or Shift+left: pan    Wheel or right drag: zoom"));

  // Playback bar under the 3D view.
  auto* view_panel = new QWidget(this);
  auto* view_layout = new QVBoxLayout(view_panel);
  view_layout->setContentsMargins(0, 0, 0, 0);
  view_layout->setSpacing(2);
  view_layout->addWidget(scene_view_, 1);
  auto* bar = new QHBoxLayout();
  bar->setContentsMargins(6, 0, 6, 2);
  bar->addWidget(new QLabel(tr("Playback"), this));
  playback_ = new QSlider(Qt::Horizontal, this);
  playback_->setEnabled(false);
  playback_->setToolTip(tr("Time of the finished run shown in the 3D view"));
  playback_label_ = new QLabel(tr("t = -"), this);
  playback_label_->setMinimumWidth(110);
  bar->addWidget(playback_, 1);
  bar->addWidget(playback_label_);
  view_layout->addLayout(bar);
  connect(playback_, &QSlider::valueChanged, this, &MainWindow::onPlayback);

  auto* help = new QLabel(this);
  help->setWordWrap(true);
  help->setTextFormat(Qt::RichText);
  help->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  help->setMargin(6);
  help->setFrameShape(QFrame::StyledPanel);
  help->setMinimumHeight(90);
  connect(properties_, &PropertyEditor::fieldHelp, help, &QLabel::setText);
  auto* property_split = new QSplitter(Qt::Vertical, this);
  property_split->setObjectName("property-split");
  property_split->addWidget(properties_);
  property_split->addWidget(help);
  property_split->setStretchFactor(0, 3);
  property_split->setStretchFactor(1, 1);
  property_split->setSizes({380, 150});

  auto* tree_split = new QSplitter(Qt::Horizontal, this);
  tree_split->setObjectName("tree-split");
  tree_split->addWidget(tree_);
  tree_split->addWidget(property_split);
  tree_split->addWidget(view_panel);
  tree_split->setStretchFactor(0, 0);
  tree_split->setStretchFactor(1, 0);
  tree_split->setStretchFactor(2, 1);
  tree_split->setSizes({230, 380, 830});

  auto* main_split = new QSplitter(Qt::Vertical, this);
  main_split->setObjectName("main-split");
  main_split->addWidget(tree_split);
  main_split->addWidget(plot_view_);
  main_split->setStretchFactor(0, 3);
  main_split->setStretchFactor(1, 2);
  main_split->setSizes({540, 300});
  editor_ = main_split;
  welcome_ = new WelcomePage(this);
  connect(welcome_, &WelcomePage::fileChosen, this, [this](const QString& f) {
    if (maybeSave()) openFile(f);
  });
  stack_ = new QStackedWidget(this);
  stack_->addWidget(main_split);
  stack_->addWidget(welcome_);
  setCentralWidget(stack_);

  // Results: the channel browser, the Runs list and the run information (right); plots dock at the bottom.
  browser_ = new ResultBrowser(this);
  results_dock_ = new QDockWidget(tr("Results"), this);
  results_dock_->setObjectName("results-dock");
  results_dock_->setWidget(browser_);
  addDockWidget(Qt::RightDockWidgetArea, results_dock_);
  resizeDocks({results_dock_}, {340}, Qt::Horizontal);
  connect(browser_, &ResultBrowser::channelActivated, this, &MainWindow::plotChannel);
  connect(browser_, &ResultBrowser::runOpenRequested, this, &MainWindow::openResult);
  connect(browser_, &ResultBrowser::refreshRunsRequested, this, &MainWindow::refreshRuns);
  connect(result_job_, &BackgroundJob::failed, this, [this](const QString& message) {
    status_text_->setText(tr("Cannot open the result file"));
    QMessageBox::warning(this, tr("Cannot open the result file"), message);
  });

  status_text_ = new QLabel(tr("Ready"), this);
  output_label_ = new QLabel(this);
  output_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->setFormat("%p%");
  statusBar()->addWidget(status_text_, 1);
  statusBar()->addPermanentWidget(output_label_);
  statusBar()->addPermanentWidget(progress_);

  connect(tree_, &ScenarioTree::objectSelected, this, [this](const QString& pointer) {
    properties_->showObject(pointer.toStdString());
    scene_.highlight(pointer.toStdString());
    scene_view_->render();
  });
  // Clicking an object in the 3D view selects it in the tree (which highlights it and shows its fields).
  connect(scene_view_, &VtkOpenGLWidget::clicked, this, [this](int x, int y) {
    const std::string pointer = scene_.pick(x, y);
    if (!pointer.empty()) tree_->selectPointer(pointer);
  });
  connect(properties_, &PropertyEditor::statusMessage, this,
          [this](const QString& text) { statusBar()->showMessage(text, 6000); });
}

void MainWindow::createActions() {
  auto* file = menuBar()->addMenu(tr("&File"));
  auto* new_action = file->addAction(actionIcon("new"), tr("&New"), this, [this] {
    if (maybeSave()) newScenario();
  });
  new_action->setShortcut(QKeySequence::New);
  new_action->setToolTip(tr("A new scenario: one wheelset, every field at its default (Ctrl+N)"));
  new_action_ = new_action;
  auto* open_action = file->addAction(actionIcon("open"), tr("&Open..."), this, [this] {
    if (!maybeSave()) return;
    const QString dir = document_->file().empty() ? QDir::currentPath() : toQString(document_->file().parent_path());
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Open scenario"), dir, tr("Scenarios (*.json);;All files (*)"));
    if (!f.isEmpty()) openFile(f);
  });
  open_action->setShortcut(QKeySequence::Open);
  open_action->setToolTip(tr("Open a scenario file (Ctrl+O)"));
  open_action_ = open_action;
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(tr("&Welcome Page"), this, &MainWindow::showWelcomePage)->setObjectName("welcome_page");
  createResultActions(file);
  save_action_ = file->addAction(actionIcon("save"), tr("&Save"), this, [this] { save(); });
  save_action_->setShortcut(QKeySequence::Save);
  auto* save_as = file->addAction(tr("Save &As..."), this, [this] { saveAs(); });
  save_as->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  auto* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  auto* edit = menuBar()->addMenu(tr("&Edit"));
  auto* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(actionIcon("undo"));
  auto* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  redo->setIcon(actionIcon("redo"));
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  auto* preferences = edit->addAction(tr("&Preferences..."), this, &MainWindow::openPreferences);
  preferences->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
  preferences->setMenuRole(QAction::PreferencesRole);
  preferences->setObjectName("preferences");

  vehicle_actions_ = new VehicleEditorActions(document_, tree_, this);
  menuBar()->addMenu(vehicle_actions_->menu());

  auto* sim = menuBar()->addMenu(tr("&Simulation"));
  run_action_ = sim->addAction(actionIcon("run"), tr("&Run"), this, &MainWindow::startRun);
  run_action_->setShortcut(Qt::Key_F5);
  run_action_->setToolTip(tr("Run the simulation (F5)"));
  pause_action_ = sim->addAction(actionIcon("pause"), tr("&Pause"));
  pause_action_->setCheckable(true);
  pause_action_->setShortcut(Qt::Key_F6);
  pause_action_->setToolTip(tr("Pause / resume the run (F6)"));
  connect(pause_action_, &QAction::toggled, this, [this](bool paused) {
    runner_.setPaused(paused);
    status_text_->setText(paused ? tr("Paused") : tr("Running..."));
  });
  stop_action_ = sim->addAction(actionIcon("stop"), tr("S&top"), this, [this] {
    if (reduction_job_->isRunning()) {
      reduction_job_->cancel();
      return;
    }
    runner_.setPaused(false);
    runner_.stop();
    status_text_->setText(tr("Stopping..."));
  });
  stop_action_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  stop_action_->setToolTip(tr("Stop the run and keep its results (Shift+F5)"));

  auto* view = menuBar()->addMenu(tr("&View"));
  auto* reset = view->addAction(actionIcon("reset-view"), tr("&Reset view"), this,
                                [this] { setCamera(scene::CameraPreset::Perspective); });
  reset->setShortcut(Qt::Key_R | Qt::CTRL);
  view->addAction(tr("&Front"), this, [this] { setCamera(scene::CameraPreset::Front); })->setObjectName("camera_front");
  view->addAction(tr("&Side"), this, [this] { setCamera(scene::CameraPreset::Side); })->setObjectName("camera_side");
  view->addAction(tr("&Top"), this, [this] { setCamera(scene::CameraPreset::Top); })->setObjectName("camera_top");
  auto* follow = view->addAction(tr("Camera &follows wheelset"));
  follow->setCheckable(true);
  follow->setChecked(true);
  connect(follow, &QAction::toggled, this, [this](bool on) { scene_.setFollow(on); });

  auto* plot = menuBar()->addMenu(tr("&Plot"));
  plot->addAction(tr("&New Plot"), this, [this] { newPlot(); })
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
  psd_action_ = plot->addAction(tr("Power &Spectral Density"));
  psd_action_->setCheckable(true);
  psd_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
  psd_action_->setToolTip(tr("Show the current plot's channels as their PSD on log axes (Ctrl+Shift+F)"));
  connect(psd_action_, &QAction::toggled, this, [this](bool on) {
    if (current_plot_) current_plot_->setPsd(on);
  });
  plot->addAction(tr("&Reset Zoom"), this,
                  [this] {
                    if (current_plot_) current_plot_->resetZoom();
                  })
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  plot->addAction(tr("&Clear Plot"), this, [this] {
    if (current_plot_) current_plot_->clear();
  });
  plot->addSeparator();
  plot->addAction(tr("Export &Picture (PNG, SVG)..."), this, &MainWindow::exportPlotPicture)
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  plot->addAction(tr("Export &Data (CSV)..."), this, &MainWindow::exportPlotData)
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_E));
  plot->addSeparator();
  auto* results_toggle = results_dock_->toggleViewAction();
  results_toggle->setText(tr("&Results Panel"));
  results_toggle->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
  plot->addAction(results_toggle);
  plot->addAction(tr("&Find Channel"), this,
                  [this] {
                    results_dock_->show();
                    browser_->setCurrentIndex(0);
                    browser_->filter()->setFocus();
                    browser_->filter()->selectAll();
                  })
      ->setShortcut(QKeySequence::Find);

  auto* tools_menu = menuBar()->addMenu(tr("&Tools"));
  tools_menu->addAction(tr("&Profile View..."), this, &MainWindow::openProfileView)
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
  auto* track_layout = tools_menu->addAction(tr("&Track Layout..."), this, &MainWindow::openTrackLayout);
  track_layout->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T));
  tools_menu->addAction(tr("&Wheelset Model..."), this, &MainWindow::openWheelsetEditor)
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
  tools_menu->addAction(tr("Import &Modal Model..."), this, &MainWindow::openModalImport)
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));

  auto* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About RailFlex"), this, [this] { QMessageBox::about(this, tr("About RailFlex"), aboutText()); });

  auto* tools = addToolBar(tr("Main"));
  tools->setObjectName("main-toolbar");
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tools->addAction(new_action);
  tools->addAction(open_action);
  tools->addAction(open_result_action_);
  tools->addAction(save_action_);
  tools->addSeparator();
  tools->addAction(undo);
  tools->addAction(redo);
  tools->addSeparator();
  tools->addAction(run_action_);
  tools->addAction(pause_action_);
  tools->addAction(stop_action_);
  tools->addSeparator();
  tools->addAction(reset);
  tools->addWidget(new QLabel(tr("  Displacements x "), this));
  scale_ = new QDoubleSpinBox(this);
  scale_->setRange(1, 1000);
  scale_->setDecimals(0);
  scale_->setValue(preferences_.magnification);
  scale_->setToolTip(
      tr("The 3D view draws displacements, yaw and roll magnified by this factor (positions along the track and the "
         "spin stay true)"));
  tools->addWidget(scale_);
  scene_.setDisplacementScale(scale_->value());
  connect(scale_, &QDoubleSpinBox::valueChanged, this, [this](double k) {
    scene_.setDisplacementScale(k);
    scene_view_->render();
  });
  updateActions();
}

void MainWindow::openTrackLayout() {
  // One editor, on the scenario's own track: its edits are edits of the scenario (undoable here too).
  if (track_editor_) {
    track_editor_->raise();
    track_editor_->activateWindow();
    return;
  }
  track_editor_ = new TrackLayoutEditor(this);
  track_editor_->setAttribute(Qt::WA_DeleteOnClose);
  syncTrackEditor();
  connect(track_editor_, &TrackLayoutEditor::trackEdited, this,
          [this](const nlohmann::json& track) { document_->edit("/track", track, tr("Edit track layout")); });
  track_editor_->show();
}

void MainWindow::syncTrackEditor() {
  if (!track_editor_) return;
  const nlohmann::json track = document_->value("/track");
  if (track.is_object() && track == track_editor_->document()->json()) return;  // its own edit coming back
  const auto dir = document_->file().parent_path();
  track_editor_->setTrack(track.is_object() ? track : TrackLayoutEditor::defaultTrack(), dir);
}

void MainWindow::openWheelsetEditor() {
  auto* editor = new WheelsetEditor(this);
  editor->setAttribute(Qt::WA_DeleteOnClose);
  editor->show();
}

void MainWindow::setCamera(scene::CameraPreset preset) {
  scene_.setCameraPreset(preset);
  scene_view_->render();
}

void MainWindow::updateTitle() {
  const QString name = document_->file().empty() ? tr("untitled") : toQString(document_->file().filename());
  setWindowTitle(tr("%1[*] - RailFlex").arg(name));
  setWindowModified(document_->isModified());
}

void MainWindow::updateActions() {
  const bool running = runner_.isRunning();
  run_action_->setEnabled(!running);
  pause_action_->setEnabled(running);
  stop_action_->setEnabled(running);
  if (!running && pause_action_->isChecked()) {
    const QSignalBlocker block(pause_action_);
    pause_action_->setChecked(false);
  }
  properties_->setEnabled(!running);
}

void MainWindow::newScenario() {
  document_->reset(ScenarioDocument::defaultDocument(), {});
  status_text_->setText(tr("New scenario"));
  showEditor();
}

bool MainWindow::openFile(const QString& file) {
  try {
    document_->open(file.toStdString());
  } catch (const InputError& e) {
    showIssues(tr("Cannot open %1").arg(file), e.issues());
    return false;
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot open"), tr("%1:\n%2").arg(file, e.what()));
    return false;
  }
  rememberFile(QFileInfo(file).absoluteFilePath());
  showEditor();
  status_text_->setText(tr("Opened %1").arg(file));
  const auto issues = document_->issues();
  if (!issues.empty()) showIssues(tr("%1 has problems").arg(QFileInfo(file).fileName()), issues);
  return true;
}

bool MainWindow::maybeSave() {
  if (!document_->isModified()) return true;
  const auto answer =
      QMessageBox::warning(this, tr("Unsaved changes"), tr("The scenario has unsaved changes. Save them?"),
                           QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

bool MainWindow::save() {
  if (document_->file().empty()) return saveAs();
  try {
    document_->saveAs(document_->file());
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot save"), e.what());
    return false;
  }
  status_text_->setText(tr("Saved %1").arg(toQString(document_->file())));
  savePlotLayout();
  updateTitle();
  return true;
}

bool MainWindow::saveAs() {
  QString f = QFileDialog::getSaveFileName(
      this, tr("Save scenario"),
      document_->file().empty() ? QDir::currentPath() + "/scenario.json" : toQString(document_->file()),
      tr("Scenarios (*.json)"));
  if (f.isEmpty()) return false;
  if (!f.endsWith(".json")) f += ".json";
  try {
    document_->saveAs(f.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot save"), e.what());
    return false;
  }
  rememberFile(QFileInfo(f).absoluteFilePath());
  status_text_->setText(tr("Saved %1").arg(f));
  savePlotLayout();
  updateTitle();
  return true;
}

void MainWindow::rememberFile(const QString& file) {
  addRecentFile(file);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList files = recentFiles();
  for (const QString& f : files) {
    recent_menu_->addAction(f, this, [this, f] {
      if (maybeSave()) openFile(f);
    });
  }
  recent_menu_->setEnabled(!files.isEmpty());
  welcome_->setRecentFiles(files);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (runner_.isRunning()) {
    const auto answer = QMessageBox::question(
        this, tr("Run in progress"), tr("A simulation is running. Stop it and close? (Its results so far are kept.)"));
    if (answer != QMessageBox::Yes) {
      event->ignore();
      return;
    }
    runner_.setPaused(false);
    runner_.stop();
  }
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  saveSession();
  event->accept();
}

void MainWindow::onDocumentReset() {
  refreshRuns();
  plot_layout_pending_ = !document_->file().empty() && std::filesystem::exists(plotLayoutFile(document_->file()));
  samples_.clear();
  playback_result_.reset();
  playback_model_.reset();
  last_outcome_.reset();
  playback_->setEnabled(false);
  playback_label_->setText(tr("t = -"));
  tree_->rebuild();
  tree_->selectPointer("/vehicle/wheelsets/0");
  syncTrackEditor();
  rebuildScene();
  updateTitle();
}

void MainWindow::onValueChanged() {
  syncTrackEditor();
  const std::string selected = tree_->selectedPointer();
  tree_->rebuild();
  tree_->selectPointer(selected);
  properties_->refresh();
  if (!runner_.isRunning()) rebuildScene();
  updateTitle();
  const auto issues = document_->issues();
  status_text_->setText(issues.empty() ? tr("Scenario valid")
                                       : tr("%n problem(s): %1", "", static_cast<int>(issues.size()))
                                             .arg(QString::fromStdString(issues.front().toString())));
}

void MainWindow::rebuildScene() {
  const auto scenario = document_->scenario();
  if (!scenario) return;  // keep the last valid picture while the document has problems
  std::vector<engine::Channel> channels;
  std::shared_ptr<const engine::Model> model;
  // An elastic wheelset geometry not reduced yet is reduced when the run starts, not on every edit.
  if (engine::pendingReductions(*scenario).empty()) try {
      model = engine::Model::finalize(*scenario);
      channels = model->channels();
    } catch (const std::exception&) {
    }
  if (model)
    scene_.build(*model);
  else
    scene_.build(*scenario, channels);
  std::vector<std::string> names;
  for (const auto& w : scenario->wheelsets) names.push_back(w.name);
  scene_.highlight(tree_->selectedPointer());
  for (const auto& warning : scene_.warnings()) statusBar()->showMessage(QString::fromStdString(warning), 10000);
  samples_.clear();
  playback_model_.reset();  // the view shows the scenario edited, no longer a result's run
  configureRunPlot(channels, names, scenario->simulation.end_time);
  playback_->setEnabled(false);
  scene_view_->render();
  plot_view_->render();
}

void MainWindow::showIssues(const QString& title, const std::vector<Issue>& issues) {
  QString text;
  for (const auto& issue : issues) {
    text += "<li><b>" +
            (issue.location.empty() ? tr("(file)") : QString::fromStdString(issue.location).toHtmlEscaped()) +
            "</b>: " + QString::fromStdString(issue.message).toHtmlEscaped() + "</li>";
  }
  QMessageBox box(QMessageBox::Warning, title,
                  tr("<p>%n problem(s):</p><ul>%1</ul>", "", static_cast<int>(issues.size())).arg(text),
                  QMessageBox::Ok, this);
  box.exec();
  // Point at the first offending field.
  if (!issues.empty() && !issues.front().location.empty() && issues.front().location[0] == '/') {
    tree_->selectPointer(issues.front().location);
    properties_->selectField(issues.front().location);
  }
}

bool MainWindow::isReducing() const {
  return reduction_job_->isRunning();
}

QString MainWindow::statusText() const {
  return status_text_->text();
}

void MainWindow::reduceWheelsetsThenRun(const model::Scenario& scenario, const std::vector<size_t>& pending) {
  run_action_->setEnabled(false);
  stop_action_->setEnabled(true);
  progress_->setRange(0, 0);  // busy: the eigen-solve reports no fraction
  status_text_->setText(tr("Reducing the elastic wheelset geometry (first run only, then cached)..."));
  auto done = [this](const QString& message) {
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    status_text_->setText(message);
    updateActions();
  };
  auto connections = std::make_shared<std::vector<QMetaObject::Connection>>();
  auto disconnectAll = [connections] {
    for (const auto& c : *connections) QObject::disconnect(c);
  };
  connections->push_back(connect(reduction_job_, &BackgroundJob::finished, this, [this, done, disconnectAll] {
    disconnectAll();
    done(tr("Wheelset reduced"));
    startRun();
  }));
  connections->push_back(
      connect(reduction_job_, &BackgroundJob::failed, this, [this, done, disconnectAll](const QString& message) {
        disconnectAll();
        done(tr("The wheelset reduction failed"));
        QMessageBox::warning(this, tr("The scenario cannot run"), message);
      }));
  connections->push_back(connect(reduction_job_, &BackgroundJob::cancelled, this, [done, disconnectAll] {
    disconnectAll();
    done(tr("Wheelset reduction cancelled"));
  }));
  connections->push_back(connect(reduction_job_, &BackgroundJob::progress, this,
                                 [this](int, const QString& step) { status_text_->setText(step); }));
  reduction_job_->start([scenario, pending](JobControl& control) -> BackgroundJob::Delivery {
    for (size_t k = 0; k < pending.size(); ++k) {
      control.checkCancelled();
      const size_t i = pending[k];
      control.report(-1, QObject::tr("Reducing the geometry of %1 (%2 of %3; first run only, then cached)...")
                             .arg(QString::fromStdString(scenario.wheelsets[i].name))
                             .arg(k + 1)
                             .arg(pending.size()));
      std::filesystem::path cached;
      engine::reducedWheelset(engine::wheelsetGeometryFile(scenario, i), scenario.wheelsets[i].elastic.reduction,
                              cached);
    }
    return [] {};
  });
}

void MainWindow::startRun() {
  if (runner_.isRunning()) return;
  const auto issues = document_->issues();
  if (!issues.empty()) {
    showIssues(tr("The scenario cannot run"), issues);
    return;
  }
  auto scenario = document_->scenario();
  if (!scenario) return;
  if (reduction_job_->isRunning()) return;
  if (const auto pending = engine::pendingReductions(*scenario); !pending.empty()) {
    reduceWheelsetsThenRun(*scenario, pending);
    return;
  }
  try {
    run_model_ = engine::Model::finalize(*scenario);
  } catch (const InputError& e) {
    showIssues(tr("The scenario cannot run"), e.issues());
    return;
  }
  QString why;
  const std::filesystem::path folder = runFolder(&why);
  if (!QDir().mkpath(toQString(folder))) {
    QMessageBox::critical(this, tr("Cannot run"), tr("Cannot create the output folder %1").arg(toQString(folder)));
    return;
  }
  const std::filesystem::path result = folder / scenario->output.file;
  if (!why.isEmpty()) statusBar()->showMessage(why, 15000);

  playback_result_.reset();
  playback_model_.reset();
  scene_.build(*run_model_);
  std::vector<std::string> names;
  for (const auto& w : scenario->wheelsets) names.push_back(w.name);
  samples_.clear();
  configureRunPlot(run_model_->channels(), names, run_model_->endTime());
  last_outcome_.reset();
  playback_->setEnabled(false);
  progress_->setValue(0);
  output_label_->setText(tr("Output: %1").arg(toQString(result)));
  status_text_->setText(tr("Running..."));
  runner_.start(run_model_, result);
  updateActions();
}

void MainWindow::onTrackDeformation(const TrackDeformationSample& sample) {
  if (!track_editor_ || !run_model_ || !run_model_->system().track().elastic) return;
  const auto& track = *run_model_->system().track().elastic;
  if (static_cast<int>(sample.q.size()) != track.dofs()) return;
  const Eigen::VectorXd q =
      Eigen::Map<const Eigen::VectorXd>(sample.q.data(), static_cast<Eigen::Index>(sample.q.size()));
  track_editor_->structurePanel()->showRunDeflection(scene::deflectionOf(track, q), sample.origin, sample.t);
}

void MainWindow::onSamples(const std::vector<RunSample>& samples) {
  for (const auto& s : samples) {
    plot_.append(s.t, s.values);
    samples_.push_back(s);
  }
  plot_.refresh();
  const auto& last = samples.back();
  scene_.setPose(last.t, last.values);
  scene_view_->render();
  plot_view_->render();
}

void MainWindow::onProgress(const Progress& p) {
  if (p.phase == RunPhase::Equilibrium) {  // the static solve before the first step (on the engine thread)
    progress_->setRange(0, 0);             // busy: no fraction known
    status_text_->setText(tr("Static equilibrium: iteration %1, residual %2 of the tolerance, %3 s wall")
                              .arg(p.equilibrium_iterations)
                              .arg(p.equilibrium_residual, 0, 'g', 3)
                              .arg(p.wall_seconds, 0, 'f', 1));
    return;
  }
  if (progress_->maximum() == 0) progress_->setRange(0, 1000);
  progress_->setValue(static_cast<int>(1000 * p.fraction()));
  if (!runner_.isPaused())
    status_text_->setText(tr("Running: t = %1 s of %2 s, %3 steps, %4 s wall")
                              .arg(p.time, 0, 'f', 2)
                              .arg(p.end_time, 0, 'f', 2)
                              .arg(p.steps)
                              .arg(p.wall_seconds, 0, 'f', 1));
}

void MainWindow::onFinished(const engine::RunOutcome& outcome) {
  last_outcome_ = outcome;
  updateActions();
  const QString status = QString::fromUtf8(engine::toString(outcome.status));
  QString text = tr("Run %1: %2 samples in %3 s").arg(status).arg(outcome.samples).arg(outcome.wall_seconds, 0, 'f', 2);
  if (outcome.equilibrium.solved)
    text += tr(" (started in equilibrium: %1 Newton iterations, %2 s)")
                .arg(outcome.equilibrium.newton_iterations)
                .arg(outcome.equilibrium.seconds, 0, 'f', 3);
  status_text_->setText(text);
  if (progress_->maximum() == 0) progress_->setRange(0, 1000);
  if (outcome.status == engine::RunStatus::Completed) progress_->setValue(progress_->maximum());
  if (!samples_.empty()) {
    const QSignalBlocker block(playback_);
    playback_->setRange(0, static_cast<int>(samples_.size()) - 1);
    playback_->setValue(playback_->maximum());
    playback_->setEnabled(true);
    playback_label_->setText(tr("t = %1 s").arg(samples_.back().t, 0, 'f', 3));
  }
  // The run's results go into the Results panel and its Runs list (read on a worker).
  // Quietly: the status bar keeps the run's own summary (samples, wall time, the equilibrium solve).
  if (std::filesystem::exists(outcome.result_file)) loadResultFile(toQString(outcome.result_file), false);
  refreshRuns();
  if (outcome.status == engine::RunStatus::Failed)
    QMessageBox::critical(this, tr("Run failed"),
                          tr("%1\n\nThe results up to the failure are kept in\n%2")
                              .arg(QString::fromStdString(outcome.message), toQString(outcome.result_file)));
}

void MainWindow::onPlayback(int index) {
  double t = 0;
  if (!samples_.empty()) {
    if (index < 0 || static_cast<size_t>(index) >= samples_.size()) return;
    const auto& s = samples_[static_cast<size_t>(index)];
    scene_.setPose(s.t, s.values);
    plot_.setTimeMarker(s.t);
    t = s.t;
  } else if (playback_result_) {  // an opened result file: the 3D view and the plots' time marker follow
    if (index < 0 || static_cast<size_t>(index) >= playback_result_->time.size()) return;
    t = playback_result_->time[static_cast<size_t>(index)];
    showResultSample(static_cast<size_t>(index));
  } else {
    return;
  }
  for (auto* p : plots()) p->setTimeMarker(t);
  playback_label_->setText(tr("t = %1 s").arg(t, 0, 'f', 3));
  scene_view_->render();
  plot_view_->render();
}

void MainWindow::openProfileView() {
  auto* window = new ProfileWindow(this);  // a separate, non-modal window
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->show();
}

void MainWindow::openModalImport() {
  auto* wizard = new ModalImportWizard(this);  // non-modal: the main window stays usable
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->show();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) {
      event->acceptProposedAction();
      return;
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
  // Result files (.h5) open for plotting, a scenario (.json) opens in the editor.
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!url.isLocalFile()) continue;
    const QString f = url.toLocalFile();
    if (f.endsWith(".json", Qt::CaseInsensitive)) {
      if (maybeSave()) openFile(f);
    } else {
      openResult(f);
    }
  }
  event->acceptProposedAction();
}

}  // namespace railflex::widgets
