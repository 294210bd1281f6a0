#include "ui/widgets/modal_reduction_page.h"

#include <cmath>

#include <QCheckBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include "core/fe/model_input.h"
#include "ui/widgets/background_job.h"

namespace railflex::widgets {

namespace {

QTableWidgetItem* number(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

ModalReductionPage::ModalReductionPage(ModalSession& session, QWidget* parent)
    : QWizardPage(parent), session_(session), job_(new BackgroundJob(this)) {
  setTitle(tr("Craig-Bampton reduction"));
  setSubTitle(tr("Choose the band and the interface node sets, reduce, and save the reduced body (.rfmodal)."));
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  auto* band = new QGroupBox(tr("Fixed-interface modes"));
  auto* bform = new QFormLayout(band);
  by_count_ = new QRadioButton(tr("Number:"));
  by_fmax_ = new QRadioButton(tr("All up to:"));
  by_count_->setChecked(true);
  count_ = new QSpinBox;
  count_->setRange(1, 500);
  count_->setValue(20);  // as railflex reduce
  fmax_ = new QDoubleSpinBox;
  fmax_->setRange(1, 1e6);
  fmax_->setDecimals(1);
  fmax_->setValue(2000);
  fmax_->setSuffix(tr(" Hz"));
  damping_ = new QDoubleSpinBox;
  damping_->setRange(0, 100);
  damping_->setDecimals(2);
  damping_->setValue(1.0);
  damping_->setSuffix(tr(" % of critical"));
  bform->addRow(by_count_, count_);
  bform->addRow(by_fmax_, fmax_);
  bform->addRow(tr("Modal damping:"), damping_);
  compare_ = new QCheckBox(tr("Compare with the full model (same ties)"));
  compare_->setChecked(true);
  compare_->setToolTip(
      tr("Also solves the full model, free with the same rigid interface ties, in the retained band."));
  bform->addRow(compare_);
  left->addWidget(band);
  auto* interfaces = new QGroupBox(tr("Interface node sets (one 6-DOF point each)"));
  auto* iform = new QVBoxLayout(interfaces);
  sets_ = new QListWidget;
  iform->addWidget(sets_);
  left->addWidget(interfaces, 1);
  auto* buttons = new QHBoxLayout;
  reduce_ = new QPushButton(tr("Reduce"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setEnabled(false);
  save_ = new QPushButton(tr("Save .rfmodal..."));
  save_->setEnabled(false);
  buttons->addWidget(reduce_);
  buttons->addWidget(cancel_);
  buttons->addStretch();
  buttons->addWidget(save_);
  left->addLayout(buttons);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  left->addWidget(progress_);
  auto* leftWidget = new QWidget;
  leftWidget->setLayout(left);
  leftWidget->setFixedWidth(360);
  layout->addWidget(leftWidget);

  auto* right = new QVBoxLayout;
  status_ = new QLabel(tr("Not reduced yet."));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  right->addWidget(status_);
  table_ = new QTableWidget(0, 5);
  table_->setHorizontalHeaderLabels(
      {tr("Mode"), tr("Craig-Bampton [Hz]"), tr("Full model [Hz]"), tr("Relative difference"), tr("Damping ratio")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  right->addWidget(table_, 1);
  layout->addLayout(right, 1);

  connect(reduce_, &QPushButton::clicked, this, &ModalReductionPage::reduce);
  connect(cancel_, &QPushButton::clicked, this, &ModalReductionPage::cancel);
  connect(save_, &QPushButton::clicked, this, &ModalReductionPage::save);
  connect(job_, &BackgroundJob::finished, this, [this] {
    setBusy(false);
    fillTable();
    emit reduced();
  });
  connect(job_, &BackgroundJob::progress, this,
          [this](int, const QString& step) { status_->setText(tr("Reducing on a worker thread: %1...").arg(step)); });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
    setBusy(false);
    status_->setText(tr("<span style='color:#a01010'>Reduction failed: %1</span>").arg(message.toHtmlEscaped()));
  });
  connect(job_, &BackgroundJob::cancelled, this, [this] {
    setBusy(false);
    status_->setText(tr("Cancelled (the reduction finishes in the background; its result is discarded)."));
  });
}

void ModalReductionPage::initializePage() {
  if (sets_revision_ == session_.revision) return;
  sets_revision_ = session_.revision;
  sets_->clear();
  for (const auto& [name, count] : session_.statistics.node_sets) {
    auto* item = new QListWidgetItem(tr("%1  (%2 nodes)").arg(QString::fromStdString(name)).arg(count));
    item->setData(Qt::UserRole, QString::fromStdString(name));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
    sets_->addItem(item);
  }
  body_.reset();
  table_->setRowCount(0);
  save_->setEnabled(false);
  status_->setText(tr("Not reduced yet."));
}

bool ModalReductionPage::isComplete() const {
  return !job_->isRunning();
}

void ModalReductionPage::setModeCount(int modes) {
  by_count_->setChecked(true);
  count_->setValue(modes);
}

void ModalReductionPage::setMaxFrequency(double hz) {
  by_fmax_->setChecked(true);
  fmax_->setValue(hz);
}

void ModalReductionPage::setInterfaceSets(const QStringList& names) {
  for (int i = 0; i < sets_->count(); ++i) {
    auto* item = sets_->item(i);
    item->setCheckState(names.contains(item->data(Qt::UserRole).toString(), Qt::CaseInsensitive) ? Qt::Checked
                                                                                                 : Qt::Unchecked);
  }
}

QStringList ModalReductionPage::interfaceSets() const {
  QStringList names;
  for (int i = 0; i < sets_->count(); ++i)
    if (sets_->item(i)->checkState() == Qt::Checked) names << sets_->item(i)->data(Qt::UserRole).toString();
  return names;
}

bool ModalReductionPage::isReducing() const {
  return job_->isRunning();
}

QString ModalReductionPage::statusText() const {
  return status_->text();
}

void ModalReductionPage::reduce() {
  if (!session_.model || job_->isRunning()) return;
  // Only settings and shared pointers here: copying the mesh and matrices and hashing the source files
  // happen on the worker thread.
  fe::ReductionInputs settings;
  settings.material = session_.material;
  settings.assembly = session_.inputs.assembly;
  for (const auto& name : interfaceSets()) settings.cb.interface_sets.push_back(name.toStdString());
  settings.cb.fixed_interface_modes = count_->value();
  settings.cb.fmax = by_fmax_->isChecked() ? fmax_->value() : 0.0;
  settings.cb.damping_ratio = damping_->value() / 100;
  settings.cb.compare_full_model = compare_->isChecked();
  settings.source = session_.inputs.request.mesh.string();
  settings.units = fe::io::toString(session_.inputs.request.units);
  const auto model = session_.model;
  const auto system = session_.system;
  const int revision = session_.revision;
  auto timer = std::make_shared<QElapsedTimer>();
  timer->start();
  status_->setText(tr("Reducing %1 DOFs with %2 interface set(s) on a worker thread...")
                       .arg(session_.statistics.dofs)
                       .arg(settings.cb.interface_sets.size()));
  job_->start([this, settings, model, system, revision, timer](JobControl& control) -> BackgroundJob::Delivery {
    control.report(-1, tr("hashing the source files"));
    auto in = std::make_shared<fe::ReductionInputs>(settings);
    in->mesh = model->mesh;
    if (model->hasStiffness() || model->hasMass()) in->matrices = *system;
    std::string hashes;
    for (const auto& f : model->files) hashes += fe::hashFile(f) + ";";
    in->source_hash = fe::hashText(hashes);
    control.checkCancelled();
    control.report(-1, tr("Craig-Bampton reduction"));
    auto body = std::make_shared<const fe::ModalBody>(fe::reduce(*in));
    return [this, body, revision, timer] {
      if (revision != session_.revision) return;
      body_ = body;
      // The reduction's checks travel in the provenance (core/fe/model_input.cpp).
      const auto p = nlohmann::json::parse(body->provenance, nullptr, false);
      full_model_hz_.resize(0);
      orthonormality_error_ = -1;
      if (p.is_object()) {
        if (p.contains("full_model_hz")) {
          const auto f = p["full_model_hz"].get<std::vector<double>>();
          full_model_hz_ = Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
        }
        orthonormality_error_ = p.value("orthonormality_error", -1.0);
      }
      summary_ = tr("%1 modes (orthogonalized Craig-Bampton set, rigid-body modes removed), "
                    "max |HᵀMH − I| = %2, mass %3 kg, reduced in %4 s.")
                     .arg(body->frequencies_hz.size())
                     .arg(orthonormality_error_, 0, 'g', 2)
                     .arg(body->mass, 0, 'g', 6)
                     .arg(timer->elapsed() / 1000.0, 0, 'f', 2);
      status_->setText(summary_);
    };
  });
  setBusy(true);  // after start: isComplete() now sees the running job
}

void ModalReductionPage::cancel() {
  job_->cancel();
}

void ModalReductionPage::setBusy(bool busy) {
  progress_->setRange(0, busy ? 0 : 1);
  progress_->setValue(busy ? 0 : 1);
  for (QWidget* w :
       std::initializer_list<QWidget*>{reduce_, by_count_, by_fmax_, count_, fmax_, damping_, compare_, sets_})
    w->setEnabled(!busy);
  save_->setEnabled(!busy && body_);
  cancel_->setEnabled(busy);
  emit completeChanged();
}

void ModalReductionPage::fillTable() {
  save_->setEnabled(body_ != nullptr);
  if (!body_) return;
  const auto& f = body_->frequencies_hz;
  table_->setRowCount(static_cast<int>(f.size()));
  for (int i = 0; i < f.size(); ++i) {
    table_->setItem(i, 0, number(QString::number(i + 1)));
    table_->setItem(i, 1, number(QString::number(f[i], 'f', 3)));
    const bool full = i < full_model_hz_.size();
    const double rel = full ? f[i] / full_model_hz_[i] - 1 : 0.0;
    table_->setItem(i, 2, number(full ? QString::number(full_model_hz_[i], 'f', 3) : "-"));
    auto* diff = number(full ? QString::number(rel, 'e', 2) : "-");
    // Craig-Bampton is accurate well below the highest fixed-interface mode and drifts above it.
    if (full) diff->setForeground(std::abs(rel) < 1e-2 ? QColor(20, 120, 40) : QColor(170, 100, 0));
    table_->setItem(i, 3, diff);
    table_->setItem(i, 4,
                    number(i < body_->damping_ratio.size() ? QString::number(body_->damping_ratio[i], 'f', 4) : "-"));
  }
}

bool ModalReductionPage::saveTo(const QString& file) {
  if (!body_) return false;
  try {
    fe::writeRfmodal(file.toStdString(), *body_);
    status_->setText(summary_ + "<br>" + tr("Saved %1.").arg(file.toHtmlEscaped()));
    return true;
  } catch (const std::exception& e) {
    status_->setText(
        tr("<span style='color:#a01010'>Could not save: %1</span>").arg(QString(e.what()).toHtmlEscaped()));
    return false;
  }
}

void ModalReductionPage::save() {
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Save reduced body"), QString(), tr("RailFlex modal body (*.rfmodal)"));
  if (!file.isEmpty()) saveTo(file.endsWith(".rfmodal") ? file : file + ".rfmodal");
}

}  // namespace railflex::widgets
