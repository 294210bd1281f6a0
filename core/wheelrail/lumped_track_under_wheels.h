#pragma once
// The lumped track models under the wheels (track::LumpedTrack, docs/track.md section 9): rail DOFs q under
// each wheel with a spring and damper to the ground. Massless: C q' + K q = f, first order; the rail
// velocity under a wheel is solved together with the contact force, which is affine in it (F = F0 + J v, so
// (c - J) v = F0 - k u, J probed by finite differences). Inertial: M q'' + C q' + K q = f. The rail
// displacements are relative to the rail's rest position under its own weight (no gravity on the rail DOFs).
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/track/track_model.h"
#include "core/wheelrail/track_under_wheels.h"

namespace railflex::wheelrail {

class LumpedTrackUnderWheels final : public TrackUnderWheels {
 public:
  // `initial_q`: the rail DOFs at t = 0 (the static deflection under the wheelsets).
  LumpedTrackUnderWheels(std::shared_ptr<const track::TrackModel> model, bool inertial, int wheelsets,
                         Eigen::VectorXd initial_q);

  const char* name() const override { return inertial_ ? "inertial" : "massless"; }
  int stateSize() const override { return inertial_ ? 2 * dofs_ : dofs_; }
  void initialState(Eigen::Ref<Eigen::VectorXd> x_track) const override;
  bool secondOrderStates() const override { return inertial_; }
  std::unique_ptr<TrackScratch> makeScratch() const override;
  void railsUnderWheels(double t, const Eigen::Ref<const Eigen::VectorXd>& x_track,
                        Eigen::Ref<Eigen::VectorXd> xdot_track, std::span<const WheelsetFrame> frames,
                        const RailForceProbe& probe, const TrackRunState* run, TrackScratch* scratch,
                        std::span<RailPointState> rails) const override;
  void trackLoads(const Eigen::Ref<const Eigen::VectorXd>& x_track, Eigen::Ref<Eigen::VectorXd> xdot_track,
                  std::span<const RailPointState> rails, TrackScratch* scratch) const override;

 private:
  std::shared_ptr<const track::TrackModel> model_;
  bool inertial_;
  int dofs_;
  Eigen::VectorXd initial_q_;
  Eigen::MatrixXd M_inv_, C_, K_;              // dense (small lumped models)
  std::vector<track::RailPointShape> shapes_;  // per wheel c
};

}  // namespace railflex::wheelrail
