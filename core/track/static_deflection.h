#pragma once
// The track at rest under the wheels' weights: K q = sum_c N_c^T W_c over the wheels (both rails of each
// wheelset), W the vertical wheel load. The rail drop under a wheelset is the mean vertical rail
// displacement under its two wheels (positive down). The engine starts a run from it (docs/track.md 9).
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/track/elastic_track.h"
#include "core/track/track_model.h"

namespace railflex::track {

struct StaticDeflection {
  Eigen::VectorXd q;              // model DOFs [m, rad]
  std::vector<double> rail_drop;  // per wheelset [m]
  bool converged = true;          // false: the nonlinear pad iteration did not settle
};

// A lumped track model (one rail point per wheel, at x = 0 of each wheelset's own DOFs); `wheel_load`
// per wheelset: the load on each of its wheels [N]. Dense solve: lumped models are small.
StaticDeflection staticDeflection(const TrackModel& lumped, const std::vector<double>& wheel_load);

// A load on one rail of the elastic track at section position x: lateral and vertical force [N] (track axes,
// at the rail's neutral axis; fz < 0 presses the rail down).
struct RailPointLoad {
  int rail = kLeftRail;
  double x = 0;  // [m]
  double fy = 0, fz = 0;
};

// The elastic track under arbitrary rail loads (e.g. the wheels' forces in the vehicle's static equilibrium).
// With a nonlinear pad table as below. rail_drop is left empty.
StaticDeflection staticDeflection(const ElasticTrack& track, std::span<const RailPointLoad> loads);

// The elastic track with the wheelsets at section positions x [m]. With a nonlinear pad table:
// K q = f + f_pad(q) (f_pad the table's difference to the linear pads) by fixed-point iteration on the
// tangent K; it contracts while the table's slopes stay near the tangent.
StaticDeflection staticDeflection(const ElasticTrack& track, const std::vector<double>& x,
                                  const std::vector<double>& wheel_load);

}  // namespace railflex::track
