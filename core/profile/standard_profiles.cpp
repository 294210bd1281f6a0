#include "core/profile/standard_profiles.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/profile/profile_io.h"

namespace railflex::profile {

double s1002F(double s) {
  // Coefficients of EN 13715 / UIC 510-2 (as published with the standard's drawing), S and F in mm.
  auto sq = [](double r, double d) { return std::sqrt(std::max(r * r - d * d, 0.0)); };
  if (s >= 32.15796) return 1.364323640 - 0.066666667 * s;  // A
  if (s >= -26.0) {                                         // B
    const double c[] = {0.0,
                        -3.358537058e-02,
                        1.565681624e-03,
                        -2.810427944e-05,
                        5.844240864e-08,
                        -1.562379023e-08,
                        5.309217349e-15,
                        -5.957839843e-12,
                        2.646656573e-13};
    double f = 0.0;
    for (int k = 8; k >= 0; --k) f = f * s + c[k];
    return f;
  }
  if (s >= -35.0) {  // C
    const double c[] = {-4.320221063e+03, -1.038384026e+03, -1.065501873e+02, -6.051367875,
                        -2.054332446e-01, -4.169739389e-03, -4.687195829e-05, -2.252755540e-07};
    double f = 0.0;
    for (int k = 7; k >= 0; --k) f = f * s + c[k];
    return f;
  }
  if (s >= -38.426669071) return 16.446 - sq(13.0, s + 26.210665);          // D
  if (s >= -39.764473993) return -93.576667419 - 2.747477419 * s;           // E
  if (s >= -49.662510381) return 8.834924130 + sq(20.0, s + 58.558326413);  // F
  if (s >= -62.764705882) return 16.0 + sq(12.0, s + 55.0);                 // G
  return 9.519259302 + sq(20.5, s + 49.5);                                  // H
}

Profile s1002Wheel(double nominal_radius, double step) {
  if (!(nominal_radius > 0.1 && nominal_radius < 1.0))
    throw std::invalid_argument("S1002: nominal radius must lie in (0.1, 1.0) m");
  const double s_min = -70.0, s_max = 60.0, h = step * 1e3;
  std::vector<ProfilePoint> pts;
  const int n = static_cast<int>(std::ceil((s_max - s_min) / h));
  // Cluster points toward the vertical back face (y = -70 mm) where F changes fastest.
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    double s = s_min + (s_max - s_min) * u;
    if (s < -62.0) {
      const double v = (s - s_min) / 8.0;  // 0..1 over the last 8 mm: quadratic clustering at -70
      s = s_min + 8.0 * v * v;
    }
    if (!pts.empty() && s * 1e-3 <= pts.back().y + 1e-9) continue;
    pts.push_back({s * 1e-3, -s1002F(s) * 1e-3});
  }
  Profile p(ProfileSide::Wheel, std::move(pts), "S1002");
  p.back_face_y = -0.070;
  p.nominal_radius = nominal_radius;
  return p;
}

double inclinationAngle(RailInclination inclination) {
  switch (inclination) {
    case RailInclination::OneIn40:
      return std::atan(1.0 / 40.0);
    case RailInclination::OneIn20:
      return std::atan(1.0 / 20.0);
    case RailInclination::None:
      break;
  }
  return 0.0;
}

