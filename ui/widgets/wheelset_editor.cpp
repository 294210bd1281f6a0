#include "ui/widgets/wheelset_editor.h"

#include <chrono>
#include <mutex>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <vtkContextInteractorStyle.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "core/base/json_file.h"
#include "core/fe/mesh_export.h"
#include "core/fe/model_input.h"
#include "core/fe/rfmodal.h"
#include "core/fe/wheelset_mesh.h"
#include "core/profile/profile_io.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/campbell_panel.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/track_property_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"
#include "ui/widgets/wheelset_document.h"

namespace railflex::widgets {

namespace {

// Gmsh keeps global state: one wheelset mesh at a time, also when a cancelled one is still finishing.
std::mutex& meshMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

// One meshing run: the worker fills mesh or error; the editor reads them after `done`.
struct WheelsetEditor::Job {
  fe::WheelsetGeometry geometry;
  std::optional<fe::Mesh> mesh;
  std::string error;
  double seconds = 0;
};

// One reduction run.
struct WheelsetEditor::ReduceJob {
  fe::ReductionInputs inputs;
  std::filesystem::path out;
  std::vector<double> frequencies_hz;
  int correction_vectors = 0;
  std::shared_ptr<const fe::ModalBody> body;
  bool reused = false;
  std::string error;
  double seconds = 0;
};

WheelsetEditor::WheelsetEditor(QWidget* parent)
    : QMainWindow(parent, Qt::Window), document_(new WheelsetDocument(this)), worker_(new BackgroundJob(this)) {
  setObjectName("wheelset-editor");
  resize(1360, 860);
  createLayout();
  createActions();
  connect(document_, &WheelsetDocument::changed, this, &WheelsetEditor::onChanged);
  connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &WheelsetEditor::updateTitle);
  newWheelset();
}

WheelsetEditor::~WheelsetEditor() = default;

void WheelsetEditor::createLayout() {
  properties_ = new TrackPropertyPanel(
      document_, [this]() -> const std::vector<Issue>& { return document_->issues(); },
      [](const std::string& p) { return describeWheelsetPointer(p); }, "", fe::wheelsetGeometrySchema(), this);
  properties_->setShowObjectArrays(true, 4);  // segments and profile points start collapsed
  properties_->setFieldFilter([](const std::string& object, const std::string& key) {
    return !(object.empty() && (key == "format" || key == "version"));
  });
  connect(properties_, &TrackPropertyPanel::statusMessage, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  help_ = new QLabel(this);
  help_->setWordWrap(true);
  help_->setTextFormat(Qt::RichText);
  help_->setMinimumHeight(70);
  help_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  help_->setStyleSheet("QLabel { background: #f6f7f9; border: 1px solid #d8dbe0; padding: 6px; }");
  help_->setText(
      tr("<span style='color:#666'>Select a parameter to see its description, unit and expected "
         "range. Double-click a value to edit it; Ctrl+Z undoes.</span>"));
  connect(properties_, &TrackPropertyPanel::fieldHelp, help_, &QLabel::setText);
  problems_ = new QListWidget(this);
  problems_->setMaximumHeight(110);
  problems_->setToolTip(tr("Problems of the wheelset; double-click one to go to its field"));
  connect(problems_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    std::string at = item->data(Qt::UserRole).toString().toStdString();
    // The nearest shown row: the field itself or the object containing it.
    while (!at.empty() && !properties_->itemOf(at)) at = at.substr(0, at.rfind('/'));
    if (auto* row = properties_->itemOf(at)) properties_->setCurrentItem(row);
  });

  auto* left = new QWidget(this);
  auto* left_layout = new QVBoxLayout(left);
  left_layout->setContentsMargins(4, 4, 4, 4);
  left_layout->addWidget(new QLabel(tr("<b>Wheelset parameters</b>"), this));
  left_layout->addWidget(properties_, 1);
  left_layout->addWidget(help_);
  left_layout->addWidget(new QLabel(tr("<b>Problems</b>"), this));
  left_layout->addWidget(problems_);

  section_view_ = new VtkOpenGLWidget(this);
  section_.view()->SetRenderWindow(section_view_->renderWindow());
  auto chart_style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  chart_style->SetScene(section_.view()->GetScene());
  section_view_->setInteractorStyle(chart_style);
  section_view_->setMinimumHeight(260);
  section_view_->installEventFilter(this);

  mesh_view_ = new VtkOpenGLWidget(this);
  mesh_view_->renderWindow()->AddRenderer(mesh_scene_.renderer());
  mesh_view_->setMinimumHeight(260);
  mesh_view_->setToolTip(tr("Left drag: rotate    Middle / Shift-left drag: pan    Wheel: zoom"));

  statistics_ = new QLabel(tr("No mesh yet: Wheelset > Mesh (Ctrl+M)"), this);
  statistics_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);  // busy: Gmsh reports no progress
  progress_->setMaximumWidth(160);
  progress_->setVisible(false);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->setVisible(false);
  cancel_button_->setToolTip(tr("Discard the mesh being made (Gmsh cannot be stopped mid-way; its result is dropped)"));
  connect(cancel_button_, &QPushButton::clicked, this, &WheelsetEditor::cancelMesh);
  clip_ = new QCheckBox(tr("Clip to the section"), this);
  clip_->setToolTip(tr("Remove the elements on the camera side of the plane x = 0 to show the cross-section"));
  connect(clip_, &QCheckBox::toggled, this, [this](bool on) {
    mesh_scene_.setClipped(on);
    mesh_view_->render();
  });
  auto* reset_view = new QPushButton(tr("Reset view"), this);
  connect(reset_view, &QPushButton::clicked, this, [this] {
    mesh_scene_.resetCamera();
    mesh_view_->render();
  });

