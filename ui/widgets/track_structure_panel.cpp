#include "ui/widgets/track_structure_panel.h"

#include <cmath>

#include <fmt/format.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "core/track/track_schema.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/track_document.h"
#include "ui/widgets/track_property_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

namespace {
constexpr double kAxleSpacing = 2.5;  // two wheelsets of a bogie [m]
}

struct TrackStructurePanel::Result {
  scene::TrackStructureDeflection deflection;
  std::string error;
  double x_load = 0;
};

TrackStructurePanel::TrackStructurePanel(TrackDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), job_(new BackgroundJob(this, BackgroundJob::Overlap::Serial)) {
  const schema::Field* field = track::trackSchema().find("model");
  properties_ = new TrackPropertyPanel(document, "/model", *field->object, this);
  // Show the model type and the parameters of that type only.
  properties_->setFieldFilter([this](const std::string& object, const std::string& key) {
    if (object != "/model" || key == "type") return true;
    const auto type = document_->value("/model/type");
    return key == (type.is_string() ? type.get<std::string>() : std::string("rigid"));
  });
  // Absent rail properties come from the named section: show its values.
  properties_->setDefaultHint([this](const std::string& pointer) -> QString {
    const std::string stem = "/model/elastic/rail/";
    if (pointer.rfind(stem, 0) != 0) return {};
    const auto name = document_->value("/model/elastic/rail/section");
    track::RailSection r;
    try {
      r = track::railSection(name.is_string() ? name.get<std::string>() : std::string("60E1"));
    } catch (const std::exception&) {
      return {};
    }
    const std::string key = pointer.substr(stem.size());
    const std::pair<const char*, double> values[] = {{"E", r.E},
                                                     {"G", r.G},
                                                     {"density", r.density},
                                                     {"area", r.area},
                                                     {"I_vertical", r.I_vertical},
                                                     {"I_lateral", r.I_lateral},
                                                     {"J_torsion", r.J_torsion},
                                                     {"shear_factor_vertical", r.shear_factor_vertical},
                                                     {"shear_factor_lateral", r.shear_factor_lateral},
                                                     {"foot_depth", r.foot_depth}};
    for (const auto& [k, value] : values)
      if (key == k) return QString::number(value, 'g', 6) + "  (" + QString::fromStdString(r.name) + ")";
    return {};
  });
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
  connect(properties_, &TrackPropertyPanel::statusMessage, this, &TrackStructurePanel::statusMessage);

  origin_ = new QDoubleSpinBox(this);
  origin_->setRange(0, 1e6);
  origin_->setDecimals(1);
  origin_->setSuffix(" m");
  origin_->setToolTip(tr("Route position s of the start of the elastic section shown"));
  load_ = new QDoubleSpinBox(this);
  load_->setRange(1, 500);
  load_->setDecimals(0);
  load_->setValue(100);
  load_->setSuffix(" kN");
  load_->setToolTip(tr("Static wheel load per rail of two wheelsets 2.5 m apart at the middle of the section"));
  scale_ = new QDoubleSpinBox(this);
  scale_->setRange(1, 5000);
  scale_->setDecimals(0);
  scale_->setValue(200);
  scale_->setPrefix("x ");
  scale_->setToolTip(tr("The displacements are drawn magnified by this factor"));
  show_deflection_ = new QCheckBox(tr("Static deflection under two wheel loads"), this);
  show_deflection_->setChecked(true);
  status_ = new QLabel(this);
  status_->setWordWrap(true);

  auto* form = new QFormLayout();
  form->addRow(tr("Section at s"), origin_);
  form->addRow(show_deflection_);
  form->addRow(tr("Wheel load"), load_);
  form->addRow(tr("Drawn"), scale_);

  view_ = new VtkOpenGLWidget(this);
  view_->renderWindow()->AddRenderer(scene_.renderer());
  view_->setMinimumSize(400, 300);
  view_->setToolTip(tr("Left drag: rotate    Middle drag or Shift+left: pan    Wheel or right drag: zoom"));

  // The 3D view on top; below it the model fields, and the preview settings, status and help beside them.
  auto* side = new QWidget(this);
  auto* side_layout = new QVBoxLayout(side);
  side_layout->setContentsMargins(0, 0, 0, 0);
  side_layout->addLayout(form);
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
  split->setSizes({480, 340});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split);

  timer_.setSingleShot(true);
  timer_.setInterval(120);
  connect(&timer_, &QTimer::timeout, this, &TrackStructurePanel::start);
  for (auto* spin : {origin_, load_, scale_})
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this] {
      built_key_.clear();
      timer_.start();
    });
  connect(show_deflection_, &QCheckBox::toggled, this, [this] {
    built_key_.clear();
    timer_.start();
  });
}

TrackStructurePanel::~TrackStructurePanel() {
  // A running solve finishes on its own (job_ detaches it); its result is dropped.
  view_->renderWindow()->RemoveRenderer(scene_.renderer());
}

