#pragma once
// Step 6 of the modal import wizard (after the reduction, optional: Finish is offered on the reduction page
// too): the Campbell diagram of the reduced body (CampbellPanel). An imported mesh carries no section
// structure, so its modes have no nodal diameters: the rotating frame only, and the page says why.
#include <QWizardPage>

namespace railflex::widgets {

class CampbellPanel;
class ModalReductionPage;

class ModalCampbellPage : public QWizardPage {
  Q_OBJECT
 public:
  ModalCampbellPage(const ModalReductionPage& reduction, QWidget* parent = nullptr);
  void initializePage() override;
  CampbellPanel* panel() const { return panel_; }

 private:
  const ModalReductionPage& reduction_;
  CampbellPanel* panel_;
  const void* shown_body_ = nullptr;
};

}  // namespace railflex::widgets
