#include "ui/widgets/result_plot_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <QAction>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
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
#include "ui/widgets/background_job.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

std::shared_ptr<OpenResult> loadResult(const std::filesystem::path& file, int id) {
  auto reader = std::make_shared<const results::ResultFile>(file);
  auto r = std::make_shared<OpenResult>();
  r->id = id;
  r->file = file;
  const auto folder = file.parent_path().filename().string();
  r->label = QString::fromStdString(folder.empty() ? file.filename().string() : folder);
  r->info = reader->runInfo();
  r->channels = reader->channels();
  r->time = reader->read("/time");
  try {
    r->steps = reader->solverStatistic("steps");
  } catch (const std::exception&) {  // a killed run may not have written its statistics
  }
  r->reader = std::move(reader);
  return r;
}

scene::ChartSpec plotSpec(const std::vector<PlotCurve>& curves, bool psd, size_t max_points,
                          results::UnitSystem units) {
  scene::ChartSpec spec;
  // Colour by channel, line style by run, in order of appearance.
  std::map<std::string, int> colours;
  std::map<int, int> styles;
  for (const auto& c : curves) {
    colours.emplace(c.path, static_cast<int>(colours.size()));
    styles.emplace(c.result->id, static_cast<int>(styles.size()));
  }
  const bool several_runs = styles.size() > 1;
  std::string unit;
  bool one_unit = true;
  for (size_t k = 0; k < curves.size(); ++k) {
    const auto& c = curves[k];
    const auto& info = c.result->reader->channel(c.path);
    const auto display = results::displayUnit(info.unit, units);
    if (k > 0 && display.unit != unit) one_unit = false;
    unit = display.unit;
    std::vector<double> values = c.result->reader->read(c.path);
    const std::vector<double>& time = c.result->time;
    const size_t n = std::min(values.size(), time.size());  // a running file may be one dataset ahead
    values.resize(n);
    for (double& v : values) v *= display.scale;
    scene::ChartCurve curve;
    curve.label = display.unit.empty() ? c.path : c.path + " [" + display.unit + "]";
    if (several_runs) curve.label = c.result->label.toStdString() + ": " + curve.label;
    curve.colour = colours.at(c.path);
    curve.style = static_cast<scene::LineStyle>(styles.at(c.result->id) % 4);
    if (psd) {
      std::vector<double> t(time.begin(), time.begin() + static_cast<long>(n));
      const auto window = results::sampleWindow(t, -1, -1);
      if (window.size() < 16)
        throw InputError(c.result->file.string(), c.path,
                         "a PSD needs at least 16 samples, the file has " + std::to_string(window.size()));
      const double dt = results::uniformStep(t, window, c.result->file.string());
      const auto s = results::welch(values, dt);
      char rms[64];
      std::snprintf(rms, sizeof rms, ", rms %.4g", s.rms);
      curve.label += rms;
      curve.x = s.frequency;
      curve.y = s.psd;
    } else if (max_points > 0) {
      results::decimateMinMax(std::span(time).first(n), values, max_points, curve.x, curve.y);
    } else {
      curve.x.assign(time.begin(), time.begin() + static_cast<long>(n));
      curve.y = std::move(values);
    }
    spec.curves.push_back(std::move(curve));
  }
  const std::string unit_text = one_unit && !unit.empty() ? unit : "";
  if (psd) {
    spec.title = "Power spectral density";
    spec.x_label = "frequency f [Hz]";
    spec.y_label = unit_text.empty() ? "PSD [unit^2/Hz]" : "PSD [" + unit_text + "^2/Hz]";
    spec.log_x = spec.log_y = true;
  } else {
    spec.title = curves.size() == 1 ? curves.front().path : "Result channels";
    spec.x_label = "time t [s]";
    spec.y_label = unit_text.empty() ? "value (units in the legend)" : "value [" + unit_text + "]";
  }
  return spec;
}

