#pragma once
// The RailFlex main window: scenario tree, property editor, 3D view, live result plots, run
// controls, file handling with undo/redo and unsaved-change prompts, playback of the finished run.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <QMainWindow>
#include <QPointer>

#include "core/base/error.h"
#include "core/engine/run.h"
#include "core/model/scenario.h"
#include "ui/scene/result_plot.h"
#include "ui/scene/track_scene.h"
#include "ui/widgets/app_settings.h"
#include "ui/widgets/run_controller.h"

class QAction;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;
class QSlider;
class QSplitter;
class QStackedWidget;
class QTimer;

namespace railflex::widgets {

class BackgroundJob;
class PlotPanel;
class PropertyEditor;
class ResultBrowser;
struct OpenResult;
class ScenarioDocument;
class ScenarioTree;
class TrackLayoutEditor;
class VehicleEditorActions;
class VtkOpenGLWidget;
class WelcomePage;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a scenario file; shows a dialog and returns false on error.
  bool openFile(const QString& file);
  void newScenario();
  // The welcome page in place of the editor (File > Welcome Page; on a start without a file). Opening or
  // creating a scenario shows the editor again.
  void showWelcomePage();
  bool isWelcomePageShown() const;
  // Takes preferences at once (Edit > Preferences): result units, the 3D magnification, recent files kept.
  void applyPreferences(const Preferences& preferences);
  const Preferences& preferences() const { return preferences_; }
  // Opens a result file for plotting and playback (read on a worker; the Results panel shows it when read).
  // Errors go to a dialog. A file of a run still being written or killed (status running) opens too.
  void openResult(const QString& file);
  // Closes an open result (File > Close Result, the Results panel): its curves leave the plots, the 3D view
  // stops playing it, and the file handle is released once no plot worker still reads it.
  void closeResult(int result_id);
  // A new plot panel (a dock at the bottom), which becomes the current plot.
  PlotPanel* newPlot();
  // Plots a channel of an open result in the current plot (a new one when there is none).
  void plotChannel(int result_id, const QString& path);
  // Writes the plot panels that show channels to the scenario's plot layout (plot_layout.h; also done by
  // File > Save). False, said in the status bar, when the scenario has no file, no plot shows a channel, or
  // the file cannot be written.
  bool savePlotLayout();
  // Re-reads the Runs list of the scenario (on a worker).
  void refreshRuns();
  // The folder a run of the current scenario writes to: `<scenario folder>/results/<name>-<date-time>`
  // (RAILFLEX_RESULTS_ROOT, when set, replaces `<scenario folder>/results`); `why` says when it is
  // elsewhere (an unsaved scenario, an unwritable folder: the temp folder, said in the status bar).
  std::filesystem::path runFolder(QString* why = nullptr) const;

  // For tests and scripting.
  QAction* runAction() const { return run_action_; }
  QAction* saveAction() const { return save_action_; }
  QAction* pauseAction() const { return pause_action_; }
  QAction* stopAction() const { return stop_action_; }
  VtkOpenGLWidget* sceneView() const { return scene_view_; }
  VtkOpenGLWidget* plotView() const { return plot_view_; }
  bool isRunning() const { return runner_.isRunning(); }
  bool isReducing() const;  // an elastic wheelset's geometry is being reduced before a run
  QString statusText() const;
  const std::optional<engine::RunOutcome>& lastOutcome() const { return last_outcome_; }
  size_t recordedSamples() const { return samples_.size(); }
  ScenarioDocument* document() const { return document_; }
  ScenarioTree* scenarioTree() const { return tree_; }
  VehicleEditorActions* vehicleActions() const { return vehicle_actions_; }
  const scene::TrackScene& scene() const { return scene_; }
  const scene::ResultPlot& runPlot() const { return plot_; }  // the plots under the 3D view
  ResultBrowser* resultBrowser() const { return browser_; }
  QDockWidget* resultsDock() const { return results_dock_; }
  PlotPanel* currentPlot() const;
  std::vector<PlotPanel*> plots() const;
  const std::vector<std::shared_ptr<const OpenResult>>& openResults() const { return results_; }
  std::shared_ptr<const OpenResult> openResultById(int id) const;
  bool isLoadingResults() const;  // result files or the Runs list being read
  int runsListed() const;         // rows of the Runs list
  QSlider* playbackSlider() const { return playback_; }
  // The opened result the 3D view plays back (its run's model rebuilt from /run/scenario), or nullptr while
  // that model is being built, when it cannot be built, or when the view shows a run of its own.
  std::shared_ptr<const OpenResult> playedResult() const;
  QAction* openResultAction() const { return open_result_action_; }
  QAction* closeResultAction() const { return close_result_action_; }
  QAction* psdAction() const { return psd_action_; }
  WelcomePage* welcomePage() const { return welcome_; }
  QDoubleSpinBox* magnificationField() const { return scale_; }
  QMenu* recentMenu() const { return recent_menu_; }
  // The splitters whose positions the session keeps, by object name.
  std::vector<QSplitter*> sessionSplitters() const;

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createActions();
  void createLayout();
  void updateTitle();
  void updateActions();
  bool maybeSave();
  bool save();
  bool saveAs();
  void rememberFile(const QString& file);  // a recent scenario
  void updateRecentMenu();                 // and the welcome page's list
  void openPreferences();
  void showEditor();
  void restoreSession();  // window geometry, docks, toolbars, splitters (app_settings.h)
  void saveSession() const;
  // The run plots under the 3D view for these channels, in the preferred units; replays the samples shown.
  void configureRunPlot(const std::vector<engine::Channel>& channels, const std::vector<std::string>& wheelsets,
                        double end_time);
  void onDocumentReset();
  void onValueChanged();
  void rebuildScene();
  void showIssues(const QString& title, const std::vector<Issue>& issues);

