#include "core/engine/campbell_study.h"

#include <chrono>

#include "core/engine/modal_body.h"

namespace railflex::engine {

CampbellStudy::CampbellStudy(const fe::ModalBody& modal, int modes)
    : model_(std::make_shared<const mbs::ElasticBodyModel>(elasticBodyData(modal, modes))) {
  const auto t0 = std::chrono::steady_clock::now();
  harmonics_ = mbs::modalHarmonics(model_->data(), circumferentialSections(modal.mesh));
  harmonics_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

mbs::CampbellDiagram CampbellStudy::diagram(const std::vector<double>& speeds, mbs::CampbellFrame frame) const {
  mbs::CampbellOptions options;
  options.speeds = speeds;
  options.frame = frame;
  return mbs::campbellDiagram(*model_, &harmonics_, options);
}

}  // namespace railflex::engine