  auto* mesh_bar = new QWidget(this);
  auto* bar = new QHBoxLayout(mesh_bar);
  bar->setContentsMargins(4, 2, 4, 2);
  bar->addWidget(statistics_, 1);
  bar->addWidget(progress_);
  bar->addWidget(cancel_button_);
  bar->addWidget(clip_);
  bar->addWidget(reset_view);
  auto* mesh_panel = new QWidget(this);
  auto* mesh_layout = new QVBoxLayout(mesh_panel);
  mesh_layout->setContentsMargins(0, 0, 0, 0);
  mesh_layout->setSpacing(0);
  mesh_layout->addWidget(mesh_view_, 1);
  mesh_layout->addWidget(mesh_bar);

  campbell_ = new CampbellPanel(this);
  tabs_ = new QTabWidget(this);
  tabs_->addTab(mesh_panel, tr("3D mesh"));
  tabs_->addTab(campbell_, tr("Campbell diagram"));
  tabs_->setTabToolTip(1, tr("Eigenfrequencies of the free spinning wheelset against the spin speed, of the last "
                             "reduction (Wheelset > Reduce...) or of an .rfmodal file"));

  auto* right = new QSplitter(Qt::Vertical, this);
  right->addWidget(section_view_);
  right->addWidget(tabs_);
  right->setStretchFactor(0, 2);
  right->setStretchFactor(1, 3);
  right->setSizes({330, 500});
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  split->setSizes({430, 930});
  setCentralWidget(split);
}

