#pragma once
// The wheelset model editor (Tools > Wheelset Model... in the main window): a railflex-wheelset file
// (fe::wheelsetGeometrySchema()) in a property tree with undo/redo and validation problems naming their
// field, the half cross-section with the running surfaces drawn on every edit, and the 3D mesh
// (fe::wheelsetMesh, made on a worker thread) with its statistics, exported to .inp / .vtu; the Campbell
// diagram of the last reduction (or of any .rfmodal opened there) in the tab beside the 3D mesh.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <QMainWindow>

#include "core/fe/craig_bampton.h"
#include "core/fe/mesh.h"
#include "ui/scene/wheelset_editor_mesh.h"
#include "ui/scene/wheelset_editor_section.h"

class QAction;
class QCheckBox;
class QDialog;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTabWidget;

namespace railflex::widgets {

class BackgroundJob;
class CampbellPanel;
class TrackPropertyPanel;
class VtkOpenGLWidget;
class WheelsetDocument;

class WheelsetEditor : public QMainWindow {
  Q_OBJECT
 public:
  explicit WheelsetEditor(QWidget* parent = nullptr);
  ~WheelsetEditor() override;

  // File operations without prompts (the menu actions ask about unsaved changes first). Errors go to a
  // message box and return false.
  void newWheelset();
  bool openFile(const std::filesystem::path& file);
  bool saveTo(const std::filesystem::path& file);
  const std::filesystem::path& file() const { return file_; }

  // Meshing on the worker: startMesh() returns false when the geometry has problems. Meshing cannot be
  // interrupted; cancelMesh() re-enables the controls and discards the result when it arrives.
  bool startMesh();
  void cancelMesh();
  bool isMeshing() const { return job_ != nullptr; }
  bool isBusy() const { return job_ || reduce_job_; }
  // The last mesh made (of the geometry at the time it was started), or nullopt.
  const std::optional<fe::Mesh>& mesh() const { return mesh_; }
  bool exportMesh(const std::filesystem::path& file);  // .inp or .vtu by the extension
  // Craig-Bampton reduction of the current mesh (mesh first) on the worker: `modes` fixed-interface modes,
  // the journals (first and last axle segment) as interfaces, with the static correction for the
  // wheel-rail loads (docs/fe.md; on by default, as railflex reduce for wheelset files), written to `out`
  // (.rfmodal; reused when its input hash matches). False when there is no up-to-date mesh or a worker is
  // busy. Not interruptible either: cancelMesh() also discards a reduction's result.
  bool startReduce(int modes, const std::filesystem::path& out,
                   fe::StaticCorrection correction = fe::StaticCorrection::Tread);
  // The options dialog of Wheelset > Reduce... (not shown; the caller owns it): the fixed-interface mode
  // count (QSpinBox "modes", 20) and the static correction (QCheckBox "static_correction", checked).
  QDialog* createReduceDialog();
  bool isReducing() const { return reduce_job_ != nullptr; }
  // Frequencies [Hz] of the last reduction written (empty before) and its static-correction vectors.
  const std::vector<double>& reducedFrequencies() const { return reduced_hz_; }
  int reducedCorrectionVectors() const { return reduced_correction_vectors_; }
  // Replaces the running surface by a profile file's points (readProfileFile); false on error.
  bool importProfile(const std::filesystem::path& file);
  // Wheelset > Campbell Diagram: the Campbell tab, computed for the last reduction (if there is one).
  void showCampbell();
  CampbellPanel* campbellPanel() const { return campbell_; }
  QTabWidget* viewTabs() const { return tabs_; }

  // For tests and the integrator.
  WheelsetDocument* document() const { return document_; }
  TrackPropertyPanel* propertyPanel() const { return properties_; }
  QListWidget* problemList() const { return problems_; }
  QLabel* statisticsLabel() const { return statistics_; }
  VtkOpenGLWidget* sectionView() const { return section_view_; }
  VtkOpenGLWidget* meshView() const { return mesh_view_; }
  const scene::WheelsetSectionPlot& sectionPlot() const { return section_; }
  const scene::WheelsetMeshScene& meshScene() const { return mesh_scene_; }

 signals:
  void meshFinished();    // a mesh arrived (not after a cancel) or failed
  void reduceFinished();  // a reduction was written (not after a cancel) or failed

 protected:
  void closeEvent(QCloseEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Job;
  struct ReduceJob;
  void onReduceDone(const std::shared_ptr<ReduceJob>& job);
  void createActions();
  void createLayout();
  void onChanged();
  void onMeshDone(const std::shared_ptr<Job>& job);
  void updateActions();
  void updateTitle();
  void setBusy(bool busy);
  bool maybeSave();
  bool save();
  bool saveAs();
  void showError(const QString& what, const QString& detail);

  WheelsetDocument* document_;
  std::filesystem::path file_;
  TrackPropertyPanel* properties_ = nullptr;
  QLabel* help_ = nullptr;
  QListWidget* problems_ = nullptr;
  QLabel* statistics_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QCheckBox* clip_ = nullptr;
  VtkOpenGLWidget* section_view_ = nullptr;
  VtkOpenGLWidget* mesh_view_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  CampbellPanel* campbell_ = nullptr;
  QAction* mesh_action_ = nullptr;
  QAction* cancel_action_ = nullptr;
  QAction* export_action_ = nullptr;
  scene::WheelsetSectionPlot section_;
  scene::WheelsetMeshScene mesh_scene_;
  BackgroundJob* worker_;  // meshing and reduction (one at a time: isBusy)
  std::shared_ptr<Job> job_;
  std::shared_ptr<ReduceJob> reduce_job_;
  std::vector<double> reduced_hz_;
  int reduced_correction_vectors_ = 0;
  QAction* reduce_action_ = nullptr;
  std::optional<fe::Mesh> mesh_;
  bool mesh_current_ = false;  // the mesh matches the geometry as edited
};

}  // namespace railflex::widgets
