// The wheel-rail force is continuous in the pose: implicit solvers (Park's fixed-step Newton, the elastic
// track's wheel-rail force solve) need it, as they cannot cut the step at a jump. Set-up of the Manchester
// benchmark (S1002 on 60E1 1:40, r0 = 0.46 m; Shackleton & Iwnicki, VSD 46 (2008) 129-149), one wheel.
// What is checked: between poses 1e-9 m apart in the approach the normal force changes smoothly: its second
// difference stays at the level of the kinks that remain (strips entering the patch), far below the jumps
// the contact used to have. Not yet continuous (docs/contact.md, "Continuity"): S1002/60E1's two-point zone,
// where a patch window ends at a coarse search sample on the ridge between two minima.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/contact/wheelset_contact.h"
#include "core/profile/standard_profiles.h"

namespace railflex::contact {
namespace {

WheelsetContact makePair() {
  TrackSection t;
  t.rail_inclination = profile::inclinationAngle(profile::RailInclination::OneIn40);
  return WheelsetContact(profile::s1002Wheel(0.46), profile::rail60E1(profile::RailInclination::None), {}, t, {});
}

struct Sweep {
  double largest_second_difference = 0;  // of the left wheel's vertical force [N]
  double force = 0;                      // its mean magnitude [N]
};

// The left wheel's vertical force at n + 1 poses from `start`, lowered by dz per pose.
Sweep sweep(const WheelsetContact& c, WheelsetPose start, double dz, int n) {
  ContactWorkspace ws(c);
  const WheelsetMotion motion{20.0, 20.0 / 0.46, 0.0, 0.0};
  Sweep out;
  double previous = 0, previous_step = 0;
  for (int i = 0; i <= n; ++i) {
    WheelsetPose p = start;
    p.z += i * dz;
    WheelResult r;
    c.evaluateWheel(p, +1, motion, ws, r);
    const double f = r.force_track.z();
    out.force += std::abs(f) / (n + 1);
    if (i > 0) {
      const double step = f - previous;
      if (i > 1)
        out.largest_second_difference = std::max(out.largest_second_difference, std::abs(step - previous_step));
      previous_step = step;
    }
    previous = f;
  }
  return out;
}

// One tread patch pressed 50 um, approach varied in 1e-9 m steps: the Kik-Piotrowski load used to jump by
// 3e-4 of itself where a strip changed its influence quadrature rule and the ellipse's width jumped by a
// strip (9.7 N at 34 kN); now only the kinks of strips entering the patch remain (0.36 N measured).
TEST(ContactContinuity, NormalForceIsSmoothInTheApproach) {
  const WheelsetContact c = makePair();
  ContactWorkspace ws(c);
  for (double y : {0.0, 0.001, 0.003, 0.006}) {
    WheelsetPose p = c.rigidPose(y, 0.0, ws);
    p.z -= 5e-5;
    const Sweep s = sweep(c, p, 1e-9, 1000);
    SCOPED_TRACE(y);
    EXPECT_LT(s.largest_second_difference, 2e-5 * s.force);
  }
}

}  // namespace
}  // namespace railflex::contact
