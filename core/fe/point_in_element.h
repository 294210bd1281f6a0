#pragma once
// The natural coordinates of a point of an element (the inverse of its isoparametric map), found by Newton
// iteration on x(xi) = sum_a N_a(xi) x_a, and the shape functions there: how a force at an arbitrary point
// of a solid element becomes consistent nodal forces f_a = N_a(xi) F (DESIGN.md section 6, the paper's
// second nodal force algorithm).
#include <Eigen/Core>

#include "core/fe/element.h"

namespace railflex::fe {

struct PointInElement {
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();  // natural coordinates, clamped to the element
  ShapeValues N;                                 // shape functions at xi (sum 1)
  double outside = 0;  // distance of the point from the element along the clamp [natural units, 0 inside]
  int iterations = 0;
  bool converged = false;
};

// The point of element (type, X) nearest x in natural coordinates: Newton from the element centre, then
// clamped to the element (hex8: [-1, 1]^3; wedge6: r, s >= 0, r + s <= 1, t in [-1, 1]). A point on a
// faceted curved surface lies a little outside its flat element face; the clamp puts the force on the
// face. Converges in 2-4 iterations for undistorted elements; `converged` false after 20.
PointInElement locatePointInElement(ElementType type, const ElementCoords& X, const Eigen::Vector3d& x);

}  // namespace railflex::fe
