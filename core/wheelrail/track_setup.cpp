#include "core/wheelrail/track_setup.h"

#include "core/base/error.h"
#include "core/wheelrail/elastic_track_under_wheels.h"
#include "core/wheelrail/lumped_track_under_wheels.h"

namespace railflex::wheelrail {

std::shared_ptr<const TrackUnderWheels> makeTrackUnderWheels(const TrackSetup& setup, int wheelsets) {
  switch (setup.dynamics) {
    case TrackDynamics::Rigid:
      return std::make_shared<const RigidTrackUnderWheels>();
    case TrackDynamics::Massless:
    case TrackDynamics::Inertial:
      if (!setup.model) throw InputError("", "/track/model", "a massless or inertial track needs its track model");
      return std::make_shared<const LumpedTrackUnderWheels>(setup.model, setup.dynamics == TrackDynamics::Inertial,
                                                            wheelsets, setup.initial_q);
    case TrackDynamics::Elastic:
      if (!setup.elastic) throw InputError("", "/track/model/elastic", "an elastic track needs its track model");
      return std::make_shared<const ElasticTrackUnderWheels>(setup.elastic, setup.elastic_settings, wheelsets,
                                                             setup.initial_q);
  }
  throw InputError("", "/track/model/type", "unknown track model");
}

void RigidTrackUnderWheels::railsUnderWheels(double, const Eigen::Ref<const Eigen::VectorXd>&,
                                             Eigen::Ref<Eigen::VectorXd>, std::span<const WheelsetFrame>,
                                             const RailForceProbe&, const TrackRunState*, TrackScratch*,
                                             std::span<RailPointState> rails) const {
  for (auto& rail : rails) rail = RailPointState{};
}

}  // namespace railflex::wheelrail
