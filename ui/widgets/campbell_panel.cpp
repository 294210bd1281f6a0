#include "ui/widgets/campbell_panel.h"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <vtkContextInteractorStyle.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>

#include "core/base/error.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

namespace {

QDoubleSpinBox* speedBox(double value) {
  auto* box = new QDoubleSpinBox;
  box->setRange(0, 1e5);
  box->setDecimals(1);
  box->setSingleStep(10);
  box->setSuffix(" rad/s");
  box->setValue(value);
  return box;
}

// The first problem of a body the engine refuses, and what to do about the usual one.
std::string unusableBody(const InputError& e) {
  const auto& issues = e.issues();
  if (issues.empty()) return e.what();
  std::string text = "not a usable elastic body: " + issues.front().location + ": " + issues.front().message;
  if (issues.size() > 1) text += fmt::format(" (and {} more)", issues.size() - 1);
  if (issues.front().message.find("M-orthogonal") != std::string::npos)
    text += "; the multibody engine lumps the masses at the nodes: reduce with lumped mass";
  return text;
}

}  // namespace

CampbellPanel::CampbellPanel(QWidget* parent)
    : QWidget(parent), job_(new BackgroundJob(this, BackgroundJob::Overlap::Serial)) {
  setObjectName("campbell-panel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* controls = new QHBoxLayout;
  frame_ = new QComboBox;
  frame_->addItem(tr("Rotating (wheelset) frame"), static_cast<int>(mbs::CampbellFrame::Rotating));
  frame_->addItem(tr("Non-rotating frame"), static_cast<int>(mbs::CampbellFrame::Fixed));
  frame_->setToolTip(
      tr("Rotating: the frequencies in the body frame. Non-rotating: as seen from the vehicle, |f_r ± n Ω / 2π| "
         "for a mode of n nodal diameters (forward waves, travelling with the spin, go up; backward waves down)"));
  from_ = speedBox(0);
  to_ = speedBox(250);
  points_ = new QSpinBox;
  points_->setRange(1, 2000);
  points_->setValue(51);
  points_->setToolTip(tr("Number of spin speeds from the first to the last, equally spaced"));
  max_hz_ = new QDoubleSpinBox;
  max_hz_->setRange(0, 1e6);
  max_hz_->setDecimals(0);
  max_hz_->setSingleStep(100);
  max_hz_->setSuffix(" Hz");
  max_hz_->setSpecialValueText(tr("all"));
  max_hz_->setValue(0);
  max_hz_->setToolTip(tr("Upper end of the frequency axis (all: every curve)"));
  compute_ = new QPushButton(tr("Compute"));
  open_ = new QPushButton(tr("Open .rfmodal..."));
  open_->setToolTip(tr("Study another reduced elastic body"));
  controls->addWidget(new QLabel(tr("Frame:")));
  controls->addWidget(frame_);
  controls->addSpacing(8);
  controls->addWidget(new QLabel(tr("Speeds:")));
  controls->addWidget(from_);
  controls->addWidget(new QLabel(tr("to")));
  controls->addWidget(to_);
  controls->addWidget(points_);
  controls->addWidget(new QLabel(tr("points")));
  controls->addSpacing(8);
  controls->addWidget(new QLabel(tr("Up to:")));
  controls->addWidget(max_hz_);
  controls->addStretch(1);
  controls->addWidget(compute_);
  controls->addWidget(open_);
  layout->addLayout(controls);

  view_ = new VtkOpenGLWidget(this);
  chart_.view()->SetRenderWindow(view_->renderWindow());
  auto style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  style->SetScene(chart_.view()->GetScene());
  view_->setInteractorStyle(style);
  view_->setMinimumHeight(260);
  view_->setToolTip(tr("Wheel: zoom    Left drag: pan    Frequencies in Hz against the spin speed in rad/s"));
  layout->addWidget(view_, 1);

  auto* busy = new QHBoxLayout;
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  progress_->setMaximumWidth(160);
  status_ = new QLabel(tr("No reduced body yet: reduce the wheelset, or open an .rfmodal file."));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  busy->addWidget(progress_);
  busy->addWidget(status_, 1);
  layout->addLayout(busy);

  connect(compute_, &QPushButton::clicked, this, &CampbellPanel::compute);
  connect(open_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open modal body"), {}, tr("Modal bodies (*.rfmodal)"));
    if (!f.isEmpty()) openFile(f);
  });
  connect(frame_, &QComboBox::currentIndexChanged, this, [this] {
    if (body_) compute();
  });
  connect(max_hz_, &QDoubleSpinBox::editingFinished, this, [this] {
    if (diagram_) {
      chart_.show(*diagram_, max_hz_->value());
      view_->render();
    }
  });
  // A delivery may start the next request (openFile computes): busy as long as the job runs.
  connect(job_, &BackgroundJob::finished, this, [this] { setBusy(job_->isRunning()); });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
    setBusy(job_->isRunning());
    showStatus(tr("<span style='color:#a01010'>Campbell diagram failed: %1</span>").arg(message.toHtmlEscaped()));
    emit failed(message);
  });
  connect(job_, &BackgroundJob::cancelled, this, [this] { setBusy(job_->isRunning()); });
  setBusy(false);
}

CampbellPanel::~CampbellPanel() = default;

