#include "core/engine/modal_body.h"

#include <algorithm>
#include <numbers>

namespace railflex::engine {

mbs::ElasticBodyData elasticBodyData(const fe::ModalBody& modal, int modes, double damping_ratio) {
  const int available = static_cast<int>(modal.H.cols());
  modes = modes < 0 ? available : std::min(modes, available);
  mbs::ElasticBodyData data;
  data.rho_body = modal.mesh.nodes;
  data.node_mass = modal.lumped_mass;
  data.H = modal.H.leftCols(modes);
  data.omega = 2 * std::numbers::pi * modal.frequencies_hz.head(modes);
  data.damping_ratio = damping_ratio >= 0 ? Eigen::VectorXd::Constant(modes, damping_ratio)
                                          : Eigen::VectorXd(modal.damping_ratio.head(modes));
  return data;
}

mbs::CircumferentialSections circumferentialSections(const fe::Mesh& mesh) {
  mbs::CircumferentialSections s;
  const auto& r = mesh.revolved;
  if (r.section_count <= 0 || static_cast<int>(r.section.size()) != mesh.nodeCount() ||
      static_cast<int>(r.plane_node.size()) != mesh.nodeCount())
    return s;
  s.count = r.section_count;
  s.section = r.section;
  s.ring = r.plane_node;
  for (size_t k = 0; k < s.ring.size(); ++k)
    if (s.section[k] < 0) s.ring[k] = -1;
  return s;
}

}  // namespace railflex::engine