void WheelsetEditor::createActions() {
  auto* file_menu = menuBar()->addMenu(tr("&File"));
  auto* new_action = file_menu->addAction(tr("&New"), this, [this] {
    if (maybeSave()) newWheelset();
  });
  new_action->setShortcut(QKeySequence::New);
  auto* open_action = file_menu->addAction(tr("&Open..."), this, [this] {
    if (!maybeSave()) return;
    const QString f = QFileDialog::getOpenFileName(this, tr("Open wheelset"), {}, tr("Wheelset files (*.json)"));
    if (!f.isEmpty()) openFile(f.toStdString());
  });
  open_action->setShortcut(QKeySequence::Open);
  auto* save_action = file_menu->addAction(tr("&Save"), this, &WheelsetEditor::save);
  save_action->setShortcut(QKeySequence::Save);
  file_menu->addAction(tr("Save &As..."), this, &WheelsetEditor::saveAs)->setShortcut(QKeySequence::SaveAs);
  file_menu->addSeparator();
  file_menu->addAction(tr("&Close"), this, &QWidget::close)->setShortcut(QKeySequence::Close);

  auto* edit_menu = menuBar()->addMenu(tr("&Edit"));
  auto* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  auto* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit_menu->addAction(undo);
  edit_menu->addAction(redo);

  auto* wheelset_menu = menuBar()->addMenu(tr("&Wheelset"));
  wheelset_menu->addAction(tr("Import &Profile..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Wheel profile"), {},
                                                   tr("Profiles (*.prw *.ban *.txt *.csv *.dat);;All files (*)"));
    if (!f.isEmpty()) importProfile(f.toStdString());
  });
  wheelset_menu->addAction(tr("Add &Brake Disc Pair"), this, [this] {
    nlohmann::json discs = document_->value("/brake_discs");
    if (!discs.is_array()) discs = nlohmann::json::array();
    const double at = 0.15 + 0.2 * static_cast<double>(discs.size() / 2);
    discs.push_back({{"position", -at}, {"thickness", 0.11}, {"outer_radius", 0.32}});
    discs.push_back({{"position", at}, {"thickness", 0.11}, {"outer_radius", 0.32}});
    document_->edit("/brake_discs", discs, tr("Add brake disc pair"));
  });
  wheelset_menu->addAction(tr("&Remove Brake Discs"), this, [this] {
    document_->edit("/brake_discs", nlohmann::json::array(), tr("Remove brake discs"));
  });
  wheelset_menu->addSeparator();
  mesh_action_ = wheelset_menu->addAction(tr("&Mesh"), this, &WheelsetEditor::startMesh);
  mesh_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
  mesh_action_->setToolTip(tr("Mesh the wheelset (Gmsh quads revolved into hex8 / wedge6) on a worker thread"));
  cancel_action_ = wheelset_menu->addAction(tr("&Cancel Meshing"), this, &WheelsetEditor::cancelMesh);
  reduce_action_ = wheelset_menu->addAction(tr("&Reduce..."), this, [this] {
    std::unique_ptr<QDialog> dialog(createReduceDialog());
    if (dialog->exec() != QDialog::Accepted) return;
    const int modes = dialog->findChild<QSpinBox*>("modes")->value();
    const auto correction = dialog->findChild<QCheckBox*>("static_correction")->isChecked()
                                ? fe::StaticCorrection::Tread
                                : fe::StaticCorrection::None;
    QString f = QFileDialog::getSaveFileName(this, tr("Write modal body"), {}, tr("Modal bodies (*.rfmodal)"));
    if (f.isEmpty()) return;
    if (!f.endsWith(".rfmodal")) f += ".rfmodal";
    startReduce(modes, f.toStdString(), correction);
  });
  reduce_action_->setToolTip(tr("Craig-Bampton reduction of the mesh to a .rfmodal on a worker thread"));
  auto* campbell_action = wheelset_menu->addAction(tr("Ca&mpbell Diagram"), this, &WheelsetEditor::showCampbell);
  campbell_action->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
  campbell_action->setToolTip(tr("Frequencies of the spinning wheelset against the speed, for the last reduction"));
  export_action_ = wheelset_menu->addAction(tr("&Export Mesh..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export mesh"), {},
                                                   tr("VTK unstructured grid (*.vtu);;CalculiX / Abaqus deck (*.inp)"));
    if (!f.isEmpty()) exportMesh(f.toStdString());
  });

  auto* tools = addToolBar(tr("Wheelset"));
  tools->setObjectName("wheelset-toolbar");
  tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  tools->addAction(new_action);
  tools->addAction(open_action);
  tools->addAction(save_action);
  tools->addSeparator();
  tools->addAction(mesh_action_);
  tools->addAction(export_action_);
  tools->addAction(reduce_action_);
  updateActions();
}

bool WheelsetEditor::eventFilter(QObject* watched, QEvent* event) {
  if (watched == section_view_ && event->type() == QEvent::Resize) {
    section_.fitAxes(section_view_->width(), section_view_->height());
    section_view_->render();
  }
  return QMainWindow::eventFilter(watched, event);
}

void WheelsetEditor::newWheelset() {
  file_.clear();
  document_->reset(WheelsetDocument::defaultWheelset());
  updateTitle();
}

