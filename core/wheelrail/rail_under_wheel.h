#pragma once
// The rail under one wheel as its contact model sees it: the local track frame at the wheelset's s, the
// rail's offset there (gauge widening, irregularities, the track model's displacement) and its velocities
// (material, and of the crown point running with the contact along s).
#include "core/track/track_frame.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

// `contact_half_distance`: the nominal lateral distance of the rail crown from the centre line [m];
// `s_rate`: ds/dt of the wheelset's projection [m/s]; `rail`: the track model's rail state under the wheel.
RailUnderWheel railUnderWheel(const track::Route& route, const track::TrackFrame& frame, double contact_half_distance,
                              Side side, double s_rate, const RailPointState& rail);

}  // namespace railflex::wheelrail
