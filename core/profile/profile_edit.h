#pragma once
// Edits of a profile for the profile editor: each returns a new Profile and keeps the metadata consistent
// (name, file_map, back face, nominal radius), so the result can be saved and used for contact at once.
// Throws std::invalid_argument when the result is not a valid profile (e.g. the points no longer increase
// strictly in y).
#include <vector>

#include "core/profile/profile.h"

namespace railflex::profile {

// The same profile with other points (metadata kept).
Profile withPoints(const Profile& p, std::vector<ProfilePoint> points);

// Moves the profile by (dy, dz) [m] in its own frame; file_map and back face follow the points, so the
// file coordinate of each surface point is unchanged.
Profile shifted(const Profile& p, double dy, double dz);

// Multiplies all coordinates by `factor` (fixes a profile read in the wrong length units, e.g. 1e-3).
Profile scaled(const Profile& p, double factor);

// Replaces the points by the Reinsch smoothing spline through them with parameter lambda [m^3], evaluated
// at the points' chord parameters (so the smoothing shows in the points and is kept when saved).
Profile smoothed(const Profile& p, double lambda);

// Largest distance between two profiles' point sets of equal size [m] (for the editor's status line).
double largestPointMove(const Profile& a, const Profile& b);

}  // namespace railflex::profile
