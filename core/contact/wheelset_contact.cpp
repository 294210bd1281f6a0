#include "core/contact/wheelset_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

namespace railflex::contact {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using profile::Profile;
using profile::ProfileSample;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Matrix3d rotX(double a) {
  Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
Matrix3d rotZ(double a) {
  Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

Profile inclined(const Profile& rail, double angle) {
  if (angle == 0.0) return rail;
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<profile::ProfilePoint> pts;
  for (const auto& p : rail.points()) {
    const profile::ProfilePoint q{c * p.y - s * p.z, s * p.y + c * p.z};
    if (!pts.empty() && q.y <= pts.back().y) continue;
    pts.push_back(q);
  }
  Profile out(rail.side(), std::move(pts), rail.name());
  out.file_map = rail.file_map;
  out.warnings = rail.warnings;
  return out;
}

}  // namespace

// Axle frame of one wheel for a pose, in the rail-plane frame (track frame turned by the cant).
struct WheelsetContact::Frame {
  Vector3d centre, e, d, f;           // axle centre, axle direction (left), lowest radial direction, e x d
  double R = 1, cos0 = 0, sin0 = -1;  // (d_x, f_x) = R (cos0, sin0)
};

// Trivially constructible (no member initialisers): arrays of it cost nothing to create per step.
struct WheelsetContact::Locus {
  Vector3d p;          // point on the wheel facing the rail (normal without x component)
  double radius;       // rolling radius
  double cos_phi;      // angle between wheel normal and radial direction
  double wheel_curv;   // lateral curvature of the wheel profile, convex positive
  double y_rail;       // rail profile coordinate under the point
  ProfileSample rail;  // rail height and derivatives there
  double gap_v;        // vertical gap wheel - rail (negative: penetration)
  bool valid;
};

ContactWorkspace::ContactWorkspace(const WheelsetContact& c) : coarse(c.coarseSampleCount()) {
  fastsim = c.settings().fastsim;
}

WheelsetContact::WheelsetContact(Profile wheel, Profile rail, const WheelsetDimensions& dims, const TrackSection& track,
                                 const ContactSettings& settings)
    : wheel_(std::move(wheel)),
      rail_(inclined(rail, track.rail_inclination)),
      dims_(dims),
      track_(track),
      settings_(settings),
      rail_incl_(track.rail_inclination) {
  if (wheel_.side() != profile::ProfileSide::Wheel) throw std::invalid_argument("contact: wheel profile expected");
  if (rail_.side() != profile::ProfileSide::Rail) throw std::invalid_argument("contact: rail profile expected");
  if (!(dims.nominal_radius > 0.1)) throw std::invalid_argument("contact: nominal radius must exceed 0.1 m");
  if (settings.strips < 4 || settings.strips > kMaxStrips)
    throw std::invalid_argument("contact: strips must lie in [4, " + std::to_string(kMaxStrips) + "]");
  // Rail placement: top of rail at Z = 0, gauge point (gauge_height below the top, on the gauge side y < top)
  // at Y = gauge / 2 for the left rail.
  double y_top = 0;
  rail_top_ = -kInf;
  for (const auto& p : rail_.points())
    if (p.z > rail_top_) {
      rail_top_ = p.z;
      y_top = p.y;
    }
  const double z_gauge = rail_top_ - track.gauge_height;
  double y_gauge = std::numeric_limits<double>::quiet_NaN();
  const auto& pts = rail_.points();
  for (size_t i = pts.size(); i-- > 1;) {
    if (pts[i].y > y_top) continue;
    if ((pts[i].z - z_gauge) * (pts[i - 1].z - z_gauge) <= 0.0) {
      const double t = (z_gauge - pts[i - 1].z) / (pts[i].z - pts[i - 1].z);
      y_gauge = pts[i - 1].y + t * (pts[i].y - pts[i - 1].y);
      break;
    }
  }
  if (!std::isfinite(y_gauge))
    throw std::invalid_argument("contact: the rail profile does not reach the gauge height on its gauge side");
  rail_offset_ = 0.5 * track.gauge - y_gauge;
  taping_y_ = 0.5 * dims.flange_back - dims.back_face_y;
  // Coarse samples along the wheel profile.
  const double step = settings.search_step;
  for (double u = wheel_.yMin() + 0.5 * step; u < wheel_.yMax(); u += step) coarse_u_.push_back(u);
}

WheelsetContact::Frame WheelsetContact::makeFrame(const WheelsetPose& pose, int side, double extra_drop) const {
  (void)side;
  // Wheelset in the track frame, then expressed in the rail-plane frame (turned by -cant about x).
  const Matrix3d A_plane_track = rotX(-track_.cant);
  const Matrix3d A_track_ws = rotZ(pose.yaw) * rotX(pose.roll);
  const Matrix3d A = A_plane_track * A_track_ws;
  Frame f;
  f.centre = A_plane_track * Vector3d(0.0, pose.y, dims_.nominal_radius + pose.z) - Vector3d(0, 0, extra_drop);
  f.e = A.col(1);
  Vector3d down(0, 0, -1);
  f.d = (down - down.dot(f.e) * f.e).normalized();
  f.f = f.e.cross(f.d);
  f.R = std::hypot(f.d.x(), f.f.x());
  if (f.R > 1e-14) {
    f.cos0 = f.d.x() / f.R;
    f.sin0 = f.f.x() / f.R;
  }
  return f;
}

WheelsetContact::Locus WheelsetContact::locus(const Frame& f, int side, double u, bool full) const {
  Locus l;
  l.valid = false;
  l.gap_v = kInf;
  ProfileSample w;
  if (!wheel_.sample(u, w)) return l;
  const double sigma = side;  // +1 left, -1 right
  const double axial = sigma * (taping_y_ + u);
  l.radius = dims_.nominal_radius - w.z;
  const double dr_da = -w.dz * sigma;
  // Radial direction rho = alpha d + beta f with rho_x = dr_da e_x (the wheel normal has no x component,
  // as the straight rail's normal has none), taking the solution nearest the lowest point.
  double alpha = 1.0, beta = 0.0;
  if (f.R > 1e-14) {
    const double c = std::clamp(dr_da * f.e.x() / f.R, -1.0, 1.0);
    const double q = std::sqrt(1.0 - c * c);
    const double sgn = f.sin0 >= 0 ? -1.0 : 1.0;
    alpha = c * f.cos0 - sgn * q * f.sin0;
    beta = c * f.sin0 + sgn * q * f.cos0;
  }
  const Vector3d rho = alpha * f.d + beta * f.f;
  l.p = f.centre + axial * f.e + l.radius * rho;
  if (full) {
    const Vector3d n = (rho - dr_da * f.e).normalized();
    l.cos_phi = n.dot(rho);
    const double q2 = 1.0 + w.dz * w.dz;
    l.wheel_curv = w.d2z / (q2 * std::sqrt(q2));
  } else {
    l.cos_phi = 1.0;
    l.wheel_curv = 0.0;
  }
  l.y_rail = sigma * l.p.y() - rail_offset_;
  if (full) {
    if (!rail_.sample(l.y_rail, l.rail)) return l;
  } else {
    l.rail.dz = l.rail.d2z = 0.0;
    if (!rail_.heightAt(l.y_rail, l.rail.z)) return l;
  }
  l.gap_v = l.p.z() - (l.rail.z - rail_top_);
  l.valid = true;
  return l;
}

void WheelsetContact::scan(const Frame& f, int side, ContactWorkspace& ws) const {
  // Only wheel points above the rail head can touch: skip the rest cheaply (lateral position of the
  // circle centre, 10 mm margin for the radial offset under roll and yaw).
  const double margin = 0.010;
  for (size_t k = 0; k < coarse_u_.size(); ++k) {
    const double axial = side * (taping_y_ + coarse_u_[k]);
    const double y_rail_approx = side * (f.centre.y() + axial * f.e.y()) - rail_offset_;
    if (y_rail_approx < rail_.yMin() - margin || y_rail_approx > rail_.yMax() + margin) {
      ws.coarse[k].valid = false;
      ws.coarse[k].gap_v = kInf;
      continue;
    }
    const Locus l = locus(f, side, coarse_u_[k], false);
    auto& s = ws.coarse[k];
    s.valid = l.valid;
    s.gap_v = l.gap_v;
    s.Y = l.p.y();
  }
}

double WheelsetContact::minVerticalGap(const Frame& f, int side, ContactWorkspace& ws, double* u_at) const {
  scan(f, side, ws);
  int best = -1;
  for (size_t k = 0; k < coarse_u_.size(); ++k)
    if (ws.coarse[k].valid && (best < 0 || ws.coarse[k].gap_v < ws.coarse[best].gap_v)) best = static_cast<int>(k);
  if (best < 0) return kInf;
  // Golden-section refinement within the neighbouring samples.
  double lo = coarse_u_[std::max(best - 1, 0)], hi = coarse_u_[std::min<size_t>(best + 1, coarse_u_.size() - 1)];
  const double g = 0.381966011250105;
  double x1 = lo + g * (hi - lo), x2 = hi - g * (hi - lo);
  double f1 = locus(f, side, x1).gap_v, f2 = locus(f, side, x2).gap_v;
  for (int it = 0; it < 40; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = lo + g * (hi - lo);
      f1 = locus(f, side, x1).gap_v;
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = hi - g * (hi - lo);
      f2 = locus(f, side, x2).gap_v;
    }
  }
  const double u = 0.5 * (lo + hi);
  if (u_at) *u_at = u;
  return std::min({locus(f, side, u).gap_v, ws.coarse[best].gap_v});
}

// evaluateWheel and its phases: candidate minima of the coarse scan; per candidate the deepest point, the
// patch window and the patch (geometry, normal problem); the interaction of the patches of one wheel; the
// tangential problem of each patch.
void WheelsetContact::evaluateWheel(const WheelsetPose& pose, int side, double extra_drop, const WheelsetMotion& motion,
                                    ContactWorkspace& ws, WheelResult& out) const {
  out.count = 0;
  out.force_track.setZero();
  out.vertical_shift = extra_drop;
  const Frame fr = makeFrame(pose, side, extra_drop);
  scan(fr, side, ws);
  std::array<int, kMaxCandidates> cand{};
  const int nc = candidateMinima(ws, cand);
  std::array<PatchWindow, kMaxPatches> windows{};
  for (int ci = 0; ci < nc && out.count < kMaxPatches; ++ci) addPatch(fr, side, cand[ci], ws, windows, out);
  // Kik-Piotrowski patches of one wheel interact through the half-space.
  if (settings_.normal == NormalMethod::KikPiotrowski && out.count > 1) interactPatches(out);
  tangentialProblem(fr, motion, ws, out);
}

int WheelsetContact::candidateMinima(const ContactWorkspace& ws, std::array<int, kMaxCandidates>& cand) const {
  const int n = static_cast<int>(coarse_u_.size());
  // Candidate patches: local minima of the vertical gap (where wheel and rail slopes agree) with penetration, deepest
  // first; a candidate inside an accepted patch's window belongs to that patch.
  int nc = 0;
  for (int k = 0; k < n && nc < kMaxCandidates; ++k) {
    const auto& s = ws.coarse[k];
    if (!s.valid) continue;
    const double left = (k > 0 && ws.coarse[k - 1].valid) ? ws.coarse[k - 1].gap_v : kInf;
    const double right = (k + 1 < n && ws.coarse[k + 1].valid) ? ws.coarse[k + 1].gap_v : kInf;
    if (!(s.gap_v <= left && s.gap_v < right)) continue;
    // The bottom of a narrow (flange) minimum can lie between coarse samples: estimate it by the parabola
    // through the three samples.
    double bottom = s.gap_v;
    if (std::isfinite(left) && std::isfinite(right)) {
      const double curv = left - 2.0 * s.gap_v + right;
      if (curv > 0) bottom -= (left - right) * (left - right) / (8.0 * curv);
    }
    if (bottom < 0.0) cand[nc++] = k;
  }
  std::sort(cand.begin(), cand.begin() + nc, [&](int a, int b) { return ws.coarse[a].gap_v < ws.coarse[b].gap_v; });
  return nc;
}

double WheelsetContact::deepestPoint(const Frame& fr, int side, int k0, const ContactWorkspace& ws,
                                     double& u_star) const {
  const int n = static_cast<int>(coarse_u_.size());
  const double step_c = settings_.search_step;
  auto gap = [&](double u) { return locus(fr, side, u, false).gap_v; };
  // Start at the vertex of the parabola through the coarse samples, then Newton on the exact gap (the
  // result does not depend on the sampling, so the force is continuous in the approach).
  u_star = coarse_u_[k0];
  if (k0 > 0 && k0 + 1 < n && ws.coarse[k0 - 1].valid && ws.coarse[k0 + 1].valid) {
    const double g0 = ws.coarse[k0 - 1].gap_v, g1 = ws.coarse[k0].gap_v, g2 = ws.coarse[k0 + 1].gap_v;
    const double den = g0 - 2 * g1 + g2;
    if (den > 0) u_star += std::clamp(0.5 * (g0 - g2) / den, -0.5, 0.5) * step_c;
  }
  double g_star = gap(u_star);
  for (int it = 0; it < 4; ++it) {
    const double h = 0.05 * step_c;
    const double gm = gap(u_star - h), gp = gap(u_star + h);
    const double curv = gm - 2.0 * g_star + gp;
    if (!(curv > 0.0) || !std::isfinite(curv)) break;
    const double step = std::clamp(0.5 * h * (gm - gp) / curv, -0.5 * step_c, 0.5 * step_c);
    const double g_new = gap(u_star + step);
    if (!(g_new <= g_star)) break;
    u_star += step;
    g_star = g_new;
    if (std::abs(step) < 1e-9) break;
  }
  return g_star;
}

// Where the separation above the deepest point (u_star, g_star) reaches `depth` going from `inner` toward
// `outer` (g(outer) - g_star >= depth), by Illinois false position on the exact gap.
double WheelsetContact::depthEdge(const Frame& fr, int side, double inner, double outer, double g_star,
                                  double depth) const {
  auto gap = [&](double u) { return locus(fr, side, u, false).gap_v; };
  double f_in = gap(inner) - g_star - depth, f_out = gap(outer) - g_star - depth;
  if (!(f_out >= 0.0)) return outer;  // profile end before the depth is reached
  if (!(f_in < 0.0)) return inner;
  int last = 0;
  for (int it = 0; it < 30; ++it) {
    const double u = outer - f_out * (outer - inner) / (f_out - f_in);
    const double f = gap(u) - g_star - depth;
    if (std::abs(f) < 1e-9 * depth) return u;
    if (f < 0) {
      inner = u;
      f_in = f;
      if (last < 0) f_out *= 0.5;
      last = -1;
    } else {
      outer = u;
      f_out = f;
      if (last > 0) f_in *= 0.5;
      last = 1;
    }
  }
  return outer;
}

WheelsetContact::WindowEdge WheelsetContact::windowEdge(const Frame& fr, int side, int k0, const ContactWorkspace& ws,
                                                        double u_star, double g_star, double depth, int dir) const {
  const int n = static_cast<int>(coarse_u_.size());
  const double step_c = settings_.search_step;
  auto gap = [&](double u) { return locus(fr, side, u, false).gap_v; };
  auto usable = [&](int k) { return k >= 0 && k < n && ws.coarse[k].valid; };
  // Up the slope to the ridge toward the next minimum (or the profile's end), noting where the separation
  // first passes the depth. The ridge is looked for beyond the depth too: a neighbouring lobe that merges
  // must be known on both sides of the ridge, else its load fades on one side with nothing taking it over.
  int k = k0, k_depth = -1;
  while (usable(k + dir) && ws.coarse[k + dir].gap_v >= ws.coarse[k].gap_v) {
    k += dir;
    if (k_depth < 0 && ws.coarse[k].gap_v - g_star >= depth) k_depth = k;
  }
  const bool saddle = usable(k + dir) && ws.coarse[k + dir].gap_v < ws.coarse[k].gap_v;
  // A neighbour beyond the ridge that cannot touch (its coarse bottom, refined by a parabola, is above the rail)
  // never merges: the window ends where the separation passes the depth.
  int kn = k + dir;
  while (saddle && usable(kn + dir) && ws.coarse[kn + dir].gap_v < ws.coarse[kn].gap_v) kn += dir;
  bool touching = false;
  if (saddle) {
    double bottom = ws.coarse[kn].gap_v;
    if (usable(kn - 1) && usable(kn + 1)) {
      const double l = ws.coarse[kn - 1].gap_v, r = ws.coarse[kn + 1].gap_v, curv = l - 2.0 * bottom + r;
      if (curv > 0) bottom -= (l - r) * (l - r) / (8.0 * curv);
    }
    touching = bottom < 0.0;
  }
  // The outer end of the search; never on the wrong side of the deepest point.
  auto beyond = [&](double u) { return (u - u_star) * dir > 0.0 ? u : u_star + dir * 0.5 * step_c; };
  // Nor does one whose ridge stands higher above it than this patch's depth (coarse ridge sample <= the top,
  // coarse bottom >= the minimum, the shallower one's virtual penetration <= this one's): merge is 0 there.
  const bool high_ridge = saddle && k_depth >= 0 && ws.coarse[k].gap_v - std::max(g_star, ws.coarse[kn].gap_v) >= depth;
  if (!saddle || (!touching && k_depth >= 0) || high_ridge) {
    const int ke = k_depth >= 0 ? k_depth : k;
    const double e =
        depthEdge(fr, side, u_star, beyond(coarse_u_[ke] + (k_depth >= 0 ? 0.0 : dir * step_c)), g_star, depth);
    return {e, e, 1.0};
  }
  // The saddle's top between the coarse samples around k, by golden section on the exact gap: a window cut
  // at the coarse sample instead jumps by a whole search step as the pose moves, and the patch's load with
  // it (by 10-20 % in S1002/60E1 two-point contact).
  double lo = std::max(coarse_u_[k] - step_c, dir > 0 ? u_star : -kInf);
  double hi = std::min(coarse_u_[k] + step_c, dir < 0 ? u_star : kInf);
  const double gr = 0.381966011250105;
  double x1 = lo + gr * (hi - lo), x2 = hi - gr * (hi - lo);
  double f1 = gap(x1), f2 = gap(x2);
  for (int it = 0; it < 40 && hi - lo > 1e-10; ++it) {
    if (f1 > f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = lo + gr * (hi - lo), f1 = gap(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = hi - gr * (hi - lo), f2 = gap(x2);
    }
  }
  const double u_saddle = beyond(0.5 * (lo + hi));
  const double g_saddle = gap(u_saddle);
  const double cut = depthEdge(fr, side, u_star, u_saddle, g_star, depth);
  // The neighbouring minimum beyond the saddle (docs/contact.md, "Merging lobes"). Two minima are separate
  // patches while the ridge between them rises higher above the shallower one than its virtual penetration;
  // below that they merge smoothly: the shallower patch's load fades by 1 - merge and the deeper one's window
  // reaches over the ridge, so that a lobe does not vanish with its load when its minimum and the ridge
  // annihilate (or hide between two coarse samples). Which one is the deeper is itself blended (`deeper`),
  // so that the roles swap without a jump when the two minima pass each other in depth.
  double u_nb = coarse_u_[kn];
  const double g_nb = deepestPoint(fr, side, kn, ws, u_nb);
  const double g_shallow = std::max(g_star, g_nb);
  const double depth_shallow = std::max(settings_.kp.reduction, 0.5) * std::max(-g_shallow, 0.0) * 1.02 + 1e-9;
  auto smoothstep = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
  };
  // Both blends are complete a finite way before their limit (merge at a ridge a quarter of the virtual
  // penetration above the shallower minimum, roles at a quarter of it of depth difference): a ridge that low
  // can hide between two coarse samples, and the patch structure that the samples show then changes.
  constexpr double kMergedBelow = 0.25;
  const double merge = 1.0 - smoothstep(((g_saddle - g_shallow) / depth_shallow - kMergedBelow) / (1.0 - kMergedBelow));
  if (merge == 0.0) return {cut, cut, 1.0};
  const double deeper = smoothstep(0.5 + 2.0 * (g_nb - g_star) / depth_shallow);
  double strips = cut;
  if (deeper > 0.0) {
    int kf = kn;  // reach over the ridge toward where the separation passes the depth beyond the neighbour
    while (usable(kf + dir) && ws.coarse[kf + dir].gap_v - g_star < depth) kf += dir;
    const double full = depthEdge(fr, side, u_saddle, beyond(coarse_u_[kf] + dir * step_c), g_star, depth);
    // The deeper one's virtual penetration spills over the ridge once the ridge is below its level; the strips
    // beyond it join by `reached`, from 0 there to 1 where the ridge meets the shallower bottom (the lobes'
    // annihilation), so that the window does not jump across the lobe as the ridge passes the level.
    const double g_deep = std::min(g_star, g_nb);
    const double g_level = g_deep + std::max(settings_.kp.reduction, 0.5) * (-g_deep) * 1.02 + 1e-9;
    const double reached = g_shallow < g_level ? smoothstep((g_level - g_saddle) / (g_level - g_shallow)) : 0.0;
    strips = cut + merge * deeper * reached * (full - u_saddle);
  }
  return {strips, cut, 1.0 - merge * (1.0 - deeper)};
}

void WheelsetContact::addPatch(const Frame& fr, int side, int k0, const ContactWorkspace& ws,
                               std::array<PatchWindow, kMaxPatches>& windows, WheelResult& out) const {
  const double u0 = coarse_u_[k0];
  bool inside = false;
  for (int w = 0; w < out.count; ++w) inside |= (u0 >= windows[w].first && u0 <= windows[w].second);
  if (inside) return;
  double u_star = u0;
  const double g_star = deepestPoint(fr, side, k0, ws, u_star);
  if (!(g_star < 0.0)) return;
  // Window: where the separation above the minimum stays below the virtual penetration (vertical gaps
  // times the same cos(contact angle) on both sides of the test), bounded by the saddle toward a
  // neighbouring minimum (each minimum is its own patch; lobes do not merge). Edges located on the exact
  // gap by bisection, so narrow flange patches are not cut by the coarse sampling.
  const double eps = settings_.kp.reduction;
  const double depth = std::max(eps, 0.5) * (-g_star) * 1.02 + 1e-9;
  const WindowEdge lower = windowEdge(fr, side, k0, ws, u_star, g_star, depth, -1);
  const WindowEdge upper = windowEdge(fr, side, k0, ws, u_star, g_star, depth, +1);
  const double ua = lower.strips, ub = upper.strips;
  const double load_scale = lower.load_scale * upper.load_scale;
  if (!(load_scale > 0.0)) return;
  const int ns = settings_.strips;
  const double du = (ub - ua) / ns;
  if (!(du > 0.0)) return;
  std::array<Locus, kMaxStrips> fine;
  for (int j = 0; j < ns; ++j) fine[j] = locus(fr, side, ua + (j + 0.5) * du);
  // A second local minimum of the coarse scan may lead to the same deepest point: one patch only. (Compared as
  // points: a window's margin would also drop a separate, merging neighbour just beyond the ridge, and its load.)
  bool duplicate = false;
  for (int w = 0; w < out.count; ++w) duplicate |= std::abs(u_star - windows[w].deepest) < 1e-6;
  if (duplicate) return;
  const Locus c = locus(fr, side, u_star);
  if (!c.valid) return;
  const double slope = side * c.rail.dz;  // dZ/dY of the rail surface in the rail-plane frame
  const Vector3d nrm = Vector3d(0.0, -slope, 1.0).normalized();
  const double cos_d = nrm.z();
  const double approach = -c.gap_v * cos_d;
  if (approach <= 0.0) return;
  windows[out.count] = {lower.cut, upper.cut, u_star};
  PatchResult& pr = out.patches[out.count++];
  pr = PatchResult{};
  pr.merge_fade = load_scale;
  const Vector3d tx(1.0, 0.0, 0.0);
  const Vector3d ty = nrm.cross(tx);
  pr.contact_angle = std::atan(c.rail.dz);
  pr.rolling_radius = c.radius;
  pr.approach = approach;
  pr.wheel_lateral_curvature = c.wheel_curv;
  pr.rail_lateral_curvature = -c.rail.d2z / std::pow(1.0 + c.rail.dz * c.rail.dz, 1.5);
  pr.curvature_sum_x = 0.5 * c.cos_phi / c.radius;
  pr.curvature_sum_y = 0.5 * (pr.wheel_lateral_curvature + pr.rail_lateral_curvature);
  // Lead of the contact point ahead of its wheel circle's centre (zero without yaw; r tan(angle) sin(yaw)).
  pr.yaw_shift = c.p.x() - (fr.centre + side * (taping_y_ + u_star) * fr.e).x();
  pr.y_wheel = wheel_.file_map.toFile(u_star);
  {
    // Undo the inclination applied here to get the coordinate in the rail profile as given.
    const double zr = c.rail.z;
    const double y_src = std::cos(rail_incl_) * c.y_rail + std::sin(rail_incl_) * zr;
    pr.y_rail = rail_.file_map.toFile(y_src);
  }
  const Matrix3d A_track_plane = rotX(track_.cant);
  pr.p_track = A_track_plane * c.p;
  pr.n_track = A_track_plane * nrm;
  pr.tx_track = A_track_plane * tx;
  pr.ty_track = A_track_plane * ty;
  // Normal problem.
  if (settings_.normal == NormalMethod::Hertz) {
    double B = pr.curvature_sum_y;
    if (B < settings_.hertz_min_curvature) {
      B = settings_.hertz_min_curvature;
      pr.conformal_clamped = true;
    }
    const HertzContact h = hertzFromApproach(pr.curvature_sum_x, B, approach, settings_.material);
    hertzStrips(h, settings_.strips, pr.normal);
  } else {
    SeparationProfile sep;
    sep.count = 0;
    for (int j = 0; j < ns; ++j) {
      if (!fine[j].valid) continue;
      const Vector3d dp = fine[j].p - c.p;
      const int k = sep.count++;
      sep.s[k] = dp.dot(ty);
      sep.x_c[k] = dp.dot(tx);
      sep.h[k] = std::max(0.0, (fine[j].gap_v - c.gap_v) * cos_d);
      sep.A[k] = 0.5 * fine[j].cos_phi / fine[j].radius;
    }
    sep.ds = sep.count > 1 ? std::abs(sep.s[sep.count - 1] - sep.s[0]) / (sep.count - 1) : du;
    pr.normal = kikPiotrowskiFromApproach(sep, approach, settings_.material, settings_.kp);
  }
  if (load_scale < 1.0) rescalePressure(pr.normal, pr.normal.p_max * load_scale);
  // A penetration too shallow to leave any strip inside the virtual penetration carries nothing.
  if (!(pr.normal.normal_force > 0.0)) --out.count;
}

void WheelsetContact::interactPatches(WheelResult& out) const {
  // Solve the small system for the patches' peak pressures so that each patch's deepest point moves by its
  // own penetration.
  const double e_star = contactModulus(settings_.material);
  double Mfull[kMaxPatches][kMaxPatches];
  bool ok = true;
  for (int i = 0; i < out.count; ++i) {
    const PatchResult& pi = out.patches[i];
    ok &= pi.normal.self_influence > 0.0;
    for (int j = 0; j < out.count; ++j) {
      const PatchResult& pj = out.patches[j];
      const Vector3d d = pi.p_track - pj.p_track;
      // A patch merging into a deeper neighbour presses on the others only with its faded load.
      Mfull[i][j] = (i == j) ? pi.normal.self_influence
                             : pj.merge_fade * patchInfluenceAt(pj.normal, d.dot(pj.tx_track), d.dot(pj.ty_track),
                                                                d.dot(pj.n_track));
    }
  }
  // Active set: a patch pushed open by its neighbours' pressure (p0 <= 0) leaves the contact.
  std::array<bool, kMaxPatches> active{};
  for (int i = 0; i < out.count; ++i) active[i] = true;
  double p0[kMaxPatches] = {};
  for (int pass = 0; pass < kMaxPatches && ok; ++pass) {
    int idx[kMaxPatches], m = 0;
    for (int i = 0; i < out.count; ++i)
      if (active[i]) idx[m++] = i;
    double M[kMaxPatches][kMaxPatches + 1];
    for (int r = 0; r < m; ++r) {
      for (int c = 0; c < m; ++c) M[r][c] = Mfull[idx[r]][idx[c]];
      M[r][m] = std::numbers::pi * e_star * out.patches[idx[r]].approach;
    }
    for (int c = 0; c < m; ++c)  // Gaussian elimination (diagonally dominant: no pivoting)
      for (int r = c + 1; r < m; ++r) {
        const double f = M[r][c] / M[c][c];
        for (int k = c; k <= m; ++k) M[r][k] -= f * M[c][k];
      }
    for (int r = m - 1; r >= 0; --r) {
      double v = M[r][m];
      for (int k = r + 1; k < m; ++k) v -= M[r][k] * p0[idx[k]];
      p0[idx[r]] = v / M[r][r];
    }
    bool changed = false;
    for (int r = 0; r < m; ++r)
      if (p0[idx[r]] <= 0.0) {
        active[idx[r]] = false;
        p0[idx[r]] = 0.0;
        changed = true;
      }
    if (!changed) break;
  }
  if (!ok) return;
  int kept = 0;
  for (int i = 0; i < out.count; ++i) {
    if (!active[i]) continue;
    rescalePressure(out.patches[i].normal, p0[i] * out.patches[i].merge_fade);
    if (kept != i) out.patches[kept] = out.patches[i];
    ++kept;
  }
  out.count = kept;
}

void WheelsetContact::tangentialProblem(const Frame& fr, const WheelsetMotion& motion, ContactWorkspace& ws,
                                        WheelResult& out) const {
  const Matrix3d A_track_plane = rotX(track_.cant);
  for (int i = 0; i < out.count; ++i) {
    PatchResult& pr = out.patches[i];
    const Vector3d c_p = A_track_plane.transpose() * pr.p_track;
    const Vector3d nrm = A_track_plane.transpose() * pr.n_track;
    const Vector3d tx = A_track_plane.transpose() * pr.tx_track;
    const Vector3d ty = A_track_plane.transpose() * pr.ty_track;
    // Creepage at the contact point: (wheel - rail) velocity / V, spin = relative angular velocity . n / V.
    if (motion.speed > 0.0) {
      const Vector3d omega_w = motion.omega * fr.e + Vector3d(motion.roll_rate, 0, motion.yaw_rate);
      const Vector3d v =
          Vector3d(motion.speed, motion.lateral_velocity, motion.vertical_velocity) + omega_w.cross(c_p - fr.centre);
      pr.creepage.longitudinal = v.dot(tx) / motion.speed;
      pr.creepage.lateral = v.dot(ty) / motion.speed;
      pr.creepage.spin = omega_w.dot(nrm) / motion.speed;
    }
    if (settings_.tangential == TangentialMethod::Fastsim && motion.speed > 0.0) {
      pr.tangential = fastsim(pr.normal, pr.creepage, settings_.material, ws.fastsim);
    } else if (settings_.tangential == TangentialMethod::Linear && motion.speed > 0.0) {
      HertzContact e;
      e.a = pr.normal.a;
      e.b = pr.normal.b;
      pr.tangential.force = kalkerLinearForce(e, pr.creepage, settings_.material);
      pr.tangential.adhesion_area = pr.normal.area;
    }
    out.force_track += pr.force_track();
  }
}

void WheelsetContact::evaluate(const WheelsetPose& pose, const WheelsetMotion& motion, ContactWorkspace& ws,
                               WheelsetResult& out) const {
  out.pose = pose;
  evaluateWheel(pose, +1, 0.0, motion, ws, out.left);
  evaluateWheel(pose, -1, 0.0, motion, ws, out.right);
}

WheelsetPose WheelsetContact::rigidPose(double y, double yaw, ContactWorkspace& ws) const {
  WheelsetPose p;
  p.y = y;
  p.yaw = yaw;
  // Secant on the roll for equal vertical gaps; the vertical position then closes both.
  auto diff = [&](double roll, double& mean) {
    p.roll = roll;
    const double gl = minVerticalGap(makeFrame(p, +1, 0.0), +1, ws);
    const double gr = minVerticalGap(makeFrame(p, -1, 0.0), -1, ws);
    mean = 0.5 * (gl + gr);
    return gl - gr;
  };
  double m0 = 0, m1 = 0;
  double r0 = 0.0, d0 = diff(r0, m0);
  double r1 = -d0 / 1.5, d1 = diff(r1, m1);  // lever ~ half the contact-point distance
  for (int it = 0; it < 40 && std::abs(d1) > 1e-10; ++it) {
    if (d1 == d0) break;
    const double r2 = r1 - d1 * (r1 - r0) / (d1 - d0);
    r0 = r1;
    d0 = d1;
    r1 = r2;
    d1 = diff(r1, m1);
  }
  p.roll = r1;
  p.z -= m1;
  // Second pass: the roll axis moved with z; one more correction keeps both gaps at zero.
  for (int it = 0; it < 3; ++it) {
    double m = 0;
    diff(p.roll, m);
    p.z -= m;
  }
  return p;
}

void WheelsetContact::evaluateLoaded(const WheelsetPose& pose_in, double fz, const WheelsetMotion& motion,
                                     ContactWorkspace& ws, WheelsetResult& out) const {
  if (!(fz > 0.0)) throw std::invalid_argument("contact: wheel load fz must be positive");
  out.pose = pose_in;
  for (int side : {+1, -1}) {
    WheelResult& wr = side > 0 ? out.left : out.right;
    WheelsetPose pose = pose_in;
    // Touching position of this wheel: lowest vertical gap closed.
    const double g = minVerticalGap(makeFrame(pose, side, 0.0), side, ws);
    if (!std::isfinite(g)) throw std::runtime_error("contact: the wheel does not lie over the rail");
    pose.z -= g;
    // Vertical load from an extra drop; F^(2/3) is nearly linear in the drop (Hertz), so secant on it.
    auto load = [&](double drop) {
      evaluateWheel(pose, side, drop, motion, ws, wr);
      return wr.force_track.z();
    };
    // Safeguarded secant on F^(2/3) (nearly linear in the drop for Hertz-like patches), kept inside a
    // bracket so that patches appearing or vanishing (force jumps) cannot stall it.
    double lo = 0.0, hi = kInf;
    double d0 = 0.0, q0 = 0.0;
    double d1 = 5e-5, f1 = load(d1), q1 = std::cbrt(f1 * f1);
    const double target = std::cbrt(fz * fz);
    for (int it = 0; it < 80; ++it) {
      if (std::abs(f1 - fz) <= 1e-7 * fz || hi - lo < 1e-13) break;
      if (f1 < fz)
        lo = std::max(lo, d1);
      else
        hi = std::min(hi, d1);
      double d2 = (q1 != q0) ? d1 + (target - q1) * (d1 - d0) / (q1 - q0) : 2 * d1;
      if (!std::isfinite(hi)) {
        if (!(d2 > lo)) d2 = 2.0 * std::max(d1, 1e-6);
        d2 = std::min(d2, 4.0 * d1 + 1e-5);
      } else if (!(d2 > lo && d2 < hi) || it > 30) {
        d2 = 0.5 * (lo + hi);
      }
      d0 = d1;
      q0 = q1;
      d1 = d2;
      f1 = load(d1);
      q1 = std::cbrt(f1 * f1);
    }
    if (std::abs(f1 - fz) > 1e-3 * fz)
      throw std::runtime_error("contact: the wheel load could not be balanced (force jumps with the approach)");
    wr.vertical_shift = d1;
    if (side > 0) out.pose.z = pose.z;  // report the left wheel's touching height
  }
}

RigidContactPoint WheelsetContact::rigidContact(double y, ContactWorkspace& ws) const {
  RigidContactPoint r;
  const WheelsetPose p = rigidPose(y, 0.0, ws);
  r.y = y;
  r.roll = p.roll;
  r.z = p.z;
  for (int side : {+1, -1}) {
    const Frame f = makeFrame(p, side, 0.0);
    double u = 0;
    minVerticalGap(f, side, ws, &u);
    const Locus l = locus(f, side, u);
    const double angle = std::atan(l.rail.dz);
    if (side > 0) {
      r.r_left = l.radius;
      r.angle_left = angle;
      r.y_contact_left = l.p.y();
    } else {
      r.r_right = l.radius;
      r.angle_right = angle;
      r.y_contact_right = l.p.y();
    }
  }
  return r;
}

}  // namespace railflex::contact