Profile rail60E1(RailInclination inclination, double step) {
  // Geometry in the head's own frame (y from the head centre line, z up, top at 0), one half (y >= 0):
  // crown R300 centred at (0, -300), tangent at |y| = 10.5 to R80, tangent to R13, tangent to the flank
  // line of slope 1:20 (widening downward) which touches R13 at half width 36.0; head depth 37.5.
  constexpr double kR1 = 300.0, kR2 = 80.0, kR3 = 13.0, kY12 = 10.5, kHalfWidth = 36.0, kDepth = 37.5;
  const double beta = std::atan(1.0 / 20.0);
  const double th1 = std::asin(kY12 / kR1);
  const double c2y = (kR1 - kR2) * std::sin(th1), c2z = -kR1 + (kR1 - kR2) * std::cos(th1);
  const double c3y = kHalfWidth - kR3 * std::cos(beta);
  // R13 centre on the circle of radius R2 - R3 about the R80 centre, below it.
  const double dy = c3y - c2y;
  const double c3z = c2z + std::sqrt((kR2 - kR3) * (kR2 - kR3) - dy * dy);
  const double th2 = std::atan2(c3y - c2y, c3z - c2z);  // tangent direction angle from vertical (R80/R13)
  const double flank_z0 = c3z + kR3 * std::sin(beta);   // flank tangent point height
  auto half = [&](double t) -> ProfilePoint {           // arc-length-like parameter along the half [mm]
    const double l1 = kR1 * th1, l2 = kR2 * (th2 - th1), l3 = kR3 * (std::numbers::pi / 2 - beta - th2);
    if (t <= l1) {
      const double a = t / kR1;
      return {kR1 * std::sin(a), -kR1 + kR1 * std::cos(a)};
    }
    if (t <= l1 + l2) {
      const double a = th1 + (t - l1) / kR2;
      return {c2y + kR2 * std::sin(a), c2z + kR2 * std::cos(a)};
    }
    if (t <= l1 + l2 + l3) {
      const double a = th2 + (t - l1 - l2) / kR3;
      return {c3y + kR3 * std::sin(a), c3z + kR3 * std::cos(a)};
    }
    const double d = t - l1 - l2 - l3;  // along the flank, downward
    return {kHalfWidth + d * std::sin(beta), flank_z0 - d * std::cos(beta)};
  };
  const double l_arcs = kR1 * th1 + kR2 * (th2 - th1) + kR3 * (std::numbers::pi / 2 - beta - th2);
  const double l_total = l_arcs + (flank_z0 + kDepth) / std::cos(beta);
  const int n = static_cast<int>(std::ceil(l_total / (step * 1e3)));
  std::vector<ProfilePoint> head;  // from the gauge-side bottom (y < 0) over the top to the field side
  for (int i = n; i >= 1; --i) {
    const ProfilePoint p = half(l_total * i / n);
    head.push_back({-p.y, p.z});
  }
  for (int i = 0; i <= n; ++i) head.push_back(half(l_total * i / n));
  const double alpha = inclinationAngle(inclination);
  const double c = std::cos(alpha), s = std::sin(alpha);
  std::vector<ProfilePoint> pts;
  for (const auto& p : head) {
    // Turn the head toward the track centre (-y): its up axis (0, 1) becomes (-sin a, cos a).
    const ProfilePoint q{(c * p.y - s * p.z) * 1e-3, (s * p.y + c * p.z) * 1e-3};
    if (!pts.empty() && q.y <= pts.back().y) continue;  // flanks at 1:20 stay monotone for |a| < 1:20
    pts.push_back(q);
  }
  return Profile(ProfileSide::Rail, std::move(pts), "60E1");
}

}  // namespace railflex::profile

namespace railflex::profile {
namespace {
std::string lowerName(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

bool isBuiltInProfile(const std::string& spec) {
  const std::string n = lowerName(spec);
  return n == "s1002" || n == "60e1" || n == "uic60";
}

Profile profileByNameOrFile(const std::string& spec, ProfileSide side, double nominal_radius) {
  const std::string n = lowerName(spec);
  if (n == "s1002") {
    if (side != ProfileSide::Wheel) throw std::invalid_argument("S1002 is a wheel profile, a rail profile is expected");
    return s1002Wheel(nominal_radius);
  }
  if (n == "60e1" || n == "uic60") {
    if (side != ProfileSide::Rail) throw std::invalid_argument("60E1 is a rail profile, a wheel profile is expected");
    return rail60E1(RailInclination::None);
  }
  Profile p = readProfileFile(spec, side);
  if (p.side() != side)
    throw InputError(spec, "",
                     side == ProfileSide::Wheel ? "a wheel profile is expected, the file holds a rail"
                                                : "a rail profile is expected, the file holds a wheel");
  return p;
}

double parseRailInclination(const std::string& text) {
  const std::string t = lowerName(text);
  if (t == "none" || t == "0") return 0.0;
  const auto colon = t.find(':');
  char* end = nullptr;
  if (colon != std::string::npos) {
    const double one = std::strtod(t.substr(0, colon).c_str(), &end);
    const std::string rest = t.substr(colon + 1);
    const double n = std::strtod(rest.c_str(), &end);
    if (one == 1.0 && end != rest.c_str() && *end == '\0' && std::isfinite(n) && n >= 1.0) return std::atan(1.0 / n);
  } else {
    const double a = std::strtod(t.c_str(), &end);
    if (end != t.c_str() && *end == '\0' && std::isfinite(a) && std::abs(a) < 0.2) return a;
  }
  throw std::invalid_argument("rail inclination '" + text +
                              "': expected none, 1:40, 1:20, 1:N or an angle in radians (|angle| < 0.2)");
}

}  // namespace railflex::profile
