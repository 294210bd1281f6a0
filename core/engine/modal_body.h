#pragma once
// A reduced elastic body (.rfmodal, fe::ModalBody) as the multibody engine's floating-frame elastic body:
// the one conversion the scenario builder and the Campbell diagram share, so both see the same terms.
#include "core/fe/rfmodal.h"
#include "core/mbs/elastic_body.h"
#include "core/mbs/modal_harmonics.h"

namespace railflex::engine {

// The body on the lowest `modes` modes of the file (< 0: all), with the file's modal damping or, when
// `damping_ratio` >= 0, that one for every mode. Node positions and masses as in the file (body frame:
// the axle along y through the origin for RailFlex's wheelsets).
mbs::ElasticBodyData elasticBodyData(const fe::ModalBody& modal, int modes = -1, double damping_ratio = -1);

// The section structure of a revolved mesh as plain indices (empty when the mesh was not revolved).
mbs::CircumferentialSections circumferentialSections(const fe::Mesh& mesh);

}  // namespace railflex::engine
