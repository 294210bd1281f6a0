#pragma once
// Edit > Preferences (Ctrl+,): result units, the 3D view's magnification, the number of recent files,
// what a start without a file shows. OK and Apply store them (QSettings) and emit applied(), so the windows
// take them at once; Restore Defaults fills in the defaults (stored on OK / Apply).
#include <QDialog>

#include "ui/widgets/app_settings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace railflex::widgets {

class PreferencesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PreferencesDialog(const Preferences& current, QWidget* parent = nullptr);

  Preferences preferences() const;  // as the fields show them
  void setPreferences(const Preferences& p);
  // Stores the fields' preferences and emits applied (what OK and Apply do).
  void apply();

  QComboBox* unitsField() const { return units_; }
  QDoubleSpinBox* magnificationField() const { return magnification_; }
  QSpinBox* recentFilesField() const { return recent_; }
  QComboBox* startField() const { return start_; }

 signals:
  void applied(const Preferences& preferences);

 private:
  QComboBox* units_;
  QDoubleSpinBox* magnification_;
  QSpinBox* recent_;
  QComboBox* start_;
};

}  // namespace railflex::widgets
