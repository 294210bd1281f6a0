#pragma once
// Bounds of physically plausible input (issue 15 item 3, docs/reliability.md "Hostile numbers"). A value
// beyond one is a typo or a unit slip (mm for m, rpm for rad/s), not a railway case: it is refused up front,
// by `railflex validate` and before any run, with the field and the reason, instead of stalling or
// overflowing a run. Each bound says why in the words of its error message.
namespace railflex::plausible {

struct Limit {
  double value;
  const char* unit;
  const char* why;
};

// Motion.
inline constexpr Limit kSpeed{200.0, "m/s", "faster than any railway vehicle runs (the world record is 160 m/s)"};
inline constexpr Limit kSpin{1e4, "rad/s", "a 0.46 m wheel turns at 435 rad/s at 200 m/s; faster spin is a typo"};
inline constexpr Limit kAngle{1e3, "rad", "an angle of more than 159 turns is a typo (give it modulo 2 pi)"};
inline constexpr Limit kFrequency{1e5, "Hz", "100 kHz is 50 times the highest frequency the model resolves"};
// Places.
inline constexpr Limit kBodyDistance{100.0, "m",
                                     "a point of a vehicle lies within 100 m of its body (the longest car "
                                     "is about 30 m)"};
inline constexpr Limit kTrackDistance{1e6, "m", "1000 km: longer than any line a run follows"};
inline constexpr Limit kElevation{1e4, "m", "10 km: higher than any mountain and deeper than any sea"};
inline constexpr Limit kWheelsetSize{5.0, "m", "a wheelset is about 2.5 m long and 1.3 m across"};
inline constexpr Limit kOffCentre{0.5, "m", "a wheelset 0.5 m off the centre line is off the rails"};
inline constexpr Limit kTrackLength{1e6, "m", "1000 km: longer than any line a run follows"};
inline constexpr Limit kCurveRadius{1e8, "m", "a radius beyond 100,000 km is a straight: leave the radius out"};
// Bodies and materials.
inline constexpr Limit kMass{1e7, "kg", "10,000 t: heavier than a whole freight train"};
inline constexpr Limit kMinMass{1e-6, "kg", "a body lighter than a milligram makes the equations stiff for nothing"};
inline constexpr Limit kInertia{1e9, "kg m^2", "the yaw inertia of a 100 t car is about 2e6 kg m^2"};
inline constexpr Limit kModulus{1e13, "Pa", "50 times the stiffness of diamond"};
inline constexpr Limit kDensity{1e5, "kg/m^3", "five times the density of osmium, the densest metal"};
inline constexpr Limit kSectionSize{1.0, "", "a rail section larger than 1 m (m^2, m^4) is a unit slip"};
// Force elements and track supports.
inline constexpr Limit kStiffness{1e12, "N/m", "1000 times the wheel-rail contact stiffness (about 1e9 N/m)"};
inline constexpr Limit kDamping{1e10, "N s/m", "a damper that stiff is a rigid link: use a joint"};
inline constexpr Limit kForce{1e8, "N", "100 MN: a hundred times the weight of a loaded freight car"};
inline constexpr Limit kElementLength{100.0, "m", "a spring or stop longer than 100 m is a unit slip"};
// Run settings.
inline constexpr Limit kEndTime{1e5, "s", "more than a day of simulated running"};
inline constexpr Limit kOutputRate{1e6, "Hz", "a million samples per second: 500 times the model's highest frequency"};
inline constexpr Limit kGravity{100.0, "m/s^2", "ten times the Earth's gravity"};
inline constexpr Limit kFlushInterval{3600.0, "s", "an hour between flushes risks an hour of results"};

}  // namespace railflex::plausible