bool WheelsetEditor::openFile(const std::filesystem::path& file) {
  try {
    const nlohmann::json j = railflex::readJsonFile(file);
    if (!j.is_object() || j.value("format", std::string()) != "railflex-wheelset")
      throw InputError(file.string(), "/format", "expected \"railflex-wheelset\" (a wheelset file)");
    file_ = file;
    document_->reset(j);  // problems, if any, show in the list for the user to fix
    updateTitle();
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot open %1").arg(toQString(file)), QString::fromUtf8(e.what()));
    return false;
  }
}

bool WheelsetEditor::saveTo(const std::filesystem::path& file) {
  try {
    nlohmann::json j = document_->json();
    j["format"] = "railflex-wheelset";
    j["version"] = 1;
    railflex::writeJsonFile(file, j);
    file_ = file;
    document_->undoStack()->setClean();
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(toQString(file)), 5000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot save %1").arg(toQString(file)), QString::fromUtf8(e.what()));
    return false;
  }
}

bool WheelsetEditor::save() {
  return file_.empty() ? saveAs() : saveTo(file_);
}

bool WheelsetEditor::saveAs() {
  QString f = QFileDialog::getSaveFileName(this, tr("Save wheelset"), toQString(file_), tr("Wheelset files (*.json)"));
  if (f.isEmpty()) return false;
  if (!f.endsWith(".json")) f += ".json";
  return saveTo(f.toStdString());
}

