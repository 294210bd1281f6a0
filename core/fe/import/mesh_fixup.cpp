#include "core/fe/import/mesh_fixup.h"

#include <iterator>
#include <utility>
#include <vector>

#include "core/fe/element.h"

namespace railflex::fe::io {

Element tetraAsWedge(int a, int b, int c, int d) {
  Element e;
  e.type = ElementType::Wedge6;
  e.nodes = {a, b, c, d, d, d, -1, -1};
  return e;
}

int orientElements(Mesh& mesh) {
  int flipped = 0;
  for (auto& e : mesh.elements) {
    if (minJacobian(e.type, elementCoords(mesh, e)) >= 0) continue;
    auto& n = e.nodes;
    if (e.type == ElementType::Hex8) {
      std::swap(n[1], n[3]);
      std::swap(n[5], n[7]);
    } else {
      std::swap(n[1], n[2]);
      std::swap(n[4], n[5]);
    }
    ++flipped;
  }
  return flipped;
}

std::vector<int> dropUnusedNodes(Mesh& mesh) {
  std::vector<int> renumbered(mesh.nodeCount(), -1), kept;
  for (const auto& e : mesh.elements)
    for (int i = 0; i < nodeCount(e.type); ++i) renumbered[e.nodes[i]] = 0;
  for (int k = 0; k < mesh.nodeCount(); ++k)
    if (renumbered[k] == 0) {
      renumbered[k] = static_cast<int>(kept.size());
      kept.push_back(k);
    }
  if (static_cast<int>(kept.size()) == mesh.nodeCount()) return kept;
  if (mesh.node_ids.empty())
    for (int k = 0; k < mesh.nodeCount(); ++k) mesh.node_ids.push_back(k + 1);
  for (size_t i = 0; i < kept.size(); ++i) {  // kept[i] >= i: moving down never overwrites a kept node
    mesh.nodes[i] = mesh.nodes[kept[i]];
    mesh.node_ids[i] = mesh.node_ids[kept[i]];
  }
  mesh.nodes.resize(kept.size());
  mesh.node_ids.resize(kept.size());
  for (auto& e : mesh.elements)
    for (int i = 0; i < nodeCount(e.type); ++i) e.nodes[i] = renumbered[e.nodes[i]];
  for (auto it = mesh.node_sets.begin(); it != mesh.node_sets.end();) {
    std::vector<int> out;
    for (int k : it->second)
      if (renumbered[k] >= 0) out.push_back(renumbered[k]);  // stays sorted: the renumbering keeps the order
    it->second = std::move(out);
    // A set of left-out nodes only (a deck's SPC1 on its shell grids) is gone with them.
    it = it->second.empty() ? mesh.node_sets.erase(it) : std::next(it);
  }
  return kept;
}

}  // namespace railflex::fe::io
