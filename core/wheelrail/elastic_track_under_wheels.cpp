#include "core/wheelrail/elastic_track_under_wheels.h"

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/track/static_deflection.h"

namespace railflex::wheelrail {

ElasticTrackUnderWheels::ElasticTrackUnderWheels(std::shared_ptr<const track::ElasticTrack> track,
                                                 const ElasticTrackSettings& settings, int wheelsets,
                                                 Eigen::VectorXd q_static)
    : track_(std::move(track)), settings_(settings), wheelsets_(wheelsets), q_static_(std::move(q_static)) {}

std::unique_ptr<TrackScratch> ElasticTrackUnderWheels::makeScratch() const {
  return std::make_unique<ElasticContactScratch>();
}

std::unique_ptr<TrackRunState> ElasticTrackUnderWheels::makeRunState() const {
  return std::make_unique<ElasticTrackRun>(track_, settings_, 2 * wheelsets_, q_static_);
}

std::unique_ptr<TrackRunState> ElasticTrackUnderWheels::makeRunStateAtRest(
    std::span<const WheelsetFrame> frames, std::span<const RailPointState> rails) const {
  // Lateral and vertical forces at the rail's neutral axis, as the run's contact coupling applies them.
  std::vector<track::RailPointLoad> loads;
  for (size_t c = 0; c < rails.size(); ++c)
    loads.push_back({static_cast<int>(c % 2), frames[c / 2].frame.s - settings_.section_origin,
                     rails[c].force_local.y(), rails[c].force_local.z()});
  const auto statics = track::staticDeflection(*track_, loads);
  if (!statics.converged)
    throw NumericalError(0.0, "elastic track",
                         "the static deflection under the wheels' equilibrium loads does not converge with this pad "
                         "table (its slopes differ too much from the slope at the preload)");
  return std::make_unique<ElasticTrackRun>(track_, settings_, 2 * wheelsets_, statics.q);
}

void ElasticTrackUnderWheels::railsUnderWheels(double t, const Eigen::Ref<const Eigen::VectorXd>&,
                                               Eigen::Ref<Eigen::VectorXd>, std::span<const WheelsetFrame> frames,
                                               const RailForceProbe& probe, const TrackRunState* run_state,
                                               TrackScratch* scratch, std::span<RailPointState> rails) const {
  auto& s = *static_cast<ElasticContactScratch*>(scratch);
  const auto* run = static_cast<const ElasticTrackRun*>(run_state);
  // Force of wheel c on its rail for the rail motion (u, v) under it, track axes (y, z).
  auto railForce = [&](int c, const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& slope) {
    RailPointState rail;
    rail.y = u.x(), rail.z = u.y(), rail.vy = v.x(), rail.vz = v.y();
    rail.dy_ds = slope.x(), rail.dz_ds = slope.y();
    return probe.forceOnRail(c, rail);
  };
  const bool coupled = run && run->stepOpen();
  if (coupled && !solveElasticContacts(*run, t, s, railForce)) {
    s.warm = false;  // the next solve (an integrator retrying with a smaller step) starts from the step's forces
    throw NumericalError(t, "elastic track",
                         fmt::format("the wheel-rail forces on the elastic track do not converge in {} Newton "
                                     "iterations (use a smaller time_step)",
                                     s.iterations));
  }
  for (size_t c = 0; c < rails.size(); ++c) {
    auto& rail = rails[c];
    rail = RailPointState{};
    if (coupled) {
      rail.y = s.u[2 * c], rail.z = s.u[2 * c + 1];
      rail.vy = s.v[2 * c], rail.vz = s.v[2 * c + 1];
      rail.dy_ds = s.slope[2 * c], rail.dz_ds = s.slope[2 * c + 1];
      continue;
    }
    // Between steps or without a run: the rails as the track state (or the static deflection) has them.
    const int r = static_cast<int>(c % 2);
    const double s_route = frames[c / 2].frame.s;
    Eigen::Matrix<double, 6, 1> m = Eigen::Matrix<double, 6, 1>::Zero();
    if (run) {
      m = run->railAt(r, s_route);
    } else {
      const double x = s_route - settings_.section_origin;
      if (x >= 0 && x <= track_->length()) {
        const auto motion =
            track::railMotion(track_->shapeAt(r, x), q_static_, Eigen::VectorXd::Zero(q_static_.size()));
        const Eigen::Vector2d slope = shapeTimes(slopeShape(*track_, r, x), q_static_);
        m << motion.y, motion.z, 0, 0, slope.x(), slope.y();
      }
    }
    rail.y = m[0], rail.z = m[1], rail.vy = m[2], rail.vz = m[3], rail.dy_ds = m[4], rail.dz_ds = m[5];
  }
}

void ElasticTrackUnderWheels::closeStep(std::span<const RailPointState> rails, TrackRunState& run_state) const {
  auto& run = static_cast<ElasticTrackRun&>(run_state);
  auto& F = run.updateScratch().forces;
  F.resize(static_cast<Eigen::Index>(2 * rails.size()));
  for (size_t c = 0; c < rails.size(); ++c) {
    F[static_cast<Eigen::Index>(2 * c)] = rails[c].force_local.y();
    F[static_cast<Eigen::Index>(2 * c + 1)] = rails[c].force_local.z();
  }
  if (run.stepOpen())
    run.finishStep(F);
  else
    run.setInitialForces(F);
}

void ElasticTrackUnderWheels::openStep(double t, std::span<const WheelsetFrame> frames,
                                       TrackRunState& run_state) const {
  auto& run = static_cast<ElasticTrackRun&>(run_state);
  auto& s_contact = run.updateScratch().s_contact;
  s_contact.resize(2 * frames.size());
  for (size_t i = 0; i < frames.size(); ++i)
    s_contact[2 * i] = s_contact[2 * i + 1] = frames[i].frame.s + run.step() * frames[i].s_rate;
  run.beginStep(t, s_contact);
}

}  // namespace railflex::wheelrail