bool WheelsetEditor::maybeSave() {
  if (!document_->isModified()) return true;
  const auto answer = QMessageBox::warning(this, tr("Wheelset model"), tr("The wheelset has unsaved changes."),
                                           QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void WheelsetEditor::closeEvent(QCloseEvent* event) {
  if (maybeSave()) {
    worker_->cancel();  // a running worker finishes on its own; its result is dropped
    job_.reset();
    reduce_job_.reset();
    event->accept();
  } else {
    event->ignore();
  }
}

void WheelsetEditor::showError(const QString& what, const QString& detail) {
  statusBar()->showMessage(what, 8000);
  if (QApplication::platformName() == "offscreen" || qEnvironmentVariableIsSet("RAILFLEX_NO_DIALOGS")) return;
  QMessageBox::warning(this, tr("Wheelset model"), what + "\n\n" + detail);
}

bool WheelsetEditor::importProfile(const std::filesystem::path& file) {
  try {
    const auto p = profile::readProfileFile(file.string(), profile::ProfileSide::Wheel);
    std::vector<Eigen::Vector2d> points;
    for (const auto& q : p.points()) points.emplace_back(q.y, q.z);
    const double spacing = document_->geometry() ? document_->geometry()->mesh.profile_spacing : 0.001;
    document_->edit("/wheel/profile", WheelsetDocument::profileJson(points, std::min(spacing, 0.0025)),
                    tr("Profile from %1").arg(toQString(file.filename())));
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot read the profile %1").arg(toQString(file)), QString::fromUtf8(e.what()));
    return false;
  }
}

void WheelsetEditor::onChanged() {
  properties_->refresh();
  problems_->clear();
  for (const auto& issue : document_->issues()) {
    auto* item = new QListWidgetItem(
        QString("%1: %2").arg(describeWheelsetPointer(issue.location), QString::fromStdString(issue.message)),
        problems_);
    item->setData(Qt::UserRole, QString::fromStdString(issue.location));
    item->setForeground(QColor(170, 20, 20));
    item->setToolTip(QString::fromStdString(issue.location));
  }
  if (const auto& g = document_->geometry()) {
    try {
      section_.setOutline(fe::wheelsetOutline(*g), g->wheel.nominal_radius, g->wheel.tape_distance);
    } catch (const std::exception& e) {
      section_.clear(std::string("outline failed: ") + e.what());
    }
  } else {
    section_.clear("Invalid wheelset: see Problems");
  }
  section_.fitAxes(section_view_->width(), section_view_->height());
  section_view_->render();
  if (mesh_) mesh_current_ = false;
  if (mesh_ && !isBusy())
    statistics_->setText(statistics_->text().split(" (out of date)").first() + tr(" (out of date)"));
  updateActions();
}

bool WheelsetEditor::startMesh() {
  if (isBusy() || !document_->geometry()) return false;
  auto job = std::make_shared<Job>();
  job->geometry = *document_->geometry();
  job_ = job;
  setBusy(true);
  worker_->start([this, job]() -> BackgroundJob::Delivery {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      std::lock_guard lock(meshMutex());
      job->mesh = fe::wheelsetMesh(job->geometry);
    } catch (const std::exception& e) {
      job->error = e.what();
    }
    job->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return [this, job] { onMeshDone(job); };
  });
  return true;
}

void WheelsetEditor::cancelMesh() {
  if (!isBusy()) return;
  const bool reducing = reduce_job_ != nullptr;
  worker_->cancel();
  job_.reset();
  reduce_job_.reset();
  setBusy(false);
  statistics_->setText(reducing ? tr("Reduction cancelled (the worker finishes in the background; its file is "
                                     "written but not shown)")
                                : tr("Meshing cancelled (the worker finishes in the background; its result is "
                                     "discarded)"));
}

QDialog* WheelsetEditor::createReduceDialog() {
  auto* dialog = new QDialog(this);
  dialog->setWindowTitle(tr("Craig-Bampton reduction"));
  auto* form = new QFormLayout(dialog);
  auto* modes = new QSpinBox;
  modes->setObjectName("modes");
  modes->setRange(1, 200);
  modes->setValue(20);
  form->addRow(tr("Fixed-interface modes (interfaces: the two journals):"), modes);
  auto* correction = new QCheckBox(tr("Static correction for the wheel-rail loads (12 modes more)"));
  correction->setObjectName("static_correction");
  correction->setChecked(true);
  correction->setToolTip(
      tr("Adds the static responses to unit loads on the running surfaces (residual attachment modes, the "
         "circumferential harmonics that reach the axle), so that axle stresses and journal loads follow the "
         "full FE model at every wheel angle"));
  form->addRow(correction);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  form->addRow(buttons);
  return dialog;
}

bool WheelsetEditor::startReduce(int modes, const std::filesystem::path& out, fe::StaticCorrection correction) {
  if (isBusy() || !mesh_ || !mesh_current_ || !document_->geometry() || modes < 1) return false;
  auto job = std::make_shared<ReduceJob>();
  auto& in = job->inputs;
  in.mesh = *mesh_;
  in.material = document_->geometry()->material;
  // Lumped masses, as railflex reduce and the scenarios' reductions: the multibody engine's elastic body
  // lumps the masses at the nodes and needs modes orthonormal with them.
  in.assembly.mass = fe::MassType::Lumped;
  const auto& axle = document_->geometry()->axle;
  in.cb.interface_sets = {axle.front().name, axle.back().name};
  in.cb.fixed_interface_modes = modes;
  in.cb.static_correction = correction;
  in.source = file_.empty() ? std::string("wheelset editor (unsaved)") : file_.string();
  in.source_hash = fe::hashText(document_->json().dump());
  job->out = out;
  reduce_job_ = job;
  setBusy(true);
  statistics_->setText(tr("Reducing (%1 modes) on the worker thread...").arg(modes));
  worker_->start([this, job]() -> BackgroundJob::Delivery {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      auto body = std::make_shared<fe::ModalBody>();
      job->reused = fe::reduceOrReuse(job->inputs, job->out, *body);
      job->frequencies_hz.assign(body->frequencies_hz.data(),
                                 body->frequencies_hz.data() + body->frequencies_hz.size());
      job->correction_vectors = body->correction_vectors;
      job->body = std::move(body);
    } catch (const std::exception& e) {
      job->error = e.what();
    }
    job->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return [this, job] { onReduceDone(job); };
  });
  return true;
}

