#pragma once
// The profile view and editor (Tools > Profile View...): a wheel and a rail profile, loaded from files
// or generated (S1002, 60E1), in track position with a lateral-shift slider and yaw; contact points,
// patches and their pressure fields; the contact-geometry functions and the equivalent conicity
// (EN 15302); editing of the profiles (units, mirror, shift, smoothing, point table) with undo, and
// saving in every supported format. Non-modal; see docs/gui.md.
#include <functional>
#include <memory>

#include <QMainWindow>
#include <QString>

#include "core/contact/pair_study.h"
#include "core/profile/profile.h"
#include "ui/scene/profile_plot.h"
#include "ui/scene/profile_scene.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTableWidget;
class QUndoStack;

namespace railflex::widgets {

class BackgroundJob;

class VtkOpenGLWidget;

class ProfileWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit ProfileWindow(QWidget* parent = nullptr);
  ~ProfileWindow() override;

  // Reads a profile file for the wheel or the rail (format by extension; tables in the units chosen).
  // On failure shows an error dialog naming the file and line and returns false; nothing changes.
  bool loadProfile(profile::ProfileSide side, const QString& file);
  // Writes the profile (format by extension); on failure shows an error dialog and returns false.
  bool saveProfile(profile::ProfileSide side, const QString& file);
  void generateS1002();
  void generate60E1();

  // Applies `operation` to the profile chosen in the Edit tab as an undoable edit; a failing operation
  // (std::exception) is refused with a status message. Returns whether it was applied.
  bool applyOperation(const QString& what, const std::function<profile::Profile(const profile::Profile&)>& operation);
  // Applies a new profile as an undoable edit named `what`.
  void editProfile(profile::ProfileSide side, profile::Profile changed, const QString& what);

  const profile::Profile& profileOf(profile::ProfileSide side) const;
  const contact::WheelsetResult& result() const { return study_.result(); }
  bool hasContact() const { return study_.ready(); }
  // True while the contact-geometry functions (and so the plots and the conicity) are being computed.
  bool geometryPending() const;
  double equivalentConicity() const { return conicity_; }
  double lateralShift() const;  // [m]
  QString lastError() const { return last_error_; }

  QSlider* lateralSlider() const { return shift_slider_; }
  QDoubleSpinBox* yawBox() const { return yaw_; }
  QTableWidget* patchTable() const { return patch_table_; }
  QTableWidget* pointTable() const { return point_table_; }
  QComboBox* editTarget() const { return edit_target_; }
  QUndoStack* undoStack() const { return undo_; }
  VtkOpenGLWidget* sceneView() const { return scene_view_; }
  VtkOpenGLWidget* plotView() const { return plot_view_; }

  // Used by the undo commands: sets the profile without recording an edit.
  void setProfile(profile::ProfileSide side, const profile::Profile& p);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QWidget* createSetupPanel();
  QWidget* createEditPanel();
  void createActions();
  void openProfileDialog(profile::ProfileSide side);
  void saveProfileDialog(profile::ProfileSide side);
  void showError(const QString& title, const QString& text);

  void rebuildPair();      // profiles or track changed: new contact pair and geometry functions
  void scheduleContact();  // slider / yaw / load changed: evaluate once the event queue is empty
  void evaluateContact();
  void updateConicity();
  void requestSweep();  // contact-geometry functions on a worker thread (about 0.1 s)
  // GUI thread: takes a finished sweep.
  void onSweep(contact::ContactGeometryFunctions functions, const std::string& error, double seconds);
  void updatePatchTable();
  void updateProfileLabels();
  void fillPointTable();
  void onPointEdited(int row, int column);
  double tableUnitsPerMetre() const;
  profile::ProfileSide editedSide() const;

  profile::Profile wheel_, rail_;
  contact::PairStudy study_;  // the pair, its contact and geometry functions (the window's logic, Qt-free)
  double conicity_ = 0;
  double nominal_radius_ = 0.46;
  bool contact_pending_ = false;
  // Sweep worker: one at a time; a request while it runs supersedes it and runs when it ends.
  BackgroundJob* sweep_job_ = nullptr;
  bool filling_table_ = false;
  QString last_error_;

  QUndoStack* undo_ = nullptr;
  VtkOpenGLWidget* scene_view_ = nullptr;
  VtkOpenGLWidget* plot_view_ = nullptr;
  QSlider* shift_slider_ = nullptr;
  QLabel* shift_label_ = nullptr;
  QDoubleSpinBox* yaw_ = nullptr;
  QTableWidget* patch_table_ = nullptr;
  QTableWidget* point_table_ = nullptr;
  QLabel* wheel_label_ = nullptr;
  QLabel* rail_label_ = nullptr;
  QLabel* conicity_label_ = nullptr;
  QLabel* contact_label_ = nullptr;
  QDoubleSpinBox* radius_ = nullptr;
  QComboBox* inclination_ = nullptr;
  QDoubleSpinBox* gauge_ = nullptr;
  QDoubleSpinBox* gauge_height_ = nullptr;
  QDoubleSpinBox* flange_back_ = nullptr;
  QDoubleSpinBox* load_ = nullptr;
  QDoubleSpinBox* amplitude_ = nullptr;
  QComboBox* edit_target_ = nullptr;
  QComboBox* units_ = nullptr;
  QDoubleSpinBox* shift_y_ = nullptr;
  QDoubleSpinBox* shift_z_ = nullptr;
  QDoubleSpinBox* smoothing_ = nullptr;

  scene::ProfileScene scene_;
  scene::ProfileGeometryPlot plot_;
};

}  // namespace railflex::widgets
