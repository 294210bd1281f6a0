// The wheel-rail force is continuous in the pose: implicit solvers (Park's fixed-step Newton, the elastic
// track's wheel-rail force solve) need it, as they cannot cut the step at a jump. Set-up of the Manchester
// benchmark (S1002 on 60E1 1:40, r0 = 0.46 m; Shackleton & Iwnicki, VSD 46 (2008) 129-149), one wheel.
// What is checked: between poses 1e-9 m apart in the approach the normal force changes smoothly: its second
// difference stays at the level of the kinks that remain (strips entering the patch), far below the jumps
// the contact used to have; across S1002/60E1's two-point zone the force is continuous in the lateral position.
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

// The left wheel's vertical force at the poses of a lateral sweep over [y0, y1] in steps dy, the wheelset at the
// rigid contact height of the middle pressed `press` further: the largest second difference [N] and where.
struct LateralSweep {
  double largest_second_difference = 0, at = 0, force = 0;
};
LateralSweep lateralSweep(const WheelsetContact& c, double y0, double y1, double dy, double press) {
  ContactWorkspace ws(c);
  const WheelsetMotion motion{20.0, 20.0 / 0.46, 0.0, 0.0};
  LateralSweep out;
  WheelsetPose base = c.rigidPose(0.5 * (y0 + y1), 0.0, ws);
  base.z -= press;
  double previous = 0, previous_step = 0;
  const int n = static_cast<int>(std::lround((y1 - y0) / dy));
  for (int i = 0; i <= n; ++i) {
    WheelsetPose p = base;
    p.y = y0 + i * dy;
    WheelResult r;
    c.evaluateWheel(p, +1, motion, ws, r);
    const double f = r.force_track.z();
    out.force = std::max(out.force, std::abs(f));
    const double step = f - previous;
    if (i > 1 && std::abs(step - previous_step) > out.largest_second_difference) {
      out.largest_second_difference = std::abs(step - previous_step);
      out.at = p.y;
    }
    previous = f;
    previous_step = step;
  }
  return out;
}

// S1002/60E1's two-point zone (a tread lobe near the flange root and one near the tape circle, y = -0.5 ... 1.5
// mm): its second lobe appears, merges over a falling ridge and vanishes, and the two pass each other in depth.
// Poses 0.1 um apart: the force used to jump by up to 5.2 kN (of 144 kN) where a lobe's window ended at a
// coarse search sample or a lobe vanished with its load; now its second difference stays at the level of the
// kinks (strips entering a patch, 1.3 N measured at 66 kN, 3e-5 of the largest force allowed).
TEST(ContactContinuity, NormalForceIsContinuousAcrossTheTwoPointZone) {
  const WheelsetContact c = makePair();
  for (double press : {1e-5, 2e-5, 5e-5}) {
    const LateralSweep s = lateralSweep(c, -0.0005, 0.0015, 1e-7, press);
    SCOPED_TRACE(press);
    EXPECT_LT(s.largest_second_difference, 3e-5 * s.force) << "at y = " << s.at;
  }
}

}  // namespace
}  // namespace railflex::contact
