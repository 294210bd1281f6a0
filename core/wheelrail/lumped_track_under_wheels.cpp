#include "core/wheelrail/lumped_track_under_wheels.h"

#include <Eigen/LU>

namespace railflex::wheelrail {

namespace {
// Speed of the probing rail velocity used to find the (affine) dependence of the contact force on the
// massless rail's velocity [m/s]; the force is affine in it, so the size only matters at contact loss.
constexpr double kProbeSpeed = 1e-3;

double shapeValue(const std::array<int, 4>& dofs, const std::array<double, 4>& coefficients,
                  const Eigen::Ref<const Eigen::VectorXd>& q) {
  double v = 0;
  for (int i = 0; i < 4; ++i)
    if (dofs[i] >= 0) v += coefficients[i] * q[dofs[i]];
  return v;
}

void addShapeLoad(const std::array<int, 4>& dofs, const std::array<double, 4>& coefficients, double force,
                  Eigen::VectorXd& f) {
  for (int i = 0; i < 4; ++i)
    if (dofs[i] >= 0) f[dofs[i]] += coefficients[i] * force;
}

struct LumpedScratch final : TrackScratch {
  Eigen::VectorXd track_force;  // generalized force on the track DOFs
};
}  // namespace

LumpedTrackUnderWheels::LumpedTrackUnderWheels(std::shared_ptr<const track::TrackModel> model, bool inertial,
                                               int wheelsets, Eigen::VectorXd initial_q)
    : model_(std::move(model)), inertial_(inertial), dofs_(model_->dofs()), initial_q_(std::move(initial_q)) {
  C_ = Eigen::MatrixXd(model_->damping());
  K_ = Eigen::MatrixXd(model_->stiffness());
  if (inertial_) M_inv_ = Eigen::MatrixXd(model_->mass()).inverse();
  for (int i = 0; i < wheelsets; ++i) {
    shapes_.push_back(model_->shapeAt(i, track::kLeftRail, 0.0));
    shapes_.push_back(model_->shapeAt(i, track::kRightRail, 0.0));
  }
  if (initial_q_.size() != dofs_) initial_q_ = Eigen::VectorXd::Zero(dofs_);
}

void LumpedTrackUnderWheels::initialState(Eigen::Ref<Eigen::VectorXd> x_track) const {
  x_track.head(dofs_) = initial_q_;
}

std::unique_ptr<TrackScratch> LumpedTrackUnderWheels::makeScratch() const {
  auto s = std::make_unique<LumpedScratch>();
  s->track_force = Eigen::VectorXd::Zero(dofs_);
  return s;
}

void LumpedTrackUnderWheels::railsUnderWheels(double, const Eigen::Ref<const Eigen::VectorXd>& x_track,
                                              Eigen::Ref<Eigen::VectorXd> xdot_track, std::span<const WheelsetFrame>,
                                              const RailForceProbe& probe, const TrackRunState*, TrackScratch*,
                                              std::span<RailPointState> rails) const {
  const auto q = x_track.head(dofs_);
  const auto v_track = x_track.segment(inertial_ ? dofs_ : 0, inertial_ ? dofs_ : 0);
  for (size_t c = 0; c < rails.size(); ++c) {
    auto& rail = rails[c];
    rail = RailPointState{};
    const auto& shape = shapes_[c];
    rail.y = shapeValue(shape.lateral_dofs, shape.lateral, q);
    rail.z = shapeValue(shape.vertical_dofs, shape.vertical, q);
    if (inertial_) {
      rail.vy = shapeValue(shape.lateral_dofs, shape.lateral, v_track);
      rail.vz = shapeValue(shape.vertical_dofs, shape.vertical, v_track);
      continue;
    }
    // Massless rail: c v + k u = F(v) per wheel and direction, with the contact force F affine in the
    // rail velocity v (normal damping, linear creep): F = F0 + J v, so (c - J) v = F0 - k u.
    const int dy = shape.lateral_dofs[0], dz = shape.vertical_dofs[0];
    auto railForce = [&](double vy, double vz) {
      RailPointState trial = rail;
      trial.vy = vy, trial.vz = vz;
      return probe.forceOnRail(static_cast<int>(c), trial);
    };
    const Eigen::Vector2d F0 = railForce(0, 0);
    Eigen::Matrix2d S;
    S.col(0) = -(railForce(kProbeSpeed, 0) - F0) / kProbeSpeed;
    S.col(1) = -(railForce(0, kProbeSpeed) - F0) / kProbeSpeed;
    S(0, 0) += C_(dy, dy);
    S(1, 1) += C_(dz, dz);
    const Eigen::Vector2d v = S.partialPivLu().solve(F0 - Eigen::Vector2d(K_(dy, dy) * rail.y, K_(dz, dz) * rail.z));
    rail.vy = v.x(), rail.vz = v.y();
    xdot_track[dy] = rail.vy;
    xdot_track[dz] = rail.vz;
  }
}

void LumpedTrackUnderWheels::trackLoads(const Eigen::Ref<const Eigen::VectorXd>& x_track,
                                        Eigen::Ref<Eigen::VectorXd> xdot_track, std::span<const RailPointState> rails,
                                        TrackScratch* scratch) const {
  auto& f = static_cast<LumpedScratch*>(scratch)->track_force;
  f.setZero();
  for (size_t c = 0; c < rails.size(); ++c) {
    const auto& shape = shapes_[c];
    addShapeLoad(shape.lateral_dofs, shape.lateral, rails[c].force_local.y(), f);
    addShapeLoad(shape.vertical_dofs, shape.vertical, rails[c].force_local.z(), f);
  }
  if (!inertial_) return;
  const auto q = x_track.head(dofs_);
  const auto v = x_track.segment(dofs_, dofs_);
  f.noalias() -= C_ * v;
  f.noalias() -= K_ * q;
  xdot_track.head(dofs_) = v;
  xdot_track.segment(dofs_, dofs_).noalias() = M_inv_ * f;
}

}  // namespace railflex::wheelrail
