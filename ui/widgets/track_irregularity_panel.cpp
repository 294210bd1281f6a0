#include "ui/widgets/track_irregularity_panel.h"

#include <chrono>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "core/track/track_schema.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/track_document.h"
#include "ui/widgets/track_property_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

struct TrackIrregularityPanel::Result {
  scene::IrregularityPlotData data;
  std::string error;
  double seconds = 0;
};

TrackIrregularityPanel::TrackIrregularityPanel(TrackDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), job_(new BackgroundJob(this, BackgroundJob::Overlap::Serial)) {
  const schema::Field* field = track::trackSchema().find("irregularities");
  properties_ = new TrackPropertyPanel(document, "/irregularities", *field->object, this);
  // Only the fields the chosen source uses (a field that holds a value is always shown, so that a
  // problem in it stays visible).
  properties_->setFieldFilter([this](const std::string& object, const std::string& key) {
    if (object != "/irregularities" || key == "source") return true;
    if (!document_->value(object + "/" + key).is_null()) return true;
    const auto source = document_->value("/irregularities/source");
    const std::string s = source.is_string() ? source.get<std::string>() : std::string("none");
    if (s == "measured") return key == "file" || key == "scale";
    if (s == "psd") {
      const auto spectrum = document_->value("/irregularities/spectrum");
      return key != "file" && (key != "table_file" || (spectrum.is_string() && spectrum == "table"));
    }
    return false;
  });
  channel_ = new QComboBox(this);
  channel_->addItems({tr("vertical"), tr("alignment"), tr("cross level"), tr("gauge")});
  channel_->setToolTip(tr("Channel whose PSD is plotted against the target"));
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  help_ = new QLabel(this);
  help_->setWordWrap(true);
  help_->setTextFormat(Qt::RichText);
  help_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  help_->setFrameShape(QFrame::StyledPanel);
  help_->setMargin(6);
  help_->setMinimumHeight(80);
  help_->setText(
      tr("<span style='color:#666'>Select a field to see its description, expected type and "
         "default.</span>"));
  connect(properties_, &TrackPropertyPanel::fieldHelp, help_, &QLabel::setText);
  connect(properties_, &TrackPropertyPanel::statusMessage, this, &TrackIrregularityPanel::statusMessage);

  view_ = new VtkOpenGLWidget(this);
  plot_.view()->SetRenderWindow(view_->renderWindow());
  auto style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  style->SetScene(plot_.view()->GetScene());
  view_->setInteractorStyle(style);
  view_->setMinimumSize(400, 260);

  // The charts on top; below them the fields, and the channel choice, status and help beside them.
  auto* side = new QWidget(this);
  auto* side_layout = new QVBoxLayout(side);
  side_layout->setContentsMargins(0, 0, 0, 0);
  auto* channel_row = new QHBoxLayout();
  channel_row->addWidget(new QLabel(tr("PSD of"), this));
  channel_row->addWidget(channel_, 1);
  side_layout->addLayout(channel_row);
  side_layout->addWidget(status_);
  side_layout->addWidget(help_, 1);
  auto* bottom = new QSplitter(Qt::Horizontal, this);
  bottom->addWidget(properties_);
  bottom->addWidget(side);
  bottom->setSizes({520, 380});
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(view_);
  split->addWidget(bottom);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 0);
  split->setSizes({520, 300});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split);

  connect(channel_, &QComboBox::currentIndexChanged, this, [this](int index) {
    plot_.setChannel(static_cast<track::Channel>(index));
    view_->render();
  });
  timer_.setSingleShot(true);
  timer_.setInterval(150);
  connect(&timer_, &QTimer::timeout, this, &TrackIrregularityPanel::start);
}

TrackIrregularityPanel::~TrackIrregularityPanel() {
  // A running synthesis finishes on its own (job_ detaches it); its result is dropped.
  view_->renderWindow()->RemoveRenderer(plot_.renderer());
}

void TrackIrregularityPanel::refresh() {
  properties_->refresh();
  timer_.start();
}

void TrackIrregularityPanel::start() {
  const auto& description = document_->description();
  if (!description) {
    status_->setText(
        tr("<span style='color:#b00000'>The track has problems; the plots show the last valid one.</span>"));
    return;
  }
  // Only the route and the irregularities matter here.
  const std::string key = document_->value("/route").dump() + document_->value("/irregularities").dump();
  if (key == computed_key_ && !busy_) return;
  computed_key_ = key;
  busy_ = true;
  status_->setText(tr("Synthesizing the irregularities..."));
  const track::TrackDescription d = *description;
  job_->start([this, d]() -> BackgroundJob::Delivery {
    auto result = std::make_shared<Result>();
    const auto t0 = std::chrono::steady_clock::now();
    try {
      result->data = scene::irregularityPlotData(d);
    } catch (const std::exception& e) {
      result->error = e.what();
    }
    result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return [this, result] { onResult(result); };  // on the GUI thread, unless superseded meanwhile
  });
}

void TrackIrregularityPanel::onResult(const std::shared_ptr<Result>& result) {
  busy_ = false;
  if (!result->error.empty()) {
    status_->setText(
        tr("<span style='color:#b00000'>%1</span>").arg(QString::fromStdString(result->error).toHtmlEscaped()));
    data_ = {};
  } else {
    data_ = result->data;
    if (data_.s.empty()) {
      status_->setText(tr("No irregularities (source \"none\")."));
    } else {
      const auto& v = data_.channel[0];
      status_->setText(tr("%1 samples over %2 m in %3 s. Vertical RMS %4 mm%5.")
                           .arg(data_.s.size())
                           .arg(data_.length, 0, 'f', 1)
                           .arg(result->seconds, 0, 'f', 2)
                           .arg(1e3 * v.rms_signal, 0, 'f', 2)
                           .arg(data_.spectrum.empty() ? QString()
                                                       : tr(" (target %1 mm, %2)")
                                                             .arg(1e3 * v.rms_target, 0, 'f', 2)
                                                             .arg(QString::fromStdString(data_.spectrum))));
    }
  }
  plot_.setData(data_);
  plot_.setChannel(static_cast<track::Channel>(channel_->currentIndex()));
  view_->render();
  emit updated();
}

}  // namespace railflex::widgets
