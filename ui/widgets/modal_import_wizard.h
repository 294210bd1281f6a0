#pragma once
// Tools > Import Modal Model...: a non-modal wizard that brings a mesh (and optionally matrices and mode
// shapes) from an FE tool into RailFlex: choose the files, see what was read, compare the tool's
// frequencies with RailFlex's own, look at the mode shapes, reduce by Craig-Bampton and save the
// reduced body as .rfmodal, and (optionally) look at its Campbell diagram. The long steps (import, eigen-solution,
// reduction) run on worker threads (BackgroundJob) with a progress indication and Cancel; closing the wizard cancels
// them.
#include <QWizard>
#include <QWizardPage>

#include "ui/widgets/modal_session.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace railflex::widgets {

class BackgroundJob;
class ModalCampbellPage;
class ModalFrequencyPage;
class ModalShapePage;
class ModalReductionPage;

// Step 1: mesh / matrix / mode files, format, material and RailFlex's element. Next starts the import on a
// worker thread (the page shows its steps, Next is disabled, Cancel stops it); when it is done the wizard
// moves on, on failure the page shows the error.
class ModalFilesPage : public QWizardPage {
  Q_OBJECT
 public:
  ModalFilesPage(ModalSession& session, QWidget* parent = nullptr);
  void setInputs(const ModalImportInputs& inputs);
  ModalImportInputs inputs() const;
  // Starts importing the chosen files into the session (no-op while an import runs).
  void startImport();
  void cancelImport();
  bool isImporting() const;
  QString errorText() const;
  QString statusText() const;
  bool validatePage() override;
  bool isComplete() const override;

 signals:
  void imported();

 private:
  QLineEdit* fileRow(QFormLayout* form, const QString& label, const QString& filter, bool save = false);
  void setBusy(bool busy);
  void showError(const QString& message);

  ModalSession& session_;
  BackgroundJob* job_;
  QWidget* inputs_box_;
  QLineEdit *mesh_, *stiffness_, *mass_, *dof_map_, *shapes_;
  QComboBox *format_, *units_, *element_, *mass_type_;
  QDoubleSpinBox *E_, *nu_, *rho_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QLabel *status_, *error_;
  bool accept_next_ = false;  // the import just delivered: the next validatePage() lets the wizard move on
};

// Step 2: what was read.
class ModalStatisticsPage : public QWizardPage {
  Q_OBJECT
 public:
  ModalStatisticsPage(ModalSession& session, QWidget* parent = nullptr);
  void initializePage() override;
  QTableWidget* table() const { return table_; }
  QListWidget* warnings() const { return warnings_; }

 private:
  ModalSession& session_;
  QTableWidget* table_;
  QTableWidget* sets_;
  QListWidget* warnings_;
};

class ModalImportWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { FilesPage, StatisticsPage, FrequencyPage, ShapePage, ReductionPage, CampbellPage };
  explicit ModalImportWizard(QWidget* parent = nullptr);
  ~ModalImportWizard() override;
  // Closing (Cancel, Finish, the window's close button) cancels the work still running.
  void done(int result) override;

  const ModalSession& session() const { return session_; }
  ModalFilesPage* filesPage() const { return files_; }
  ModalStatisticsPage* statisticsPage() const { return statistics_; }
  ModalFrequencyPage* frequencyPage() const { return frequency_; }
  ModalShapePage* shapePage() const { return shape_; }
  ModalReductionPage* reductionPage() const { return reduction_; }
  ModalCampbellPage* campbellPage() const { return campbell_; }

 private:
  ModalSession session_;
  ModalFilesPage* files_;
  ModalStatisticsPage* statistics_;
  ModalFrequencyPage* frequency_;
  ModalShapePage* shape_;
  ModalReductionPage* reduction_;
  ModalCampbellPage* campbell_;
};

}  // namespace railflex::widgets
