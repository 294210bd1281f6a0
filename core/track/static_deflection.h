#pragma once
// The track at rest under the wheels' weights: K q = sum_c N_c^T W_c over the wheels (both rails of each
// wheelset), W the vertical wheel load. The rail drop under a wheelset is the mean vertical rail
// displacement under its two wheels (positive down). The engine starts a run from it (docs/track.md 9).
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

// The elastic track with the wheelsets at section positions x [m]. With a nonlinear pad table:
// K q = f + f_pad(q) (f_pad the table's difference to the linear pads) by fixed-point iteration on the
// tangent K; it contracts while the table's slopes stay near the tangent.
StaticDeflection staticDeflection(const ElasticTrack& track, const std::vector<double>& x,
                                  const std::vector<double>& wheel_load);

}  // namespace railflex::track
