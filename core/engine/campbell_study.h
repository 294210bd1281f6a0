#pragma once
// The Campbell diagram of a reduced elastic body (.rfmodal): the engine's elastic body made from the file
// exactly as a scenario makes it (modal_body.h), the nodal-diameter analysis of its modes over the
// revolved mesh's sections done once, and mbs::campbellDiagram at any speeds and frame
// (docs/methods/campbell.md). Used by `railflex campbell` and the GUI's Campbell page.
#include <memory>
#include <vector>

#include "core/fe/rfmodal.h"
#include "core/mbs/campbell.h"

namespace railflex::engine {

class CampbellStudy {
 public:
  // The lowest `modes` modes of the file (< 0: all), as elastic.max_modes. Throws InputError when the
  // modal data do not make an elastic body.
  explicit CampbellStudy(const fe::ModalBody& modal, int modes = -1);

  // Throws InputError for bad speeds, or the fixed frame when the nodal diameters are not known.
  mbs::CampbellDiagram diagram(const std::vector<double>& speeds, mbs::CampbellFrame frame) const;

  int modes() const { return model_->modes(); }
  const mbs::ModalHarmonics& harmonics() const { return harmonics_; }
  const mbs::ElasticBodyModel& model() const { return *model_; }
  double harmonicsSeconds() const { return harmonics_seconds_; }  // time of the nodal-diameter analysis

 private:
  std::shared_ptr<const mbs::ElasticBodyModel> model_;
  mbs::ModalHarmonics harmonics_;
  double harmonics_seconds_ = 0;
};

}  // namespace railflex::engine
