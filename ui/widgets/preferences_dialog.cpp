#include "ui/widgets/preferences_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace railflex::widgets {

PreferencesDialog::PreferencesDialog(const Preferences& current, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Preferences"));
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  units_ = new QComboBox(this);
  units_->addItem(tr("Engineering: mm, kN, kN m, MPa, mrad"), static_cast<int>(results::UnitSystem::Engineering));
  units_->addItem(tr("SI: m, N, N m, Pa, rad"), static_cast<int>(results::UnitSystem::SI));
  units_->setToolTip(
      tr("Units of the result channels: the Results panel, the plot docks, their CSV export and the run's plots. "
         "Other units (m/s, m/s^2, Hz, ...) are shown as stored."));
  form->addRow(tr("Result &units:"), units_);
  auto* note =
      new QLabel(tr("The property editor always shows the scenario's SI units, as the file stores them."), this);
  note->setWordWrap(true);
  note->setEnabled(false);  // drawn as a hint
  form->addRow(QString(), note);

  magnification_ = new QDoubleSpinBox(this);
  magnification_->setRange(Preferences::kMinMagnification, Preferences::kMaxMagnification);
  magnification_->setDecimals(0);
  magnification_->setPrefix(tr("x "));
  magnification_->setToolTip(
      tr("The 3D view draws displacements, yaw and roll magnified by this factor; the toolbar's field starts at it"));
  form->addRow(tr("3D &magnification:"), magnification_);

  recent_ = new QSpinBox(this);
  recent_->setRange(Preferences::kMinRecentFiles, Preferences::kMaxRecentFiles);
  recent_->setToolTip(tr("Scenarios listed in File > Open Recent and on the welcome page"));
  form->addRow(tr("&Recent files kept:"), recent_);

  start_ = new QComboBox(this);
  start_->addItem(tr("Show the welcome page"), false);
  start_->addItem(tr("Reopen the last scenario"), true);
  start_->setToolTip(tr("What railflex-gui shows when it is started without a file"));
  form->addRow(tr("On &start:"), start_);

  auto* buttons = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Apply | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults,
      this);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    apply();
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::Apply), &QPushButton::clicked, this, &PreferencesDialog::apply);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          [this] { setPreferences(Preferences{}); });

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addStretch(1);
  layout->addWidget(buttons);
  setPreferences(current);
}

Preferences PreferencesDialog::preferences() const {
  Preferences p;
  p.units = static_cast<results::UnitSystem>(units_->currentData().toInt());
  p.magnification = magnification_->value();
  p.max_recent_files = recent_->value();
  p.reopen_last_scenario = start_->currentData().toBool();
  return p;
}

void PreferencesDialog::setPreferences(const Preferences& p) {
  units_->setCurrentIndex(units_->findData(static_cast<int>(p.units)));
  magnification_->setValue(p.magnification);
  recent_->setValue(p.max_recent_files);
  start_->setCurrentIndex(start_->findData(p.reopen_last_scenario));
}

void PreferencesDialog::apply() {
  const Preferences p = preferences();
  p.save();
  emit applied(p);
}

}  // namespace railflex::widgets
