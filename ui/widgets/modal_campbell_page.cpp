#include "ui/widgets/modal_campbell_page.h"

#include <QVBoxLayout>

#include "ui/widgets/campbell_panel.h"
#include "ui/widgets/modal_reduction_page.h"

namespace railflex::widgets {

ModalCampbellPage::ModalCampbellPage(const ModalReductionPage& reduction, QWidget* parent)
    : QWizardPage(parent), reduction_(reduction), panel_(new CampbellPanel(this)) {
  setTitle(tr("Campbell diagram"));
  setSubTitle(tr("Eigenfrequencies of the reduced body spinning about its y axis (the axle), against the speed."));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(panel_);
}

void ModalCampbellPage::initializePage() {
  const auto body = reduction_.body();
  if (body.get() == shown_body_) return;
  shown_body_ = body.get();
  panel_->setBody(body, tr("the reduced body"));
  if (body) panel_->compute();
}

}  // namespace railflex::widgets
