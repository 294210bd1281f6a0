#include "ui/widgets/modal_shape_page.h"

#include <cmath>
#include <numbers>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSlider>
#include <QStandardItemModel>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "ui/scene/modal_mode_view.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

namespace {
constexpr double kAnimationPeriodS = 1.5;  // the mode's oscillation slowed down to a viewable rate
constexpr int kFrameMs = 33;
}  // namespace

ModalShapePage::ModalShapePage(ModalSession& session, QWidget* parent)
    : QWizardPage(parent), session_(session), scene_(std::make_unique<scene::ModalModeView>()) {
  setTitle(tr("Mode shapes"));
  setSubTitle(tr("The mesh surface deformed by the selected mode, coloured by the displacement magnitude."));
  auto* layout = new QHBoxLayout(this);
  auto* side = new QVBoxLayout;
  auto* box = new QGroupBox(tr("Mode"));
  auto* form = new QVBoxLayout(box);
  source_ = new QComboBox;
  source_->addItem(tr("RailFlex's modes"));
  source_->addItem(tr("Source tool's modes"));
  form->addWidget(source_);
  modes_ = new QListWidget;
  form->addWidget(modes_, 1);
  side->addWidget(box, 1);
  auto* drawing = new QGroupBox(tr("Drawing"));
  auto* dform = new QFormLayout(drawing);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setRange(0, 300);  // tenths of a percent
  slider_->setValue(100);
  scale_ = new QDoubleSpinBox;
  scale_->setRange(0, 30);
  scale_->setDecimals(1);
  scale_->setSingleStep(1);
  scale_->setSuffix(tr(" % of size"));
  scale_->setValue(10);
  scale_->setToolTip(tr("Largest displacement drawn, as a fraction of the model's largest extent."));
  dform->addRow(tr("Scale:"), scale_);
  dform->addRow(slider_);
  animate_ = new QCheckBox(tr("Animate (one period per %1 s)").arg(kAnimationPeriodS));
  animate_->setChecked(true);
  dform->addRow(animate_);
  side->addWidget(drawing);
  auto* sideWidget = new QWidget;
  sideWidget->setLayout(side);
  sideWidget->setFixedWidth(280);
  layout->addWidget(sideWidget);
  view_ = new VtkOpenGLWidget;
  view_->setMinimumSize(480, 360);
  view_->renderWindow()->AddRenderer(scene_->renderer());
  layout->addWidget(view_, 1);

  timer_ = new QTimer(this);
  timer_->setInterval(kFrameMs);
  connect(timer_, &QTimer::timeout, this, [this] {
    const double t = clock_.elapsed() / 1000.0;
    scene_->setPhase(std::sin(2 * std::numbers::pi * t / kAnimationPeriodS));
    view_->render();
  });
  connect(source_, &QComboBox::currentIndexChanged, this, [this] { fillModes(); });
  connect(modes_, &QListWidget::currentRowChanged, this, [this] { drawSelected(); });
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (std::abs(scale_->value() - v / 10.0) > 1e-9) scale_->setValue(v / 10.0);
  });
  connect(scale_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    slider_->setValue(static_cast<int>(std::lround(v * 10)));
    scene_->setScale(v / 100);
    view_->render();
  });
  connect(animate_, &QCheckBox::toggled, this, &ModalShapePage::setAnimated);
  scene_->setScale(scale_->value() / 100);
}

ModalShapePage::~ModalShapePage() = default;

void ModalShapePage::initializePage() {
  if (!session_.model) return;
  if (shown_revision_ != session_.revision) {
    scene_->setMesh(session_.model->mesh);
    shown_revision_ = session_.revision;
    shown_eigen_ = nullptr;
  }
  if (auto* items = qobject_cast<QStandardItemModel*>(source_->model()))
    items->item(1)->setEnabled(session_.model->modeCount() > 0);
  if (shown_eigen_ != session_.eigen.get() || modes_->count() == 0) {
    shown_eigen_ = session_.eigen.get();
    source_->setCurrentIndex(session_.eigen || session_.model->modeCount() == 0 ? 0 : 1);
    fillModes();
  }
}

bool ModalShapePage::importedSource() const {
  return source_->currentIndex() == 1;
}

int ModalShapePage::modeCount() const {
  return modes_->count();
}

void ModalShapePage::fillModes() {
  if (!session_.model) return;
  QSignalBlocker block(modes_);
  modes_->clear();
  const Eigen::VectorXd* f = nullptr;
  int rigid = 0;
  if (importedSource()) {
    f = &session_.model->frequencies_hz;
    for (Eigen::Index i = 0; i < f->size(); ++i) rigid += std::abs((*f)[i]) < 1.0 ? 1 : 0;
  } else if (session_.eigen) {
    f = &session_.eigen->frequencies_hz;
    rigid = session_.eigen->rigid_modes;
  }
  if (f)
    for (Eigen::Index i = 0; i < f->size(); ++i)
      modes_->addItem(tr("Mode %1    %2 Hz%3")
                          .arg(i + 1, 2)
                          .arg((*f)[i], 0, 'f', 2)
                          .arg(std::abs((*f)[i]) < 1.0 ? tr("  (rigid)") : QString()));
  modes_->setCurrentRow(modes_->count() > rigid ? rigid : modes_->count() - 1);
  drawSelected();
}

void ModalShapePage::drawSelected() {
  const int row = modes_->currentRow();
  const Eigen::MatrixXd* shapes = importedSource() ? &session_.model->modes
                                  : session_.eigen ? &session_.eigen->modes
                                                   : nullptr;
  if (row < 0 || !shapes || row >= shapes->cols()) {
    scene_->setMode(Eigen::VectorXd(), "");
  } else {
    const double hz = importedSource() ? session_.model->frequencies_hz[row] : session_.eigen->frequencies_hz[row];
    scene_->setMode(shapes->col(row), tr("Mode %1: %2 Hz (%3)")
                                          .arg(row + 1)
                                          .arg(hz, 0, 'f', 2)
                                          .arg(importedSource() ? tr("source tool") : tr("RailFlex"))
                                          .toStdString());
  }
  view_->render();
}

void ModalShapePage::showMode(bool imported, int index) {
  source_->setCurrentIndex(imported ? 1 : 0);
  modes_->setCurrentRow(index);
}

void ModalShapePage::setScale(double percent) {
  scale_->setValue(percent);
}

void ModalShapePage::setAnimated(bool on) {
  if (animate_->isChecked() != on) animate_->setChecked(on);
  if (on && isVisible()) {
    clock_.start();
    timer_->start();
  } else {
    timer_->stop();
    scene_->setPhase(1.0);  // the still picture: the mode at its largest displacement
    view_->render();
  }
}

void ModalShapePage::showEvent(QShowEvent* event) {
  QWizardPage::showEvent(event);
  setAnimated(animate_->isChecked());
}

void ModalShapePage::hideEvent(QHideEvent* event) {
  timer_->stop();
  QWizardPage::hideEvent(event);
}

}  // namespace railflex::widgets