void CampbellPanel::setBody(std::shared_ptr<const fe::ModalBody> body, const QString& source) {
  body_ = std::move(body);
  source_ = source;
  study_.reset();
  diagram_.reset();
  ++revision_;
  frame_->setEnabled(true);
  chart_.clear("Campbell diagram");
  view_->render();
  showStatus(body_ ? tr("%1: %2 modes. Compute draws the diagram.").arg(source_.toHtmlEscaped()).arg(body_->H.cols())
                   : tr("No reduced body yet: reduce the wheelset, or open an .rfmodal file."));
  setBusy(false);
}

void CampbellPanel::openFile(const QString& file) {
  const int revision = ++revision_;
  showStatus(tr("Reading %1 on a worker thread...").arg(file.toHtmlEscaped()));
  job_->start([this, file, revision]() -> BackgroundJob::Delivery {
    auto body = std::make_shared<const fe::ModalBody>(fe::readRfmodal(file.toStdString()));
    return [this, body, file, revision] {
      if (revision != revision_) return;
      setBody(body, file);
      compute();
    };
  });
  setBusy(true);
}

void CampbellPanel::setSpeedRange(double from, double to, int points) {
  from_->setValue(from);
  to_->setValue(to);
  points_->setValue(points);
}

std::vector<double> CampbellPanel::speeds() const {
  const int n = points_->value();
  const double a = from_->value(), b = to_->value();
  std::vector<double> s;
  for (int k = 0; k < n; ++k) s.push_back(n == 1 ? a : a + (b - a) * k / (n - 1));
  return s;
}

void CampbellPanel::setFrame(mbs::CampbellFrame frame) {
  frame_->setCurrentIndex(std::max(0, frame_->findData(static_cast<int>(frame))));
}

mbs::CampbellFrame CampbellPanel::frame() const {
  return static_cast<mbs::CampbellFrame>(frame_->currentData().toInt());
}

void CampbellPanel::setMaxFrequency(double hz) {
  max_hz_->setValue(hz);
  if (diagram_) {
    chart_.show(*diagram_, hz);
    view_->render();
  }
}

bool CampbellPanel::compute() {
  if (!body_) {
    showStatus(tr("No reduced body yet: reduce the wheelset, or open an .rfmodal file."));
    return false;
  }
  if (points_->value() > 1 && !(to_->value() > from_->value())) {
    showStatus(tr("<span style='color:#a01010'>The speed range needs its end (%1 rad/s) above its start (%2 rad/s)."
                  "</span>")
                   .arg(to_->value())
                   .arg(from_->value()));
    return false;
  }
  const auto body = body_;
  const auto study = study_;
  const auto speeds = this->speeds();
  const auto frame = this->frame();
  const int revision = revision_;
  showStatus(tr("Computing %1 speeds on a worker thread...").arg(speeds.size()));
  job_->start([this, body, study, speeds, frame, revision]() -> BackgroundJob::Delivery {
    const auto t0 = std::chrono::steady_clock::now();
    auto s = study;
    try {
      if (!s) s = std::make_shared<const engine::CampbellStudy>(*body);
    } catch (const InputError& e) {
      throw std::runtime_error(unusableBody(e));
    }
    // The fixed frame needs nodal diameters: without them the rotating frame is shown, and said so.
    const bool fixed_possible = s->harmonics().available;
    auto d = s->diagram(speeds, fixed_possible ? frame : mbs::CampbellFrame::Rotating);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return [this, s, d = std::move(d), revision, seconds, fixed_possible]() mutable {
      if (revision != revision_) return;
      study_ = s;
      diagram_ = std::move(d);
      if (!fixed_possible) {
        const QSignalBlocker block(frame_);
        setFrame(mbs::CampbellFrame::Rotating);
        frame_->setEnabled(false);
        frame_->setToolTip(tr("The non-rotating frame needs the nodal diameters of the modes: %1")
                               .arg(QString::fromStdString(s->harmonics().note)));
      }
      chart_.show(*diagram_, max_hz_->value());
      view_->render();
      QString text = tr("%1: %2 modes, %3 curves at %4 speeds in %5 s")
                         .arg(source_.toHtmlEscaped())
                         .arg(s->modes())
                         .arg(diagram_->curves.size())
                         .arg(diagram_->speeds.size())
                         .arg(seconds, 0, 'f', 3);
      text += diagram_->labelled ? tr("; nodal diameters from %1 sections.").arg(s->harmonics().section_count)
                                 : tr("; nodal diameters not known: %1.")
                                       .arg(QString::fromStdString(diagram_->label_note).toHtmlEscaped());
      for (const auto& w : diagram_->warnings)
        text += tr("<br><span style='color:#8a5a00'>%1</span>").arg(QString::fromStdString(w).toHtmlEscaped());
      showStatus(text);
      emit computed();
    };
  });
  setBusy(true);
  return true;
}

bool CampbellPanel::isComputing() const {
  return job_->isRunning();
}

QString CampbellPanel::statusText() const {
  return status_->text();
}

void CampbellPanel::showStatus(const QString& html) {
  status_->setText(html);
}

void CampbellPanel::setBusy(bool busy) {
  progress_->setRange(0, busy ? 0 : 1);  // 0..0: Qt's busy indicator
  progress_->setValue(busy ? 0 : 1);
  compute_->setEnabled(!busy && body_ != nullptr);
}

}  // namespace railflex::widgets