std::string chartCsv(const scene::ChartSpec& spec) {
  const bool shared =
      std::all_of(spec.curves.begin(), spec.curves.end(), [&](const auto& c) { return c.x == spec.curves[0].x; });
  const std::string x_name = spec.x_label.empty() ? "x" : spec.x_label;
  std::string out;
  auto quoted = [](const std::string& s) {
    std::string q(1, '"');
    for (char ch : s) {
      q += ch;
      if (ch == '"') q += ch;
    }
    q += '"';
    return q;
  };
  size_t rows = 0;
  for (size_t k = 0; k < spec.curves.size(); ++k) {
    const auto& c = spec.curves[k];
    if (!shared && k > 0) out += ',';
    if (!shared || k == 0) out += quoted(shared ? x_name : x_name + " (" + c.label + ")");
    out += ',';
    out += quoted(c.label);
    rows = std::max(rows, c.x.size());
  }
  out += '\n';
  char number[32];
  for (size_t i = 0; i < rows; ++i) {
    for (size_t k = 0; k < spec.curves.size(); ++k) {
      const auto& c = spec.curves[k];
      auto put = [&](const std::vector<double>& v, bool first) {
        if (!first) out += ',';
        if (i < v.size()) {
          std::snprintf(number, sizeof number, "%.17g", v[i]);
          out += number;
        }
      };
      if (!shared || k == 0) put(c.x, k == 0);
      put(c.y, false);
    }
    out += '\n';
  }
  return out;
}

PlotPanel::PlotPanel(QWidget* parent)
    : QWidget(parent),
      view_(new VtkOpenGLWidget(this)),
      message_(new QLabel(this)),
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
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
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

void PlotPanel::clear() {
  curves_.clear();
  redraw();
}

void PlotPanel::removeResult(int result_id) {
  std::erase_if(curves_, [&](const PlotCurve& c) { return c.result->id == result_id; });
  redraw();
}

void PlotPanel::setPsd(bool psd) {
  if (psd == psd_) return;
  psd_ = psd;
  redraw();
}

void PlotPanel::setUnits(results::UnitSystem units) {
  if (units == units_) return;
  units_ = units;
  redraw();
}

void PlotPanel::setTimeMarker(double t) {
  has_marker_ = std::isfinite(t);
  marker_ = t;
  chart_.setMarker(has_marker_ && !psd_ ? t : std::numeric_limits<double>::quiet_NaN());
  view_->render();
}

void PlotPanel::resetZoom() {
  for (int side : {vtkAxis::BOTTOM, vtkAxis::LEFT}) chart_.chart()->GetAxis(side)->SetBehavior(vtkAxis::AUTO);
  chart_.chart()->RecalculateBounds();
  view_->render();
}

void PlotPanel::redraw() {
  message_->hide();
  if (curves_.empty()) {
    shown_ = {};
    chart_.show({"Drop or double-click a channel in the Results panel", "time t [s]", "value", false, false, {}});
    view_->render();
    emit updated();
    return;
  }
  const auto curves = curves_;
  const bool psd = psd_;
  const auto units = units_;
  job_->start([this, curves, psd, units]() -> BackgroundJob::Delivery {
    auto spec = std::make_shared<scene::ChartSpec>(plotSpec(curves, psd, kDisplayPoints, units));
    return [this, spec] {
      shown_ = std::move(*spec);
      chart_.show(shown_);
      chart_.setMarker(has_marker_ && !psd_ ? marker_ : std::numeric_limits<double>::quiet_NaN());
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

void PlotPanel::exportCsv(const QString& file) {
  const auto curves = curves_;
  const bool psd = psd_;
  const auto units = units_;
  const std::filesystem::path path = file.toStdString();
  auto connections = std::make_shared<std::vector<QMetaObject::Connection>>();
  auto done = [this, connections, file](const QString& error) {
    for (const auto& c : *connections) disconnect(c);
    emit csvExported(file, error);
  };
  connections->push_back(connect(export_job_, &BackgroundJob::failed, this, done));
  export_job_->start([curves, psd, units, path, done]() -> BackgroundJob::Delivery {
    writeTextFileAtomic(path, chartCsv(plotSpec(curves, psd, 0, units)));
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
