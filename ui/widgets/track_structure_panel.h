#pragma once
// The track model page of the layout editor: the model type and its parameters in a property tree, and
// the elastic track section in 3D (rails, pads, sleepers, ballast) on the route. A preview shows the
// static deflection line under two wheel loads (solved on a worker thread); during a run the integrator
// feeds the engine's rail and sleeper displacements to structureScene().setDeflection() instead.
#include <memory>
#include <string>

#include <QTimer>
#include <QWidget>

#include "ui/scene/track_structure_view.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace railflex::widgets {

class BackgroundJob;

class TrackDocument;
class TrackPropertyPanel;
class VtkOpenGLWidget;

class TrackStructurePanel : public QWidget {
  Q_OBJECT
 public:
  explicit TrackStructurePanel(TrackDocument* document, QWidget* parent = nullptr);
  ~TrackStructurePanel() override;

  void refresh();
  // During a run: the elastic track's displacements (scene::deflectionOf of the engine's track state) with
  // the section starting at route position section_origin (the moving section's origin). Replaces the
  // static preview until the preview settings change.
  void showRunDeflection(const scene::TrackStructureDeflection& deflection, double section_origin, double time);
  bool isBusy() const { return busy_ || timer_.isActive(); }
  scene::TrackStructureScene& structureScene() { return scene_; }
  TrackPropertyPanel* properties() const { return properties_; }
  VtkOpenGLWidget* sceneView() const { return view_; }
  QCheckBox* deflectionToggle() const { return show_deflection_; }

 signals:
  void statusMessage(const QString& text);
  void updated();

 private:
  struct Result;
  void start();
  void onResult(const std::shared_ptr<Result>& result);

  TrackDocument* document_;
  TrackPropertyPanel* properties_;
  QLabel* help_;
  QDoubleSpinBox* origin_;
  QDoubleSpinBox* load_;
  QDoubleSpinBox* scale_;
  QCheckBox* show_deflection_;
  QLabel* status_;
  VtkOpenGLWidget* view_;
  scene::TrackStructureScene scene_;
  QTimer timer_;
  BackgroundJob* job_;  // one static solve at a time; a newer one supersedes it
  std::string built_key_;
  bool busy_ = false;
};

}  // namespace railflex::widgets