  void startRun();
  // The first run of an elastic wheelset named by its geometry: reduce it on a worker thread (progress in
  // the status bar, Stop cancels), then start the run.
  void reduceWheelsetsThenRun(const model::Scenario& scenario, const std::vector<size_t>& pending);
  void onSamples(const std::vector<RunSample>& samples);
  // Elastic track runs: the newest deformation goes to the track layout window's structure view.
  void onTrackDeformation(const TrackDeformationSample& sample);
  void onProgress(const Progress& progress);
  void onFinished(const engine::RunOutcome& outcome);
  void onPlayback(int index);
  void setCamera(scene::CameraPreset preset);
  void openProfileView();  // Tools > Profile View...
  void openTrackLayout();
  void syncTrackEditor();  // the open track editor shows the scenario's track
  void openWheelsetEditor();
  void openModalImport();  // Tools > Import Modal Model...
  void createResultActions(QMenu* file_menu);
  // `announce`: say in the status bar that the file is read and what it holds (not for a run just finished).
  void loadResultFile(const QString& file, bool announce);
  void onResultLoaded(std::shared_ptr<const OpenResult> result, bool announce);
  // The slider plays `result`: its time marker at once, the 3D view once its run's model is built (worker).
  void playResult(std::shared_ptr<const OpenResult> result);
  // The 3D view at output sample `index` of the played result, read from the file.
  void showResultSample(size_t index);
  void setCurrentPlot(PlotPanel* plot);
  // Every second: the open results of runs still writing (status running) read again on a worker; the
  // browser, the plots and the playback slider take what was flushed since.
  void refreshLiveResults();
  void onLiveResults(const std::vector<std::shared_ptr<const OpenResult>>& fresh);
  // The first result opened after the scenario whose plot layout is pending gets its plots.
  void applyPlotLayout(const std::shared_ptr<const OpenResult>& result);
  void exportPlotPicture();
  void exportPlotData();

  ScenarioDocument* document_;
  ScenarioTree* tree_ = nullptr;
  VehicleEditorActions* vehicle_actions_ = nullptr;
  QPointer<TrackLayoutEditor> track_editor_;
  PropertyEditor* properties_ = nullptr;
  VtkOpenGLWidget* scene_view_ = nullptr;
  VtkOpenGLWidget* plot_view_ = nullptr;
  QSlider* playback_ = nullptr;
  QLabel* playback_label_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QLabel* status_text_ = nullptr;
  QLabel* output_label_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QStackedWidget* stack_ = nullptr;  // the welcome page or the editor
  WelcomePage* welcome_ = nullptr;
  QWidget* editor_ = nullptr;
  std::vector<QPointer<QDockWidget>> docks_hidden_by_welcome_;
  QByteArray state_before_welcome_;  // the dock layout to save while the welcome page hides the docks
  Preferences preferences_;
  std::vector<engine::Channel> run_plot_channels_;
  std::vector<std::string> run_plot_wheelsets_;
  double run_plot_end_time_ = 1;

  QAction* run_action_ = nullptr;
  QAction* pause_action_ = nullptr;
  QAction* stop_action_ = nullptr;
  QAction* save_action_ = nullptr;
  QAction* new_action_ = nullptr;
  QAction* open_action_ = nullptr;
  QAction* open_result_action_ = nullptr;
  QAction* close_result_action_ = nullptr;
  QAction* psd_action_ = nullptr;

  ResultBrowser* browser_ = nullptr;
  QDockWidget* results_dock_ = nullptr;
  std::vector<QPointer<QDockWidget>> plot_docks_;
  QPointer<PlotPanel> current_plot_;
  std::vector<std::shared_ptr<const OpenResult>> results_;
  std::shared_ptr<const OpenResult> playback_result_;    // the opened result the slider plays when no run is shown
  std::shared_ptr<const engine::Model> playback_model_;  // its run's model, once built: the 3D view shows it
  std::vector<std::string> playback_paths_;              // playback_model_'s channel paths, read per sample
  BackgroundJob* playback_job_ = nullptr;                // builds playback_model_
  int next_result_id_ = 1;
  bool plot_layout_pending_ = false;  // the scenario opened has a plot layout not shown yet
  int plot_number_ = 0;
  BackgroundJob* result_job_ = nullptr;  // reads result files
  BackgroundJob* runs_job_ = nullptr;    // reads the Runs list
  BackgroundJob* live_job_ = nullptr;    // reads running results again (refreshLiveResults)
  QTimer* live_timer_ = nullptr;

  scene::TrackScene scene_;
  scene::ResultPlot plot_;
  RunController runner_;
  BackgroundJob* reduction_job_ = nullptr;
  std::shared_ptr<const engine::Model> run_model_;
  std::vector<RunSample> samples_;
  std::optional<engine::RunOutcome> last_outcome_;
};

}  // namespace railflex::widgets
