#include "ui/widgets/result_plot_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QMimeData>
#include <QToolBar>
#include <QVBoxLayout>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/results/power_spectrum.h"
#include "core/results/result_display.h"
#include "ui/scene/chart_svg.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

PlotPanel::PlotPanel(QWidget* parent)
    : QWidget(parent),
      view_(new VtkOpenGLWidget(this)),
      message_(new QLabel(this)),
      x_choice_(new QComboBox(this)),
      psd_bar_(new QWidget(this)),
      psd_resolution_(new QDoubleSpinBox(psd_bar_)),
      psd_window_(new QComboBox(psd_bar_)),
      psd_f_min_(new QDoubleSpinBox(psd_bar_)),
      psd_f_max_(new QDoubleSpinBox(psd_bar_)),
      job_(new BackgroundJob(this, BackgroundJob::Overlap::Serial)),
      export_job_(new BackgroundJob(this, BackgroundJob::Overlap::Serial)) {
  setAcceptDrops(true);
  setFocusPolicy(Qt::ClickFocus);
  chart_.view()->SetRenderWindow(view_->renderWindow());
  auto style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  style->SetScene(chart_.view()->GetScene());
  view_->setInteractorStyle(style);
  view_->installEventFilter(this);
  view_->setToolTip(tr("Left drag: pan    Wheel: zoom    Drop channels from the Results panel here"));
  chart_.show({"Drop or double-click a channel in the Results panel", "time t [s]", "value", false, false, {}});
  message_->setWordWrap(true);
  message_->hide();
  x_choice_->setToolTip(tr("The x axis: time, route position s, or a channel of the plotted results"));
  x_choice_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  updateXChoices();
  connect(x_choice_, &QComboBox::activated, this, [this](int index) {
    setXAxis(x_choice_->itemData(index).toString().toStdString());
    emit activated();
  });
  // PSD settings, as `railflex psd` takes them (--resolution, --window, --fmin, --fmax).
  for (auto* f : {psd_resolution_, psd_f_min_, psd_f_max_}) {
    f->setRange(0, 1e6);
    f->setDecimals(3);
    f->setSuffix(" Hz");
    f->setKeyboardTracking(false);  // redraw once the value is typed, not at every digit
    connect(f, &QDoubleSpinBox::valueChanged, this, [this] { takePsdFields(); });
  }
  psd_resolution_->setSpecialValueText(tr("auto"));
  psd_resolution_->setToolTip(
      tr("Wanted frequency resolution: sets the Welch segment length (auto: 1/4 of the "
         "signal, at least 7 segments averaged)"));
  psd_f_max_->setSpecialValueText(tr("fs/2"));
  psd_window_->addItem(tr("Hann"), static_cast<int>(results::SpectralWindow::Hann));
  psd_window_->addItem(tr("rectangular"), static_cast<int>(results::SpectralWindow::Rectangular));
  connect(psd_window_, &QComboBox::activated, this, [this] { takePsdFields(); });
  auto* psd_layout = new QHBoxLayout(psd_bar_);
  psd_layout->setContentsMargins(0, 0, 0, 0);
  psd_layout->addWidget(new QLabel(tr("PSD resolution"), psd_bar_));
  psd_layout->addWidget(psd_resolution_);
  psd_layout->addWidget(new QLabel(tr("window"), psd_bar_));
  psd_layout->addWidget(psd_window_);
  psd_layout->addWidget(new QLabel(tr("f from"), psd_bar_));
  psd_layout->addWidget(psd_f_min_);
  psd_layout->addWidget(new QLabel(tr("to"), psd_bar_));
  psd_layout->addWidget(psd_f_max_);
  psd_bar_->hide();
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  bar->addWidget(new QLabel(tr("x:"), this));
  bar->addWidget(x_choice_);
  bar->addSpacing(12);
  bar->addWidget(psd_bar_);
  bar->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(bar);
  layout->addWidget(view_, 1);
  layout->addWidget(message_);
  connect(job_, &BackgroundJob::failed, this, [this](const QString& error) {
    message_->setText(tr("Cannot plot: %1").arg(error));
    message_->show();
    emit updated();
  });
}

PlotPanel::~PlotPanel() = default;

bool PlotPanel::isBusy() const {
  return job_->isRunning() || export_job_->isRunning();
}

QString PlotPanel::message() const {
  return message_->isVisible() ? message_->text() : QString();
}

void PlotPanel::addChannel(std::shared_ptr<const OpenResult> result, const std::string& path) {
  if (!result) return;
  for (const auto& c : curves_)
    if (c.result->id == result->id && c.path == path) return;  // already plotted
  curves_.push_back({std::move(result), path});
  redraw();
}

void PlotPanel::updateXChoices() {
  const QSignalBlocker block(x_choice_);
  x_choice_->clear();
  x_choice_->addItem(tr("time t"), QString());
  x_choice_->addItem(tr("route position s"), QString("s"));
  std::vector<std::string> paths;
  for (const auto& c : curves_)
    for (const auto& channel : c.result->channels)
      if (std::find(paths.begin(), paths.end(), channel.path) == paths.end()) paths.push_back(channel.path);
  if (!options_.x_axis.empty() && options_.x_axis != "s" &&
      std::find(paths.begin(), paths.end(), options_.x_axis) == paths.end())
    paths.insert(paths.begin(), options_.x_axis);
  for (const auto& p : paths) x_choice_->addItem(QString::fromStdString(p), QString::fromStdString(p));
  x_choice_->setCurrentIndex(std::max(0, x_choice_->findData(QString::fromStdString(options_.x_axis))));
  x_choice_->setEnabled(!options_.psd);
}

