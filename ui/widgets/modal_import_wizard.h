#pragma once
// Tools > Import Modal Model...: a non-modal wizard that brings a mesh (and optionally matrices and mode
// shapes) from an FE tool into RailFlex: choose the files, see what was read, compare the tool's
// frequencies with RailFlex's own, look at the mode shapes, reduce by Craig-Bampton and save the
// reduced body as .rfmodal. The long steps run on worker threads (ModalBackgroundJob).
#include <QWizard>
#include <QWizardPage>

#include "ui/widgets/modal_session.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QTableWidget;

namespace railflex::widgets {

class ModalFrequencyPage;
class ModalShapePage;
class ModalReductionPage;

// Step 1: mesh / matrix / mode files, format, material and RailFlex's element; imports on Next.
class ModalFilesPage : public QWizardPage {
  Q_OBJECT
 public:
  ModalFilesPage(ModalSession& session, QWidget* parent = nullptr);
  void setInputs(const ModalImportInputs& inputs);
  ModalImportInputs inputs() const;
  // Imports the chosen files into the session; on failure shows the error in the page and returns false.
  bool importFiles();
  QString errorText() const;
  bool validatePage() override;

 private:
  QLineEdit* fileRow(QFormLayout* form, const QString& label, const QString& filter, bool save = false);

  ModalSession& session_;
  QLineEdit *mesh_, *stiffness_, *mass_, *dof_map_, *shapes_;
  QComboBox *format_, *element_, *mass_type_;
  QDoubleSpinBox *E_, *nu_, *rho_;
  QLabel* error_;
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
  enum PageId { FilesPage, StatisticsPage, FrequencyPage, ShapePage, ReductionPage };
  explicit ModalImportWizard(QWidget* parent = nullptr);
  ~ModalImportWizard() override;

  const ModalSession& session() const { return session_; }
  ModalFilesPage* filesPage() const { return files_; }
  ModalStatisticsPage* statisticsPage() const { return statistics_; }
  ModalFrequencyPage* frequencyPage() const { return frequency_; }
  ModalShapePage* shapePage() const { return shape_; }
  ModalReductionPage* reductionPage() const { return reduction_; }

 private:
  ModalSession session_;
  ModalFilesPage* files_;
  ModalStatisticsPage* statistics_;
  ModalFrequencyPage* frequency_;
  ModalShapePage* shape_;
  ModalReductionPage* reduction_;
};

}  // namespace railflex::widgets
