#pragma once
// The Euler (non-rotating mesh) approach of an elastic wheelset (DESIGN.md section 6, the methods paper).
// The wheelset rolls as in the Lagrange approach during a step (the floating frame turns with the wheel, so
// the gyroscopic and centrifugal terms are those of elastic_body.h), but before each step the frame is
// turned back about the axle by the rotation the step is about to make, delta, and the elastic field is
// carried over to the turned mesh: node k takes the displacement the material has at its new place,
// interpolated between k and its predecessor p(k) (the node that takes k's place after a turn of d_alpha),
//   u'_k = (1 - eps) u_k + eps dA u_p(k),   eps = delta / d_alpha,   dA = rotation by d_alpha about y,
// in modal coordinates (M-norm least squares, H^T M H = I)
//   w' = (1 - eps) w + eps X_p w,   X_p = H^T M H_p = sum_k m_k H_k^T dA H_p(k),
// and the same for the modal rates. A turn of more than d_alpha takes whole sections first (X_p per
// section); a turn backwards interpolates towards the successor with X_p^T (the shift by one section is
// M-orthogonal, so its inverse is its transpose). So the mesh stands still: the contact stays on the same
// few sections at the bottom, and the material flows through them.
//
// Coordinates: the pitch takes -delta; the joints on the wheelset (the axle boxes' bearings: revolute about
// the axle, on the axle) take +delta, so their bodies stay where they are; the wheelset's turn state takes
// +delta, so the wheel's rotation angle is pitch + turn. The map is affine on states and linear on rates, and
// the integrator applies it to its whole history (solver::Integrator::remapHistory): the history stays a
// trajectory of the same equations in the new coordinates. Accuracy: the interpolation is first order in the
// angle step; an n-nodal-diameter field loses the fraction eps (1 - eps) (1 - cos n d_alpha) of its amplitude
// per remap (docs/methods/elastic-body.md section 10 measures it). Carrying over by whole sections only
// (EulerCarry::WholeSections) is an exact relabelling: the Lagrange model in other coordinates. The exact turn
// of the modal field (EulerCarry::Rotation, modal_rotation.h) carries over before every step without damping.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/wheelrail/modal_rotation.h"

namespace railflex::wheelrail {

// How the field is carried over: the paper's interpolation before every step, the exact turn of the modal
// field before every step (modal_rotation.h), or whole sections only when the wheel has turned one.
enum class EulerCarry { Interpolation, Rotation, WholeSections };

// Where one Euler wheelset's coordinates are in the state vector, and its shift matrix.
struct EulerWheelset {
  int pitch = 0, pitch_rate = 0;  // index of the pitch coordinate and of its rate
  int modal = 0, modal_rate = 0;  // first index of w and of wdot
  std::vector<int> bearings;      // index of each joint coordinate about the axle of a joint on the wheelset
  int turn = 0;                   // index of the turn state
  double d_alpha = 0;             // angular step of the revolved mesh [rad]
  double reference_pitch = 0;     // the mesh angle the frame is held at [rad]
  EulerCarry carry = EulerCarry::Interpolation;
  Eigen::MatrixXd X_p;                            // nm x nm
  std::shared_ptr<const ModalRotation> rotation;  // EulerCarry::Rotation (made by EulerRemap)
};

// The turns planned for one step, per wheelset, as whole sections and the fraction of the next [rad].
struct EulerTurn {
  double delta = 0;  // [rad]
  int sections = 0;  // whole sections of the turn, signed
  double eps = 0;    // fraction of the next section in [0, 1), in the direction of the turn
};

// Scratch of the remap (allocated once per run).
struct EulerRemapWorkspace {
  std::vector<EulerTurn> turns;  // per wheelset
  Eigen::VectorXd w, shifted;    // modal vectors
};

class EulerRemap {
 public:
  EulerRemap() = default;
  explicit EulerRemap(std::vector<EulerWheelset> wheelsets);

  bool empty() const { return wheelsets_.empty(); }
  const std::vector<EulerWheelset>& wheelsets() const { return wheelsets_; }
  EulerRemapWorkspace makeWorkspace() const;

  // Plans the turn of each wheelset for the next step of length h from state x: the turn that brings the
  // pitch back to the reference at the step's end, delta = pitch - reference + pitch_rate h.
  void plan(const Eigen::Ref<const Eigen::VectorXd>& x, double h, EulerRemapWorkspace& ws) const;
  // Applies the planned turns to a state (rate = false) or a rate vector (rate = true), in place: the modal
  // parts of both halves (positions and rates) turn, and a state's angles take their offsets.
  void apply(Eigen::Ref<Eigen::VectorXd> v, bool rate, EulerRemapWorkspace& ws) const;
  // The modal part alone: w <- the field carried over by `turn` as wheelset `w` carries it (by X_p for the
  // interpolation and whole sections; w and scratch must not alias).
  static void turnField(const EulerWheelset& wheelset, const EulerTurn& turn, Eigen::Ref<Eigen::VectorXd> w,
                        Eigen::VectorXd& scratch);
  // A turn of delta [rad] on a mesh of step d_alpha as whole sections and a fraction.
  static EulerTurn split(double delta, double d_alpha);

 private:
  std::vector<EulerWheelset> wheelsets_;
};

}  // namespace railflex::wheelrail