void PlotPanel::updatePsdFields() {
  for (auto [field, value] : {std::pair{psd_resolution_, options_.welch.resolution},
                              std::pair{psd_f_min_, options_.f_min}, std::pair{psd_f_max_, options_.f_max}}) {
    const QSignalBlocker block(field);
    field->setValue(value);
  }
  const QSignalBlocker block(psd_window_);
  psd_window_->setCurrentIndex(std::max(0, psd_window_->findData(static_cast<int>(options_.welch.window))));
  psd_bar_->setVisible(options_.psd);
}

void PlotPanel::takePsdFields() {
  options_.welch.resolution = psd_resolution_->value();
  options_.welch.window = static_cast<results::SpectralWindow>(psd_window_->currentData().toInt());
  options_.f_min = psd_f_min_->value();
  options_.f_max = psd_f_max_->value();
  emit activated();
  redraw();
}

void PlotPanel::setXAxis(const std::string& x_axis) {
  if (x_axis == options_.x_axis) return;
  options_.x_axis = x_axis;
  redraw();
}

void PlotPanel::setOptions(const PlotOptions& options) {
  options_ = options;
  redraw();
}

void PlotPanel::showMarker() {
  const bool shown = has_marker_ && !options_.psd && options_.x_axis.empty();
  chart_.setMarker(shown ? marker_ : std::numeric_limits<double>::quiet_NaN());
}

void PlotPanel::clear() {
  curves_.clear();
  redraw();
}

void PlotPanel::removeResult(int result_id) {
  std::erase_if(curves_, [&](const PlotCurve& c) { return c.result->id == result_id; });
  redraw();
}

void PlotPanel::replaceResult(const std::shared_ptr<const OpenResult>& result) {
  bool used = false;
  for (auto& c : curves_)
    if (c.result->id == result->id) c.result = result, used = true;
  if (used) redraw();
}

void PlotPanel::setPsd(bool psd) {
  if (psd == options_.psd) return;
  options_.psd = psd;
  redraw();
}

void PlotPanel::setUnits(results::UnitSystem units) {
  if (units == options_.units) return;
  options_.units = units;
  redraw();
}

void PlotPanel::setTimeMarker(double t) {
  has_marker_ = std::isfinite(t);
  marker_ = t;
  showMarker();
  view_->render();
}

void PlotPanel::resetZoom() {
  for (int side : {vtkAxis::BOTTOM, vtkAxis::LEFT}) chart_.chart()->GetAxis(side)->SetBehavior(vtkAxis::AUTO);
  chart_.chart()->RecalculateBounds();
  view_->render();
}

void PlotPanel::redraw() {
  message_->hide();
  updateXChoices();
  updatePsdFields();
  if (curves_.empty()) {
    shown_ = {};
    chart_.show({"Drop or double-click a channel in the Results panel", "time t [s]", "value", false, false, {}});
    view_->render();
    emit updated();
    return;
  }
  const auto curves = curves_;
  const auto options = options_;
  job_->start([this, curves, options]() -> BackgroundJob::Delivery {
    auto spec = std::make_shared<scene::ChartSpec>(plotSpec(curves, options, kDisplayPoints));
    return [this, spec] {
      shown_ = std::move(*spec);
      chart_.show(shown_);
      showMarker();
      view_->render();
      emit updated();
    };
  });
}

QString PlotPanel::exportPng(const QString& file) {
  const QImage image = view_->grabFramebuffer();
  if (image.isNull()) return tr("the plot has no picture yet");
  if (!image.save(file, "PNG")) return tr("cannot write %1").arg(file);
  return {};
}

QString PlotPanel::exportSvg(const QString& file) {
  if (shown_.curves.empty()) return tr("the plot shows no curve");
  scene::SvgRange range;
  auto* x = chart_.chart()->GetAxis(vtkAxis::BOTTOM);
  auto* y = chart_.chart()->GetAxis(vtkAxis::LEFT);
  if (chart_.curveCount() > 0) {
    range = {x->GetUnscaledMinimum(), x->GetUnscaledMaximum(), y->GetUnscaledMinimum(), y->GetUnscaledMaximum()};
  }
  try {
    writeTextFileAtomic(file.toStdString(), scene::chartSvg(shown_, view_->width(), view_->height(), range));
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  return {};
}

void PlotPanel::exportCsv(const QString& file) {
  const auto curves = curves_;
  const auto options = options_;
  const std::filesystem::path path = file.toStdString();
  auto connections = std::make_shared<std::vector<QMetaObject::Connection>>();
  auto done = [this, connections, file](const QString& error) {
    for (const auto& c : *connections) disconnect(c);
    emit csvExported(file, error);
  };
  connections->push_back(connect(export_job_, &BackgroundJob::failed, this, done));
  export_job_->start([curves, options, path, done]() -> BackgroundJob::Delivery {
    writeTextFileAtomic(path, chartCsv(plotSpec(curves, options, 0)));
    return [done] { done({}); };
  });
}

void PlotPanel::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasFormat(kChannelMime)) event->acceptProposedAction();
}

void PlotPanel::dropEvent(QDropEvent* event) {
  if (!resolver_) return;
  const QString text = QString::fromUtf8(event->mimeData()->data(kChannelMime));
  for (const QString& line : text.split('\n', Qt::SkipEmptyParts)) {
    const auto parts = line.split('\t');
    if (parts.size() != 2) continue;
    if (auto result = resolver_(parts[0].toInt())) {
      curves_.push_back({std::move(result), parts[1].toStdString()});
    }
  }
  event->acceptProposedAction();
  emit activated();
  redraw();
}

bool PlotPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_ && (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::FocusIn))
    emit activated();
  return QWidget::eventFilter(watched, event);
}

}  // namespace railflex::widgets