void TrackStructurePanel::refresh() {
  properties_->refresh();
  timer_.start();
}

void TrackStructurePanel::start() {
  const auto& description = document_->description();
  if (!description) {
    status_->setText(
        tr("<span style='color:#b00000'>The track has problems; the view shows the last valid one.</span>"));
    return;
  }
  const std::string key =
      document_->value("/route").dump() + document_->value("/model").dump() +
      fmt::format("{} {} {} {}", origin_->value(), load_->value(), scale_->value(), show_deflection_->isChecked());
  if (key == built_key_) return;
  built_key_ = key;
  const track::TrackDescription d = *description;
  const auto alignment = track::buildAlignment(d.route);
  origin_->setMaximum(std::max(0.0, alignment.length()));
  scene_.build(d.model.elastic, alignment, origin_->value(), d.route.rail_distance);
  const bool elastic = d.model.type == track::TrackModelType::Elastic;
  if (!elastic || !show_deflection_->isChecked()) {
    job_->cancel();  // a preview still being solved is dropped
    busy_ = false;
    scene_.setCaption(elastic ? ""
                              : fmt::format("The {} track model has no elastic section; shown: the elastic "
                                            "track parameters",
                                            document_->value("/model/type").is_string()
                                                ? document_->value("/model/type").get<std::string>()
                                                : std::string("rigid")));
    status_->setText(elastic ? tr("Elastic track section.")
                             : tr("Choose type \"elastic\" for the deflection preview."));
    view_->render();
    emit updated();
    return;
  }
  busy_ = true;
  status_->setText(tr("Solving the static deflection..."));
  view_->render();
  const double force = 1e3 * load_->value();
  job_->start([this, d, force]() -> BackgroundJob::Delivery {
    auto result = std::make_shared<Result>();
    try {
      const track::ElasticTrack section(d.model.elastic, d.route.rail_distance);
      // Two wheelsets at the middle of the section, each wheel on a sleeper bay middle.
      const double bay = d.model.elastic.sleeper_spacing;
      result->x_load = (std::floor(0.5 * section.length() / bay - 0.5 * kAxleSpacing / bay) + 0.5) * bay;
      const auto q =
          scene::staticDeflection(section, {{result->x_load, force}, {result->x_load + kAxleSpacing, force}});
      result->deflection = scene::deflectionOf(section, q);
    } catch (const std::exception& e) {
      result->error = e.what();
    }
    return [this, result] { onResult(result); };  // on the GUI thread, unless superseded meanwhile
  });
}

void TrackStructurePanel::showRunDeflection(const scene::TrackStructureDeflection& deflection, double section_origin,
                                            double time) {
  const auto& description = document_->description();
  if (!description) return;
  job_->cancel();  // a preview still being solved is dropped
  busy_ = false;
  timer_.stop();
  {
    const QSignalBlocker block_origin(origin_), block_toggle(show_deflection_);
    show_deflection_->setChecked(false);
    if (std::abs(origin_->value() - section_origin) > 1e-9 || built_key_ != "run") {
      origin_->setValue(section_origin);
      scene_.build(description->model.elastic, track::buildAlignment(description->route), section_origin,
                   description->route.rail_distance);
    }
  }
  built_key_ = "run";  // the next edit or preview change rebuilds the preview
  scene_.setDeflection(deflection, scale_->value());
  scene_.followPosition(scene_.peakPosition());  // the camera goes with the loaded part
  status_->setText(tr("Run at t = %1 s: largest displacement %2 mm.")
                       .arg(time, 0, 'f', 3)
                       .arg(1e3 * scene_.maxDeflection(), 0, 'f', 3));
  scene_.setCaption(fmt::format("Run: t = {:.3f} s, largest displacement {:.2f} mm, drawn x{:.0f}", time,
                                1e3 * scene_.maxDeflection(), scale_->value()));
  view_->render();
}

void TrackStructurePanel::onResult(const std::shared_ptr<Result>& result) {
  busy_ = false;
  if (!result->error.empty()) {
    status_->setText(
        tr("<span style='color:#b00000'>%1</span>").arg(QString::fromStdString(result->error).toHtmlEscaped()));
  } else {
    scene_.setDeflection(result->deflection, scale_->value());
    scene_.resetCamera(result->x_load + 0.5 * kAxleSpacing);
    const std::string caption = fmt::format(
        "Static deflection, 2 x {:.0f} kN per rail at x = {:.2f} / {:.2f} m: "
        "max {:.2f} mm, drawn x{:.0f}",
        load_->value(), result->x_load, result->x_load + kAxleSpacing, 1e3 * scene_.maxDeflection(), scale_->value());
    scene_.setCaption(caption);
    status_->setText(tr("Largest rail deflection %1 mm under %2 kN per wheel.")
                         .arg(1e3 * scene_.maxDeflection(), 0, 'f', 3)
                         .arg(load_->value(), 0, 'f', 0));
  }
  view_->render();
  emit updated();
}

}  // namespace railflex::widgets
