#include "ui/widgets/modal_frequency_page.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/widgets/background_job.h"

namespace railflex::widgets {

namespace {

QTableWidgetItem* number(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

ModalFrequencyPage::ModalFrequencyPage(ModalSession& session, QWidget* parent)
    : QWizardPage(parent), session_(session), job_(new BackgroundJob(this)) {
  setTitle(tr("Frequencies"));
  setSubTitle(tr("The source tool's frequencies next to RailFlex's eigen-solution of the same matrices."));
  auto* layout = new QVBoxLayout(this);
  auto* controls = new QHBoxLayout;
  clamp_ = new QComboBox;
  modes_ = new QSpinBox;
  modes_->setRange(1, 500);
  modes_->setValue(16);
  compute_ = new QPushButton(tr("Compute"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setEnabled(false);
  controls->addWidget(new QLabel(tr("Boundary:")));
  controls->addWidget(clamp_, 1);
  controls->addSpacing(12);
  controls->addWidget(new QLabel(tr("Modes:")));
  controls->addWidget(modes_);
  controls->addSpacing(12);
  controls->addWidget(compute_);
  controls->addWidget(cancel_);
  layout->addLayout(controls);
  auto* busy = new QHBoxLayout;
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  progress_->setMaximumWidth(220);
  status_ = new QLabel;
  busy->addWidget(progress_);
  busy->addWidget(status_, 1);
  layout->addLayout(busy);
  table_ = new QTableWidget(0, 5);
  table_->setHorizontalHeaderLabels({tr("Mode"), tr("Source tool [Hz]"), tr("Rayleigh quotient [Hz]"),
                                     tr("RailFlex [Hz]"), tr("Relative difference")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setToolTip(
      tr("Rayleigh quotient: sqrt(φᵀKφ / φᵀMφ) / 2π of each imported mode with the analysed K and M. "
         "Relative difference: RailFlex / source tool − 1 (rigid-body modes below 1 Hz have none)."));
  layout->addWidget(table_, 1);

  connect(compute_, &QPushButton::clicked, this, &ModalFrequencyPage::compute);
  connect(cancel_, &QPushButton::clicked, this, &ModalFrequencyPage::cancel);
  connect(job_, &BackgroundJob::finished, this, [this] {
    setBusy(false);
    fillTable();
    emit computed();
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
    setBusy(false);
    status_->setText(tr("<span style='color:#a01010'>Eigen-solution failed: %1</span>").arg(message.toHtmlEscaped()));
  });
  connect(job_, &BackgroundJob::cancelled, this, [this] {
    setBusy(false);
    status_->setText(tr("Cancelled (the solver finishes in the background; its result is discarded)."));
  });
}

void ModalFrequencyPage::initializePage() {
  if (computed_revision_ == session_.revision) return;
  clamp_->clear();
  clamp_->addItem(tr("Free (no node set clamped)"), QString());
  for (const auto& [name, count] : session_.statistics.node_sets)
    clamp_->addItem(tr("Clamp node set %1 (%2 nodes)").arg(QString::fromStdString(name)).arg(count),
                    QString::fromStdString(name));
  modes_->setValue(std::max(16, session_.statistics.imported_modes));
  table_->setRowCount(0);
  compute();
}

bool ModalFrequencyPage::isComplete() const {
  return !job_->isRunning();
}

void ModalFrequencyPage::setClamp(const QString& node_set) {
  clamp_->setCurrentIndex(std::max(0, clamp_->findData(node_set)));
}

void ModalFrequencyPage::setModeCount(int modes) {
  modes_->setValue(modes);
}

bool ModalFrequencyPage::isComputing() const {
  return job_->isRunning();
}

QString ModalFrequencyPage::statusText() const {
  return status_->text();
}

void ModalFrequencyPage::compute() {
  if (!session_.model || job_->isRunning()) return;
  const std::string clamp = clamp_->currentData().toString().toStdString();
  const int modes = modes_->value();
  const int revision = session_.revision;
  ModalSession snapshot;  // the shared pointers only: the matrices are not copied
  snapshot.inputs = session_.inputs;
  snapshot.model = session_.model;
  snapshot.system = session_.system;
  auto timer = std::make_shared<QElapsedTimer>();
  timer->start();
  status_->setText(
      tr("Solving K φ = ω² M φ for %1 modes (%2 DOFs) on a worker thread...").arg(modes).arg(session_.statistics.dofs));
  job_->start([this, snapshot, clamp, modes, revision, timer]() -> BackgroundJob::Delivery {
    auto result = std::make_shared<const fe::EigenResult>(solveSession(snapshot, clamp, modes));
    return [this, result, clamp, revision, timer] {
      if (revision != session_.revision) return;  // files re-imported meanwhile
      session_.eigen = result;
      session_.clamp = clamp;
      computed_revision_ = revision;
      status_->setText(tr("%1 modes, %2 rigid-body, %3 in %4 s.")
                           .arg(result->frequencies_hz.size())
                           .arg(result->rigid_modes)
                           .arg(clamp.empty() ? tr("free") : tr("clamped at %1").arg(QString::fromStdString(clamp)))
                           .arg(timer->elapsed() / 1000.0, 0, 'f', 2));
    };
  });
  setBusy(true);  // after start: isComplete() now sees the running job
}

void ModalFrequencyPage::cancel() {
  job_->cancel();
}

void ModalFrequencyPage::setBusy(bool busy) {
  progress_->setRange(0, busy ? 0 : 1);  // 0..0: Qt's busy indicator (the solver reports no fraction)
  progress_->setValue(busy ? 0 : 1);
  compute_->setEnabled(!busy);
  clamp_->setEnabled(!busy);
  modes_->setEnabled(!busy);
  table_->setEnabled(!busy);
  cancel_->setEnabled(busy);
  emit completeChanged();
}

void ModalFrequencyPage::fillTable() {
  if (!session_.eigen) return;
  const auto& own = session_.eigen->frequencies_hz;
  const auto& tool = session_.model->frequencies_hz;
  const auto& rayleigh = session_.check.rayleigh_hz;
  const int rows = static_cast<int>(std::max(own.size(), tool.size()));
  table_->setRowCount(rows);
  constexpr double kRigidHz = 1.0;  // EigenOptions::rigid_below_hz
  for (int i = 0; i < rows; ++i) {
    table_->setItem(i, 0, number(QString::number(i + 1)));
    table_->setItem(i, 1, number(i < tool.size() ? QString::number(tool[i], 'f', 4) : "-"));
    table_->setItem(i, 2, number(i < rayleigh.size() ? QString::number(rayleigh[i], 'f', 4) : "-"));
    table_->setItem(i, 3, number(i < own.size() ? QString::number(own[i], 'f', 4) : "-"));
    QString diff = "-";
    QColor colour = Qt::black;
    if (i < own.size() && i < tool.size()) {
      if (std::abs(own[i]) < kRigidHz && std::abs(tool[i]) < kRigidHz) {
        diff = tr("rigid");
        colour = QColor(90, 90, 90);
      } else {
        const double d = own[i] / tool[i] - 1;
        diff = QString::number(d, 'e', 2);
        colour = std::abs(d) < 1e-3 ? QColor(20, 120, 40) : QColor(170, 20, 20);
      }
    }
    auto* item = number(diff);
    item->setForeground(colour);
    table_->setItem(i, 4, item);
  }
}

}  // namespace railflex::widgets
