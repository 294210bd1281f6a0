#pragma once
// Step 4 of the modal import wizard: the mesh surface deformed by the selected mode (RailFlex's or the
// source tool's), animated as sin(omega t) slowed down to one period per 1.5 s, with a scale and a
// colour bar of the displacement magnitude.
#include <memory>

#include <QElapsedTimer>
#include <QWizardPage>

#include "ui/widgets/modal_session.h"

class QComboBox;
class QCheckBox;
class QDoubleSpinBox;
class QListWidget;
class QSlider;
class QTimer;

namespace railflex::scene {
class ModalModeView;
}

namespace railflex::widgets {

class VtkOpenGLWidget;

class ModalShapePage : public QWizardPage {
  Q_OBJECT
 public:
  ModalShapePage(ModalSession& session, QWidget* parent = nullptr);
  ~ModalShapePage() override;
  void initializePage() override;

  // Modes of the source tool (true) or RailFlex's (false); row in the mode list.
  void showMode(bool imported, int index);
  void setScale(double percent);
  void setAnimated(bool on);
  int modeCount() const;
  VtkOpenGLWidget* view() const { return view_; }
  scene::ModalModeView& scene() const { return *scene_; }
  QListWidget* modeList() const { return modes_; }

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  void fillModes();
  void drawSelected();
  bool importedSource() const;

  ModalSession& session_;
  std::unique_ptr<scene::ModalModeView> scene_;
  VtkOpenGLWidget* view_;
  QComboBox* source_;
  QListWidget* modes_;
  QSlider* slider_;
  QDoubleSpinBox* scale_;
  QCheckBox* animate_;
  QTimer* timer_;
  QElapsedTimer clock_;
  int shown_revision_ = -1;
  const void* shown_eigen_ = nullptr;
};

}  // namespace railflex::widgets
