#include "core/wheelrail/euler_remap.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"

namespace railflex::wheelrail {

EulerRemap::EulerRemap(std::vector<EulerWheelset> wheelsets) : wheelsets_(std::move(wheelsets)) {
  for (auto& w : wheelsets_) {
    if (!(w.d_alpha > 0) || w.X_p.rows() != w.X_p.cols())
      throw SystemError("Euler remap: a wheelset needs a positive angular step and a square shift matrix");
    if (w.carry == EulerCarry::Rotation && !w.rotation) w.rotation = std::make_shared<const ModalRotation>(w.X_p);
  }
}

EulerRemapWorkspace EulerRemap::makeWorkspace() const {
  EulerRemapWorkspace ws;
  ws.turns.resize(wheelsets_.size());
  Eigen::Index nm = 0;
  for (const auto& w : wheelsets_) nm = std::max(nm, w.X_p.rows());
  ws.w.setZero(nm);
  ws.shifted.setZero(nm);
  return ws;
}

EulerTurn EulerRemap::split(double delta, double d_alpha) {
  EulerTurn turn;
  turn.delta = delta;
  const double sections = std::abs(delta) / d_alpha;
  const double whole = std::floor(sections);
  turn.sections = static_cast<int>(delta < 0 ? -whole : whole);
  turn.eps = sections - whole;
  return turn;
}

void EulerRemap::plan(const Eigen::Ref<const Eigen::VectorXd>& x, double h, EulerRemapWorkspace& ws) const {
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    const double delta = x[w.pitch] - w.reference_pitch + x[w.pitch_rate] * h;
    if (w.carry == EulerCarry::Interpolation) {
      ws.turns[i] = split(delta, w.d_alpha);
      continue;
    }
    if (w.carry == EulerCarry::Rotation) {
      ws.turns[i] = EulerTurn{delta, 0, 0.0};
      continue;
    }
    // Whole sections only, once the step would take the pitch a section past the reference or behind it.
    EulerTurn& turn = ws.turns[i];
    turn.sections = static_cast<int>(std::floor(delta / w.d_alpha));
    turn.eps = 0;
    turn.delta = turn.sections * w.d_alpha;
  }
}

void EulerRemap::turnField(const EulerWheelset& wheelset, const EulerTurn& turn, Eigen::Ref<Eigen::VectorXd> w,
                           Eigen::VectorXd& scratch) {
  if (wheelset.carry == EulerCarry::Rotation) {
    wheelset.rotation->turn(turn.delta / wheelset.d_alpha, w, scratch);
    return;
  }
  const Eigen::MatrixXd& X_p = wheelset.X_p;
  const auto nm = X_p.rows();
  auto s = scratch.head(nm);
  const bool forward = turn.delta >= 0;
  for (int k = 0; k < std::abs(turn.sections); ++k) {
    if (forward)
      s.noalias() = X_p * w;
    else
      s.noalias() = X_p.transpose() * w;
    w = s;
  }
  if (turn.eps == 0) return;
  if (forward)
    s.noalias() = X_p * w;
  else
    s.noalias() = X_p.transpose() * w;
  w = (1 - turn.eps) * w + turn.eps * s;
}

void EulerRemap::apply(Eigen::Ref<Eigen::VectorXd> v, bool rate, EulerRemapWorkspace& ws) const {
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    const EulerTurn& turn = ws.turns[i];
    if (turn.delta == 0) continue;
    // A state holds w and wdot, a rate vector wdot and wddot: the field's map is linear, so it turns both.
    const auto nm = w.X_p.rows();
    turnField(w, turn, v.segment(w.modal, nm), ws.shifted);
    turnField(w, turn, v.segment(w.modal_rate, nm), ws.shifted);
    if (rate) continue;  // the offsets of the angles have no rate
    v[w.pitch] -= turn.delta;
    for (int b : w.bearings) v[b] += turn.delta;
    v[w.turn] += turn.delta;
  }
}

}  // namespace railflex::wheelrail
