#pragma once
// A track-under-wheels model: what the rails do under the wheels. Given the wheelsets' local track frames,
// it gives the rail's displacement, velocity and slope under every wheel c = 2 i + side, for the forces the
// wheels put on the rails; it owns its states (in the ODE state vector or, for the elastic track, a run
// state advanced by a periodic update in lockstep with the vehicle integrator). Where the track's
// compliance under the contact makes the wheel-rail force implicit (massless rail, elastic track), the model
// solves rail motion and force together through `RailForceProbe`, the contact evaluated for a trial rail
// state: one mechanism, "the wheel-rail force through the rail's compliance under the contact points".
// Models: rigid (rails fixed), massless, inertial (track::LumpedTrack), elastic (track::ElasticTrack).
#include <memory>
#include <span>
#include <string>

#include <Eigen/Core>

#include "core/track/track_frame.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

// A wheelset's place on the route at one evaluation: the local track frame at its projected s and the rate
// of that s.
struct WheelsetFrame {
  track::TrackFrame frame;
  double s_rate = 0;  // ds/dt of the projection [m/s]
};

// The force of wheel c on its rail (local axes y, z) for a trial rail state under it; evaluating it has no
// effect on the system's loads.
class RailForceProbe {
 public:
  virtual Eigen::Vector2d forceOnRail(int c, const RailPointState& rail) const = 0;

 protected:
  ~RailForceProbe() = default;
};

// State a track model keeps outside the ODE state (the elastic track's FE state): one per run, owned by the
// engine's State, changed only by TrackUnderWheels::periodicUpdate.
class TrackRunState {
 public:
  virtual ~TrackRunState() = default;
};

// Per-evaluation scratch of a track model (recomputable; warm starts are labelled as caches).
class TrackScratch {
 public:
  virtual ~TrackScratch() = default;
  virtual void clearCaches() {}
};

class TrackUnderWheels {
 public:
  virtual ~TrackUnderWheels() = default;
  virtual const char* name() const = 0;

  // States in the ODE state vector (after the multibody states) and their initial values.
  virtual int stateSize() const { return 0; }
  virtual void initialState(Eigen::Ref<Eigen::VectorXd> x_track) const { (void)x_track; }
  // True when the states are [displacements, their rates] halves (second order, the inertial rail); false
  // when each is a first-order state (the massless rail). The static equilibrium (core/engine/equilibrium.h)
  // solves the displacements for vanishing accelerations, or the states for vanishing rates.
  virtual bool secondOrderStates() const { return false; }
  virtual std::unique_ptr<TrackScratch> makeScratch() const { return nullptr; }

  // Stage "rails under wheels": rails[c] (displacement, velocity, slope; not the force) under every wheel,
  // solved with the wheel-rail forces where they are implicit; writes the derivatives of the track states
  // that this stage determines. `run` is the run state (null: none, e.g. a snapshot at t = 0).
  virtual void railsUnderWheels(double t, const Eigen::Ref<const Eigen::VectorXd>& x_track,
                                Eigen::Ref<Eigen::VectorXd> xdot_track, std::span<const WheelsetFrame> frames,
                                const RailForceProbe& probe, const TrackRunState* run, TrackScratch* scratch,
                                std::span<RailPointState> rails) const = 0;
  // Stage "track loads", after the contacts: the forces of the wheels on the rails (rails[c].force_local)
  // into the track's own equations.
  virtual void trackLoads(const Eigen::Ref<const Eigen::VectorXd>& x_track, Eigen::Ref<Eigen::VectorXd> xdot_track,
                          std::span<const RailPointState> rails, TrackScratch* scratch) const {
    (void)x_track, (void)xdot_track, (void)rails, (void)scratch;
  }

  // Periodic update (models with a run state): every updatePeriod() seconds of simulated time the vehicle
  // integrator stops, the evaluation at that instant closes the track's open step (rails[c].force_local at
  // t), and the next step opens for the wheels' positions one period ahead. 0: no periodic update.
  virtual double updatePeriod() const { return 0; }
  virtual std::unique_ptr<TrackRunState> makeRunState() const { return nullptr; }
  // The run state at rest under the wheels' static forces on the rails (rails[c].force_local, local axes)
  // with the wheelsets where `frames` places them: the track's static deflection for the static equilibrium
  // of the vehicle on it (core/engine/equilibrium.h). Null for a model without a run state. Throws
  // NumericalError when the static deflection does not converge (a nonlinear pad table).
  virtual std::unique_ptr<TrackRunState> makeRunStateAtRest(std::span<const WheelsetFrame> frames,
                                                            std::span<const RailPointState> rails) const {
    (void)frames, (void)rails;
    return nullptr;
  }
  virtual void closeStep(std::span<const RailPointState> rails, TrackRunState& run) const { (void)rails, (void)run; }
  virtual void openStep(double t, std::span<const WheelsetFrame> frames, TrackRunState& run) const {
    (void)t, (void)frames, (void)run;
  }
};

}  // namespace railflex::wheelrail