void WheelsetEditor::onReduceDone(const std::shared_ptr<ReduceJob>& job) {
  if (job != reduce_job_) return;  // cancelled
  reduce_job_.reset();
  setBusy(false);
  if (!job->error.empty()) {
    statistics_->setText(tr("Reduction failed: %1").arg(QString::fromStdString(job->error)));
    showError(tr("Reduction failed"), QString::fromStdString(job->error));
  } else {
    reduced_hz_ = job->frequencies_hz;
    reduced_correction_vectors_ = job->correction_vectors;
    campbell_->setBody(job->body, toQString(job->out.filename()));
    QStringList first;
    for (size_t i = 0; i < reduced_hz_.size() && first.size() < 6; ++i)
      first << QString::number(reduced_hz_[i], 'f', 1);
    statistics_->setText(tr("%1 %2: %3 modes (%4 of them static correction) in %5 s; first frequencies [Hz]: %6")
                             .arg(job->reused ? tr("Reused") : tr("Wrote"), toQString(job->out.filename()))
                             .arg(reduced_hz_.size())
                             .arg(job->correction_vectors)
                             .arg(job->seconds, 0, 'f', 1)
                             .arg(first.join(", ")));
  }
  emit reduceFinished();
}

void WheelsetEditor::showCampbell() {
  tabs_->setCurrentWidget(campbell_);
  if (campbell_->body() && !campbell_->diagram() && !campbell_->isComputing()) campbell_->compute();
}

void WheelsetEditor::onMeshDone(const std::shared_ptr<Job>& job) {
  if (job != job_) return;  // cancelled
  job_.reset();
  setBusy(false);
  if (!job->mesh) {
    statistics_->setText(tr("Meshing failed: %1").arg(QString::fromStdString(job->error)));
    showError(tr("Meshing failed"), QString::fromStdString(job->error));
    emit meshFinished();
    return;
  }
  mesh_ = std::move(job->mesh);
  mesh_current_ = document_->geometry().has_value();
  const auto& m = *mesh_;
  const auto& rs = m.revolved;
  statistics_->setText(tr("<b>%1</b> nodes &nbsp; <b>%2</b> hex8 &nbsp; <b>%3</b> wedge6 &nbsp; <b>%4</b> sections of "
                          "%5&deg; &nbsp; <b>%6</b> profile nodes per section &nbsp; %7 DOFs &nbsp; (%8 s)")
                           .arg(m.nodeCount())
                           .arg(m.countOf(fe::ElementType::Hex8))
                           .arg(m.countOf(fe::ElementType::Wedge6))
                           .arg(rs.section_count)
                           .arg(rs.d_alpha * 180.0 / 3.14159265358979323846, 0, 'g', 4)
                           .arg(rs.profile_sizes.empty() ? 0 : rs.profile_sizes[0])
                           .arg(m.dofCount())
                           .arg(job->seconds, 0, 'f', 1));
  mesh_scene_.setMesh(m);
  mesh_view_->render();
  updateActions();
  emit meshFinished();
}

bool WheelsetEditor::exportMesh(const std::filesystem::path& file) {
  if (!mesh_) return false;
  try {
    if (file.extension() == ".inp") {
      fe::InpOptions options;
      options.with_material = true;
      if (document_->geometry()) options.material = document_->geometry()->material;
      fe::writeInp(file, *mesh_, options);
    } else {
      fe::writeVtu(file, *mesh_);
    }
    statusBar()->showMessage(tr("Exported %1").arg(toQString(file)), 5000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot export %1").arg(toQString(file)), QString::fromUtf8(e.what()));
    return false;
  }
}

void WheelsetEditor::setBusy(bool busy) {
  progress_->setVisible(busy);
  cancel_button_->setVisible(busy);
  properties_->setEnabled(!busy);
  if (busy) statistics_->setText(tr("Meshing on the worker thread..."));
  updateActions();
}

void WheelsetEditor::updateActions() {
  if (!mesh_action_) return;
  mesh_action_->setEnabled(!isBusy() && document_->geometry().has_value());
  cancel_action_->setEnabled(isBusy());
  export_action_->setEnabled(mesh_.has_value() && !isBusy());
  reduce_action_->setEnabled(mesh_.has_value() && mesh_current_ && !isBusy());
}

void WheelsetEditor::updateTitle() {
  const QString name = file_.empty() ? tr("untitled") : toQString(file_.filename());
  setWindowTitle(tr("%1[*] - Wheelset Model - RailFlex").arg(name));
  setWindowModified(document_->isModified());
}

}  // namespace railflex::widgets
