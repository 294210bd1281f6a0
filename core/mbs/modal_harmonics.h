#pragma once
// Nodal diameters of the modes of an elastic body revolved about its spin axis: a Fourier analysis of the
// mode shapes over the mesh's sections (docs/methods/campbell.md section 4). A revolved mesh (fe::revolve)
// repeats each node of the half cross-section (a "ring") at every section j, at the angle
// theta_j = j 2 pi / N about the spin axis. The displacement of a ring, in cylindrical components (axial,
// radial, circumferential), is a periodic sequence over j with the discrete Fourier series
//   u_j = sum_k c_k e^{i k theta_j},   c_k = 1/N sum_j u_j e^{-i k theta_j},   k = -N/2+1 .. N/2,
// and a mode with n nodal diameters has its content at k = +-n. By Parseval, sum_j m |u_j|^2 =
// m N sum_k |c_k|^2, so the mass-weighted "energy" of a shape splits exactly into orders n = |k|. The
// coefficients are linear in the modal coordinates w, so each order's energy is a quadratic form
// w^H X_n w, computed once from the modal matrix; classifying any (complex) shape then costs O(nm^2)
// at most, independent of the mesh size. Nodes on the axis belong to no ring and are left out.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mbs/elastic_body.h"

namespace railflex::mbs {

// The section structure of a revolved mesh, as plain indices (fe::RevolvedStructure in the FE layer).
struct CircumferentialSections {
  int count = 0;             // sections around the full turn (N)
  std::vector<int> section;  // per node: its section j, -1 for a node on the axis
  std::vector<int> ring;     // per node: its ring (the plane-mesh node it was revolved from), -1 on the axis
};

// One circumferential order n: the modes with content there and, over those modes, the Hermitian forms
// X[c] = sum_rings m N conj(C) C^T of the coefficients C of e^{+i n theta} of component c (0 axial,
// 1 radial, 2 circumferential). The content of e^{-i n theta} is conj(X[c]) (the modes are real).
struct HarmonicOrder {
  int n = 0;
  std::vector<int> modes;
  Eigen::MatrixXcd X[3];
  Eigen::MatrixXcd X_total;  // X[0] + X[1] + X[2]
};

struct ModalHarmonics {
  bool available = false;
  std::string note;  // why not, when not available
  int section_count = 0;
  int modes = 0;
  int rings = 0;
  double ring_mass_fraction = 0;  // of the body's mass in the rings (the rest is on the axis)
  std::vector<HarmonicOrder> orders;
};

// The forms of every order with content in the body's modes (a mode belongs to an order when at least
// 1e-8 of its ring energy is there). Not available (with the reason in `note`) unless the sections form
// complete rings (one node per section), equally spaced about data.spin_axis_body through the body origin.
ModalHarmonics modalHarmonics(const ElasticBodyData& data, const CircumferentialSections& sections);

// The circumferential content of one shape w (modal coordinates, possibly complex).
struct ShapeHarmonics {
  int nodal_diameters = -1;  // order n holding most of the energy; -1 without harmonics
  double purity = 0;         // fraction of the shape's ring energy in that order
  // Fraction of the order's energy in e^{-i n theta}: for the shape of the eigenvalue +i omega, the motion
  // Re(w e^{i omega t}) ~ cos(omega t - n theta) travels towards +theta, i.e. with the spin (forward).
  // 0.5 for n = 0 and the Nyquist order N/2 (no travelling direction).
  double forward = 0.5;
  double axial = 0, radial = 0, circumferential = 0;  // fractions of the order's energy per component
};

ShapeHarmonics shapeHarmonics(const ModalHarmonics& harmonics, const Eigen::Ref<const Eigen::VectorXcd>& w);

// The Hermitian form J (modes x modes) with w^H J w = sum_n n (forward energy - backward energy) of order n:
// the travelling waves diagonalize it within a set of shapes of one frequency.
Eigen::MatrixXcd helicityForm(const ModalHarmonics& harmonics);

// Mode family from the shape's order and components: n = 0 "axial", "radial" or "torsional" (the largest
// component); n = 1 "bending"; n >= 2 "axial" (out of the plane of the section) or "radial" (in-plane);
// "unknown" without harmonics.
std::string modeFamily(const ShapeHarmonics& shape);

}  // namespace railflex::mbs
