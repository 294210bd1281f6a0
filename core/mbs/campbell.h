#pragma once
// Campbell diagram of a free elastic body spinning at constant rate Omega about its spin axis
// (ElasticBodyData::spin_axis_body, the axle of a wheelset): the eigenfrequencies of its modal
// coordinates at each speed, with the frame's rigid motion prescribed (a uniform spin, not a DOF).
// The equations are the floating-frame body's own (elastic_body.h) for that motion: with q_r'' = 0 and
// omega = Omega a the modal rows of M qddot = Q reduce to
//   M_ff w'' + Omega G1 w' + (K + Omega^2 (K_geo - K_c)) w = Omega^2 f_c
// with, from the invariants, G1 = -2 sum_c a_c D_c (gyroscopic, skew), K_c = sum_ab (delta_ab - a_a a_b) S_ab
// (spin softening), K_geo the modal geometric stiffness per unit spin^2 when the data carry it, and f_c the
// static centrifugal load (it shifts the equilibrium, not the frequencies). Modal damping is left out: the
// diagram is the undamped gyroscopic system's. Frequencies in the body (rotating) frame, or in the
// non-rotating frame |f_r - k Omega / 2 pi| from each shape's circumferential order k (modal_harmonics.h),
// which needs an axisymmetric (revolved) body. Curves are followed from speed to speed by the MAC of the
// shapes. Derivations, conventions and references: docs/methods/campbell.md.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mbs/elastic_body.h"
#include "core/mbs/modal_harmonics.h"

namespace railflex::mbs {

enum class CampbellFrame { Rotating, Fixed };
// Forward: the wave travels with the spin (the sense of +Omega about the spin axis); Standing: n = 0, or a
// shape that is no single travelling wave.
enum class WaveDirection { Standing, Forward, Backward };

const char* toString(CampbellFrame frame);
const char* toString(WaveDirection wave);

// The matrices of the rotating-frame problem, from the invariants.
struct CampbellMatrices {
  Eigen::MatrixXd M;   // M_ff
  Eigen::MatrixXd G1;  // gyroscopic matrix per unit spin rate (G = Omega G1) [kg s / s]
  Eigen::MatrixXd K0;  // modal stiffness diag(omega_i^2 mu_i)
  Eigen::MatrixXd Kc;  // spin softening per unit spin^2
  Eigen::MatrixXd Kg;  // geometric stiffening per unit spin^2 (zero without K_geometric_spin)
  Eigen::MatrixXd stiffness(double spin) const { return K0 + spin * spin * (Kg - Kc); }
};

CampbellMatrices campbellMatrices(const ElasticBodyModel& model);

struct CampbellOptions {
  std::vector<double> speeds;  // spin rates [rad/s], finite and >= 0, any order
  CampbellFrame frame = CampbellFrame::Rotating;
};

struct CampbellCurve {
  int nodal_diameters = -1;  // -1: not known (no harmonics)
  std::string family = "unknown";
  WaveDirection wave = WaveDirection::Standing;
  std::vector<double> frequencies_hz;   // per speed, in the order of CampbellOptions::speeds [Hz]
  std::vector<double> rotating_hz;      // the rotating-frame frequency of the same shape [Hz]
  std::vector<double> growth_rate;      // real part of the eigenvalue [1/s]: 0 when stable
  std::vector<int> nodal_diameters_at;  // the shape's order at each speed
  double purity = 0;                    // lowest fraction of the shape's ring energy in its order along the curve
  double forward = 0.5;    // fraction of the order's energy travelling with the spin (mean weighted by the speed)
  double min_mac = 1;      // lowest MAC between the shapes of neighbouring speeds (in ascending speed)
  int rotating_curve = 0;  // the rotating-frame track it comes from (shared by the two curves of a standing wave)
  bool from_standing_wave = false;  // fixed frame: one of the two curves of a rotating-frame standing wave
};

struct CampbellDiagram {
  std::vector<double> speeds;  // [rad/s]
  CampbellFrame frame = CampbellFrame::Rotating;
  bool labelled = false;              // nodal diameters known
  std::string label_note;             // why not, when not
  std::vector<CampbellCurve> curves;  // ascending by frequency at the lowest speed
  std::vector<std::string> warnings;
};

// Throws InputError for bad speeds (empty, negative, not finite), a body without modes, or the fixed
// frame without harmonics (`harmonics` null or not available).
CampbellDiagram campbellDiagram(const ElasticBodyModel& model, const ModalHarmonics* harmonics,
                                const CampbellOptions& options);

}  // namespace railflex::mbs
