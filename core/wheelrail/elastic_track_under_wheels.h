#pragma once
// The elastic track under the wheels (track::ElasticTrack stepped by ElasticTrackRun, docs/track.md 9.5):
// its FE state is the run state, advanced by the periodic update at the fixed step h in lockstep with the
// vehicle integrator (Park's method at the same step). At every evaluation inside a step, the rail under
// the contacts is u = N q* + G F and the forces F solve F = Phi(u(F), u'(F)) by Newton through the rail
// flexibility G (solveElasticContacts); between steps (or without a run state) the rails are as the track
// state (or the static deflection) has them.
#include <memory>

#include "core/track/elastic_track.h"
#include "core/wheelrail/elastic_track_run.h"
#include "core/wheelrail/track_under_wheels.h"

namespace railflex::wheelrail {

class ElasticTrackUnderWheels final : public TrackUnderWheels {
 public:
  // `q_static`: the track DOFs at t = 0 (the static deflection under the wheelsets).
  ElasticTrackUnderWheels(std::shared_ptr<const track::ElasticTrack> track, const ElasticTrackSettings& settings,
                          int wheelsets, Eigen::VectorXd q_static);

  const char* name() const override { return "elastic"; }
  std::unique_ptr<TrackScratch> makeScratch() const override;
  void railsUnderWheels(double t, const Eigen::Ref<const Eigen::VectorXd>& x_track,
                        Eigen::Ref<Eigen::VectorXd> xdot_track, std::span<const WheelsetFrame> frames,
                        const RailForceProbe& probe, const TrackRunState* run, TrackScratch* scratch,
                        std::span<RailPointState> rails) const override;

  double updatePeriod() const override { return settings_.step; }
  std::unique_ptr<TrackRunState> makeRunState() const override;
  std::unique_ptr<TrackRunState> makeRunStateAtRest(std::span<const WheelsetFrame> frames,
                                                    std::span<const RailPointState> rails) const override;
  void closeStep(std::span<const RailPointState> rails, TrackRunState& run) const override;
  void openStep(double t, std::span<const WheelsetFrame> frames, TrackRunState& run) const override;

 private:
  std::shared_ptr<const track::ElasticTrack> track_;
  ElasticTrackSettings settings_;
  int wheelsets_;
  Eigen::VectorXd q_static_;
};

}  // namespace railflex::wheelrail
