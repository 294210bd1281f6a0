#pragma once
// Step 5 of the modal import wizard: Craig-Bampton reduction (fe::reduce) of the imported model with the
// chosen band (number of fixed-interface modes or all up to fmax) and interface node sets, on a worker
// thread with Cancel (result discarded), the orthogonalized frequencies, and saving the .rfmodal file.
#include <memory>

#include <QWizardPage>

#include "core/fe/rfmodal.h"
#include "ui/widgets/modal_session.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QTableWidget;

namespace railflex::widgets {

class BackgroundJob;

class ModalReductionPage : public QWizardPage {
  Q_OBJECT
 public:
  ModalReductionPage(ModalSession& session, QWidget* parent = nullptr);
  void initializePage() override;
  bool isComplete() const override;

  void setModeCount(int modes);     // band by count
  void setMaxFrequency(double hz);  // band up to fmax
  void setInterfaceSets(const QStringList& names);
  QStringList interfaceSets() const;

  void reduce();
  void cancel();
  bool isReducing() const;
  std::shared_ptr<const fe::ModalBody> body() const { return body_; }
  // Writes the reduced body; on failure shows the error and returns false.
  bool saveTo(const QString& file);
  void save();  // asks for the file
  QString statusText() const;
  QTableWidget* table() const { return table_; }
  // Full model's frequencies in the band (same interface ties, free), when the comparison was asked for.
  const Eigen::VectorXd& fullModelHz() const { return full_model_hz_; }
  double orthonormalityError() const { return orthonormality_error_; }

 signals:
  void reduced();

 private:
  void setBusy(bool busy);
  void fillTable();

  ModalSession& session_;
  BackgroundJob* job_;
  QRadioButton *by_count_, *by_fmax_;
  QSpinBox* count_;
  QDoubleSpinBox *fmax_, *damping_;
  QCheckBox* compare_;
  QListWidget* sets_;
  QPushButton *reduce_, *cancel_, *save_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
  std::shared_ptr<const fe::ModalBody> body_;
  Eigen::VectorXd full_model_hz_;
  double orthonormality_error_ = -1;
  QString summary_;  // of the last reduction
  int sets_revision_ = -1;
};

}  // namespace railflex::widgets
