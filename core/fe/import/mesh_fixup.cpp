#include "core/fe/import/mesh_fixup.h"

#include <utility>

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

}  // namespace railflex::fe::io
