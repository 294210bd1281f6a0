#pragma once
// Small free elastic bodies of revolution for the Campbell tests: a half cross-section revolved about the
// y axis (fe::revolve), hex8 with incompatible modes, lumped masses (as the multibody engine lumps them),
// the free modes from the plain eigen-solution without the six rigid-body modes (mass-normalized with the
// lumped mass, so H^T M H = I as ElasticBodyModel expects).
#include <numbers>

#include "core/engine/modal_body.h"
#include "core/fe/assembly.h"
#include "core/fe/eigen_solver.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"
#include "core/mbs/elastic_body.h"
#include "core/mbs/modal_harmonics.h"

namespace railflex::testing {

struct RevolvedBody {
  fe::Mesh mesh;
  mbs::ElasticBodyData data;
  mbs::CircumferentialSections sections;
};

inline RevolvedBody freeRevolvedBody(const fe::PlaneMesh& plane, double d_alpha_deg, int elastic_modes,
                                     const fe::IsotropicMaterial& material = {2.1e11, 0.3, 7850}) {
  RevolvedBody b;
  b.mesh = fe::revolve(plane, fe::RevolveOptions{d_alpha_deg * std::numbers::pi / 180});
  const auto sys = fe::assemble(b.mesh, material, {fe::HexFormulation::Incompatible, fe::MassType::Lumped});
  fe::EigenOptions o;
  o.modes = elastic_modes + 6;
  const auto eig = fe::solveEigen(sys.K, sys.M, o);
  const int rigid = eig.rigid_modes;
  const int n = static_cast<int>(eig.modes.cols()) - rigid;
  b.data.rho_body = b.mesh.nodes;
  b.data.node_mass.resize(b.mesh.nodeCount());
  for (int k = 0; k < b.mesh.nodeCount(); ++k) b.data.node_mass[k] = sys.M.coeff(3 * k, 3 * k);
  b.data.H = eig.modes.rightCols(n);
  b.data.omega = 2 * std::numbers::pi * eig.frequencies_hz.tail(n);
  b.data.damping_ratio = Eigen::VectorXd::Zero(n);
  b.sections = engine::circumferentialSections(b.mesh);
  return b;
}

// A thin ring: mean radius R, radial thickness h, axial width b.
inline RevolvedBody thinRing(double R, double h, double b, double d_alpha_deg, int modes) {
  return freeRevolvedBody(fe::rectanglePlaneMesh(-b / 2, b / 2, R - h / 2, R + h / 2, 2, 2), d_alpha_deg, modes);
}

// A thin annular plate: inner and outer radius, thickness t.
inline RevolvedBody annularPlate(double r_in, double r_out, double t, int radial_cells, double d_alpha_deg, int modes) {
  return freeRevolvedBody(fe::rectanglePlaneMesh(-t / 2, t / 2, r_in, r_out, 2, radial_cells), d_alpha_deg, modes);
}

}  // namespace railflex::testing
