#pragma once
// The track of a run as the engine builds it from the scenario: the route (geometry, gauge), the dynamic
// model under the wheels and its data, and the factory of the matching track-under-wheels model.
#include <memory>

#include <Eigen/Core>

#include "core/track/elastic_track.h"
#include "core/track/track_frame.h"
#include "core/track/track_model.h"
#include "core/wheelrail/elastic_track_run.h"
#include "core/wheelrail/track_under_wheels.h"

namespace railflex::wheelrail {

enum class TrackDynamics { Rigid, Massless, Inertial, Elastic };

struct TrackSetup {
  track::Route route;
  TrackDynamics dynamics = TrackDynamics::Rigid;
  std::shared_ptr<const track::TrackModel> model;      // massless / inertial / elastic
  Eigen::VectorXd initial_q;                           // initial rail displacements (model DOFs)
  std::shared_ptr<const track::ElasticTrack> elastic;  // elastic (model is the same object)
  ElasticTrackSettings elastic_settings;
};

// The track-under-wheels model of `setup` for `wheelsets` wheelsets. Throws InputError (field named) when
// the setup lacks the model its dynamics need.
std::shared_ptr<const TrackUnderWheels> makeTrackUnderWheels(const TrackSetup& setup, int wheelsets);

// Rails fixed at their place on the route.
class RigidTrackUnderWheels final : public TrackUnderWheels {
 public:
  const char* name() const override { return "rigid"; }
  void railsUnderWheels(double t, const Eigen::Ref<const Eigen::VectorXd>& x_track,
                        Eigen::Ref<Eigen::VectorXd> xdot_track, std::span<const WheelsetFrame> frames,
                        const RailForceProbe& probe, const TrackRunState* run, TrackScratch* scratch,
                        std::span<RailPointState> rails) const override;
};

}  // namespace railflex::wheelrail
