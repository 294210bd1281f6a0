#pragma once
// Step 3 of the modal import wizard: the source tool's frequencies (imported modes) next to RailFlex's
// recomputed ones (free, or with a node set clamped) and their relative difference. The eigen-solution
// runs on a worker thread; Cancel releases the page and discards the result when it comes back.
#include <QWizardPage>

#include "ui/widgets/modal_session.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace railflex::widgets {

class BackgroundJob;

class ModalFrequencyPage : public QWizardPage {
  Q_OBJECT
 public:
  ModalFrequencyPage(ModalSession& session, QWidget* parent = nullptr);
  void initializePage() override;
  bool isComplete() const override;

  void compute();
  void cancel();
  bool isComputing() const;
  // Clamped node set ("" free) and number of modes of the next compute().
  void setClamp(const QString& node_set);
  void setModeCount(int modes);

  QTableWidget* table() const { return table_; }
  QString statusText() const;

 signals:
  void computed();

 private:
  void setBusy(bool busy);
  void fillTable();

  ModalSession& session_;
  BackgroundJob* job_;
  QComboBox* clamp_;
  QSpinBox* modes_;
  QPushButton *compute_, *cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
  int computed_revision_ = -1;
};

}  // namespace railflex::widgets
