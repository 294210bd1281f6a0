#include "ui/widgets/modal_import_wizard.h"

#include <algorithm>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/base/error.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/modal_campbell_page.h"
#include "ui/widgets/modal_frequency_page.h"
#include "ui/widgets/modal_reduction_page.h"
#include "ui/widgets/modal_shape_page.h"

namespace railflex::widgets {

namespace {

QString toQ(const std::string& s) {
  return QString::fromStdString(s);
}

QDoubleSpinBox* spin(double lo, double hi, double value, int decimals, const QString& suffix) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setValue(value);
  s->setSuffix(suffix);
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------- files

ModalFilesPage::ModalFilesPage(ModalSession& session, QWidget* parent)
    : QWizardPage(parent), session_(session), job_(new BackgroundJob(this)) {
  setTitle(tr("Choose files"));
  setSubTitle(tr("The mesh of an FE tool and, optionally, its stiffness and mass matrices and its mode shapes."));
  auto* outer = new QVBoxLayout(this);
  inputs_box_ = new QWidget;
  auto* layout = new QVBoxLayout(inputs_box_);
  layout->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(inputs_box_);

  auto* files = new QGroupBox(tr("Files"));
  auto* form = new QFormLayout(files);
  mesh_ = fileRow(form, tr("Mesh / model:"),
                  tr("FE meshes (*.inp *.bdf *.nas *.blk *.dat *.cdb *.unv *.uff);;All files (*)"));
  format_ = new QComboBox;
  format_->addItem(tr("Automatic (by extension / content)"), "auto");
  format_->addItem("CalculiX .inp", "calculix");
  format_->addItem("Abaqus .inp", "abaqus");
  format_->addItem("NASTRAN bulk data", "nastran");
  format_->addItem("ANSYS .cdb", "ansys");
  format_->addItem("Universal file .unv", "unv");
  form->addRow(tr("Format:"), format_);
  units_ = new QComboBox;  // docs/fe-import.md "Units": the files carry none, the user says which
  units_->setObjectName("units");
  for (const auto& name : fe::io::unitSystemNames())
    units_->addItem(QString("%1 (%2)").arg(toQ(name), toQ(fe::io::derivedUnits(fe::io::parseUnitSystem(name)))),
                    toQ(name));
  units_->setToolTip(
      tr("The consistent unit system the FE files are written in; mesh, matrices, mode shapes and the file's "
         "material are converted to SI on import (the material below is always in SI)."));
  form->addRow(tr("Units of the files:"), units_);
  stiffness_ = fileRow(form, tr("Stiffness matrix:"), tr("Matrices (*.sti *.mtx *.hb *.rb *.txt);;All files (*)"));
  mass_ = fileRow(form, tr("Mass matrix:"), tr("Matrices (*.mas *.mtx *.hb *.rb *.txt);;All files (*)"));
  dof_map_ = fileRow(form, tr("DOF map:"), tr("Equation maps (*.dof *.mapping);;All files (*)"));
  dof_map_->setPlaceholderText(tr("beside the stiffness matrix (same stem) when empty"));
  shapes_ = fileRow(form, tr("Mode shapes:"), tr("Mode shapes (*.frd *.pch);;All files (*)"));
  shapes_->setPlaceholderText(tr("optional: CalculiX .frd, NASTRAN .pch (a .unv mesh brings its own)"));
  layout->addWidget(files);
  auto* hint =
      new QLabel(tr("<small>What each tool brings: <b>CalculiX</b> .inp with the .sti / .mas (+ .dof) of "
                    "<tt>*FREQUENCY, SOLVER=MATRIXSTORAGE</tt>, or its .frd modes; <b>Abaqus</b> .inp with the .mtx of "
                    "<tt>*MATRIX GENERATE</tt>; <b>NASTRAN</b> bulk data with SOL 103 punch (.pch) eigenvectors; "
                    "<b>ANSYS</b> .cdb with Harwell-Boeing matrices and their .mapping; <b>universal file</b> .unv "
                    "with datasets 2411/2412 and 55/2414. Without matrices RailFlex assembles its own from the "
                    "material below.</small>"));
  hint->setWordWrap(true);
  layout->addWidget(hint);

  auto* lower = new QHBoxLayout;
  auto* material = new QGroupBox(tr("Material (used when the files state none)"));
  auto* mform = new QFormLayout(material);
  E_ = spin(0.001, 10000, 210, 3, tr(" GPa"));
  nu_ = spin(0.0, 0.49, 0.3, 3, "");
  rho_ = spin(1, 100000, 7850, 1, tr(" kg/m³"));
  mform->addRow(tr("Young's modulus E:"), E_);
  mform->addRow(tr("Poisson's ratio ν:"), nu_);
  mform->addRow(tr("Density ρ:"), rho_);
  lower->addWidget(material);
  auto* elements = new QGroupBox(tr("RailFlex's matrices (where none are imported)"));
  auto* eform = new QFormLayout(elements);
  element_ = new QComboBox;
  element_->addItem(tr("hex8 with incompatible modes (C3D8I)"), "hex8i");
  element_->addItem(tr("plain hex8 (C3D8)"), "hex8");
  mass_type_ = new QComboBox;
  mass_type_->addItem(tr("consistent"), "consistent");
  mass_type_->addItem(tr("lumped"), "lumped");
  eform->addRow(tr("Element:"), element_);
  eform->addRow(tr("Mass:"), mass_type_);
  lower->addWidget(elements);
  layout->addLayout(lower);

  auto* busy = new QHBoxLayout;
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  progress_->setValue(0);
  progress_->setMaximumWidth(220);
  progress_->hide();
  status_ = new QLabel;
  cancel_ = new QPushButton(tr("Cancel import"));
  cancel_->hide();
  busy->addWidget(progress_);
  busy->addWidget(status_, 1);
  busy->addWidget(cancel_);
  outer->addLayout(busy);
  error_ = new QLabel;
  error_->setWordWrap(true);
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->setStyleSheet("QLabel { color: #a01010; background: #fdeaea; border: 1px solid #e0a0a0; padding: 6px; }");
  error_->hide();
  outer->addWidget(error_);
  outer->addStretch();
  registerField("mesh*", mesh_);

  connect(cancel_, &QPushButton::clicked, this, &ModalFilesPage::cancelImport);
  connect(job_, &BackgroundJob::progress, this, [this](int percent, const QString& step) {
    progress_->setValue(std::clamp(percent, 0, 100));
    status_->setText(tr("Importing: %1...").arg(step));
  });
  connect(job_, &BackgroundJob::finished, this, [this] {
    setBusy(false);
    emit imported();
    accept_next_ = true;
    if (wizard() && wizard()->currentPage() == this) wizard()->next();
    accept_next_ = false;
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
    setBusy(false);
    status_->clear();
    showError(message);
  });
  connect(job_, &BackgroundJob::cancelled, this, [this] {
    setBusy(false);
    status_->setText(
        tr("Import cancelled (a step that had begun finishes in the background; its result is "
           "discarded)."));
  });
}

QLineEdit* ModalFilesPage::fileRow(QFormLayout* form, const QString& label, const QString& filter, bool save) {
  auto* row = new QHBoxLayout;
  auto* edit = new QLineEdit;
  auto* browse = new QPushButton(tr("Browse..."));
  row->addWidget(edit, 1);
  row->addWidget(browse);
  form->addRow(label, row);
  connect(browse, &QPushButton::clicked, this, [this, edit, label, filter, save] {
    const QString start = edit->text().isEmpty() ? mesh_->text() : edit->text();
    const QString file = save ? QFileDialog::getSaveFileName(this, label, start, filter)
                              : QFileDialog::getOpenFileName(this, label, QFileInfo(start).path(), filter);
    if (!file.isEmpty()) edit->setText(file);
  });
  return edit;
}

void ModalFilesPage::setInputs(const ModalImportInputs& in) {
  mesh_->setText(toQ(in.request.mesh.string()));
  format_->setCurrentIndex(std::max(0, format_->findData(toQ(in.request.format))));
  units_->setCurrentIndex(std::max(0, units_->findData(toQ(fe::io::toString(in.request.units)))));
  stiffness_->setText(toQ(in.request.stiffness.string()));
  mass_->setText(toQ(in.request.mass.string()));
  dof_map_->setText(toQ(in.request.dof_map.string()));
  shapes_->setText(toQ(in.request.shapes.string()));
  E_->setValue(in.material.E / 1e9);
  nu_->setValue(in.material.nu);
  rho_->setValue(in.material.rho);
  element_->setCurrentIndex(in.assembly.formulation == fe::HexFormulation::Standard ? 1 : 0);
  mass_type_->setCurrentIndex(in.assembly.mass == fe::MassType::Lumped ? 1 : 0);
}

ModalImportInputs ModalFilesPage::inputs() const {
  ModalImportInputs in;
  const auto path = [](const QLineEdit* e) { return std::filesystem::path(e->text().trimmed().toStdString()); };
  in.request.mesh = path(mesh_);
  in.request.format = format_->currentData().toString().toStdString();
  in.request.units = fe::io::parseUnitSystem(units_->currentData().toString().toStdString(), "", "units");
  in.request.stiffness = path(stiffness_);
  in.request.mass = path(mass_);
  in.request.dof_map = path(dof_map_);
  in.request.shapes = path(shapes_);
  in.material = {E_->value() * 1e9, nu_->value(), rho_->value()};
  in.assembly.formulation =
      element_->currentData().toString() == "hex8" ? fe::HexFormulation::Standard : fe::HexFormulation::Incompatible;
  in.assembly.mass = mass_type_->currentData().toString() == "lumped" ? fe::MassType::Lumped : fe::MassType::Consistent;
  return in;
}

void ModalFilesPage::startImport() {
  if (job_->isRunning()) return;
  error_->hide();
  error_->clear();
  const auto in = inputs();
  if (in.request.mesh.empty()) {
    showError(toQ(InputError("", "mesh", "choose a mesh file").what()));
    return;
  }
  job_->start([this, in](JobControl& control) -> BackgroundJob::Delivery {
    auto next = std::make_shared<ModalSession>(importSession(in, [&control](int percent, const std::string& step) {
      control.checkCancelled();
      control.report(percent, QString::fromStdString(step));
    }));
    return [this, next] {
      next->revision = session_.revision + 1;
      session_ = std::move(*next);
      status_->setText(
          tr("Imported %1 nodes, %2 elements.").arg(session_.statistics.nodes).arg(session_.statistics.elements));
    };
  });
  setBusy(true);  // after start: isComplete() now sees the running job
  status_->setText(tr("Importing %1 on a worker thread...").arg(toQ(in.request.mesh.filename().string())));
}

void ModalFilesPage::cancelImport() {
  job_->cancel();
}

bool ModalFilesPage::isImporting() const {
  return job_->isRunning();
}

QString ModalFilesPage::errorText() const {
  return error_->isVisible() ? error_->text() : QString();
}

QString ModalFilesPage::statusText() const {
  return status_->text();
}

void ModalFilesPage::showError(const QString& message) {
  error_->setText(tr("<b>The files could not be imported.</b><br>%1").arg(message.toHtmlEscaped()));
  error_->show();
}

bool ModalFilesPage::validatePage() {
  if (accept_next_) return true;
  startImport();
  return false;  // the wizard moves on when the import delivers
}

bool ModalFilesPage::isComplete() const {
  return QWizardPage::isComplete() && !job_->isRunning();
}

void ModalFilesPage::setBusy(bool busy) {
  inputs_box_->setEnabled(!busy);
  progress_->setVisible(busy);
  progress_->setValue(0);
  cancel_->setVisible(busy);
  emit completeChanged();
}

// ----------------------------------------------------------------------------------------- statistics

ModalStatisticsPage::ModalStatisticsPage(ModalSession& session, QWidget* parent)
    : QWizardPage(parent), session_(session) {
  setTitle(tr("Mesh statistics"));
  setSubTitle(tr("What was read, and the checks of it."));
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  table_ = new QTableWidget(0, 2);
  table_->setHorizontalHeaderLabels({tr("Quantity"), tr("Value")});
  sets_ = new QTableWidget(0, 2);
  sets_->setHorizontalHeaderLabels({tr("Node set"), tr("Nodes")});
  for (auto* t : {table_, sets_}) {
    t->verticalHeader()->hide();
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->setAlternatingRowColors(true);
    t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
  }
  top->addWidget(table_, 3);
  top->addWidget(sets_, 2);
  layout->addLayout(top, 1);
  layout->addWidget(new QLabel(tr("Checks:")));
  warnings_ = new QListWidget;
  warnings_->setMaximumHeight(110);
  layout->addWidget(warnings_);
}

void ModalStatisticsPage::initializePage() {
  const auto& st = session_.statistics;
  const auto& m = session_.material;
  std::vector<std::pair<QString, QString>> rows{
      {tr("Nodes"), QString::number(st.nodes)},
      {tr("Elements"), tr("%1 (%2 hex8, %3 wedge6)").arg(st.elements).arg(st.hex8).arg(st.wedge6)},
      {tr("Node sets"), QString::number(st.node_sets.size())},
      {tr("DOFs"), QString::number(st.dofs)},
      {tr("Fixed DOFs (by the imported matrices)"), QString::number(st.fixed_dofs)},
      {tr("Stiffness matrix"), st.stiffness_imported ? tr("imported") : tr("RailFlex's own")},
      {tr("Mass matrix"), st.mass_imported ? tr("imported") : tr("RailFlex's own")},
      {tr("Material"), tr("E = %1 GPa, ν = %2, ρ = %3 kg/m³ (%4)")
                           .arg(m.E / 1e9, 0, 'g', 5)
                           .arg(m.nu)
                           .arg(m.rho, 0, 'g', 6)
                           .arg(st.material_source == "file" ? tr("from the file") : tr("from page 1"))},
      {tr("Imported modes"), QString::number(st.imported_modes)},
      {tr("Mass normalization max |ΦᵀMΦ − I|"),
       st.mass_normalization_error < 0 ? tr("-") : QString::number(st.mass_normalization_error, 'g', 3)},
      {tr("Mass"), tr("%1 kg").arg(st.mass, 0, 'g', 8)},
      {tr("Centre of mass"), tr("(%1, %2, %3) m")
                                 .arg(st.centre_of_mass.x(), 0, 'f', 6)
                                 .arg(st.centre_of_mass.y(), 0, 'f', 6)
                                 .arg(st.centre_of_mass.z(), 0, 'f', 6)},
  };
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    table_->setItem(i, 0, new QTableWidgetItem(rows[i].first));
    table_->setItem(i, 1, new QTableWidgetItem(rows[i].second));
  }
  sets_->setRowCount(static_cast<int>(st.node_sets.size()));
  int r = 0;
  for (const auto& [name, count] : st.node_sets) {
    sets_->setItem(r, 0, new QTableWidgetItem(toQ(name)));
    auto* n = new QTableWidgetItem(QString::number(count));
    n->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    sets_->setItem(r++, 1, n);
  }
  warnings_->clear();
  const QIcon warn = style()->standardIcon(QStyle::SP_MessageBoxWarning);
  const QIcon ok = style()->standardIcon(QStyle::SP_DialogApplyButton);
  for (const auto& w : st.warnings) warnings_->addItem(new QListWidgetItem(warn, toQ(w)));
  if (st.warnings.empty()) warnings_->addItem(new QListWidgetItem(ok, tr("No warnings.")));
}

// ------------------------------------------------------------------------------------------- wizard

ModalImportWizard::ModalImportWizard(QWidget* parent) : QWizard(parent) {
  setWindowTitle(tr("Import Modal Model - RailFlex"));
  setWindowFlag(Qt::Window);
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  setOption(QWizard::NoCancelButton, false);
  files_ = new ModalFilesPage(session_);
  statistics_ = new ModalStatisticsPage(session_);
  frequency_ = new ModalFrequencyPage(session_);
  shape_ = new ModalShapePage(session_);
  reduction_ = new ModalReductionPage(session_);
  reduction_->setFinalPage(true);  // Finish there; Next shows the Campbell diagram
  campbell_ = new ModalCampbellPage(*reduction_);
  setPage(FilesPage, files_);
  setPage(StatisticsPage, statistics_);
  setPage(FrequencyPage, frequency_);
  setPage(ShapePage, shape_);
  setPage(ReductionPage, reduction_);
  setPage(CampbellPage, campbell_);
  resize(1120, 800);
}

ModalImportWizard::~ModalImportWizard() = default;

void ModalImportWizard::done(int result) {
  files_->cancelImport();
  frequency_->cancel();
  reduction_->cancel();
  QWizard::done(result);
}

}  // namespace railflex::widgets
