#include "core/contact/kik_piotrowski.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace railflex::contact {

double ellipticKMinusE(double kp) {
  // AGM: K = pi / (2 a_inf), E = K (1 - sum 2^(n-1) c_n^2), c_0 = k (Abramowitz & Stegun 17.6).
  const double k2 = 1.0 - kp * kp;
  double a = 1.0, b = kp, sum = 0.5 * k2, pow2 = 0.5;
  for (int i = 0; i < 30 && std::abs(a - b) > 1e-15 * a; ++i) {
    const double c = 0.5 * (a - b);
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
    pow2 *= 2.0;
    sum += pow2 * c * c;
  }
  const double K = std::numbers::pi / (2.0 * a);
  return K * sum;  // K - E = K * sum
}

namespace {

// K(k) - E(k) from the complementary parameter m1 = k'^2 by the polynomial approximations of
// Abramowitz & Stegun 17.3.34 and 17.3.36 (|error| <= 2e-8 each); one logarithm instead of an AGM loop.
double fastKMinusE(double kp) {
  const double m1 = std::max(kp * kp, 1e-300);
  const double L = std::log(1.0 / m1);
  const double K =
      (1.38629436112 + m1 * (0.09666344259 + m1 * (0.03590092383 + m1 * (0.03742563713 + m1 * 0.01451196212)))) +
      (0.5 + m1 * (0.12498593597 + m1 * (0.06880248576 + m1 * (0.03328355346 + m1 * 0.00441787012)))) * L;
  const double E = (1.0 + m1 * (0.44325141463 + m1 * (0.06260601220 + m1 * (0.04757383546 + m1 * 0.01736506451)))) +
                   (m1 * (0.24998368310 + m1 * (0.09200180037 + m1 * (0.04069697526 + m1 * 0.00526449639)))) * L;
  return K - E;
}

// Integral over s in [s0, s1] (not containing 0 in its interior) of (1/L) I(s), I(s) = integral over x of
// sqrt(L^2 - x^2) / sqrt(x^2 + s^2) = 2 sqrt(L^2 + s^2) (K(k) - E(k)), k^2 = L^2 / (L^2 + s^2).
double stripInfluence(double L, double s0, double s1) {
  auto f = [L](double s) {
    const double q = std::sqrt(L * L + s * s);
    return 2.0 * q / L * fastKMinusE(std::abs(s) / q);
  };
  const double lo = std::min(std::abs(s0), std::abs(s1)), hi = std::max(std::abs(s0), std::abs(s1));
  const double width = hi - lo;
  const double midpoint = lo > 2.0 * width ? width * f(0.5 * (lo + hi)) : 0.0;
  if (lo >= 3.0 * width) return midpoint;  // smooth far from s = 0: the midpoint rule
  // Near the singular point s = 0 (log singularity): the leading term 2 (ln(4L/s) - 1) exactly, the smooth
  // remainder by 3-point Gauss. Between 2 and 3 strip widths from s = 0 the two rules are blended smoothly:
  // a switch from one to the other made the load jump by 3e-4 of itself as the strips slid past the deepest
  // point, which stalls the implicit wheel-rail solves.
  auto sing = [L](double h) { return h > 0 ? 2.0 * h * std::log(4.0 * L / h) : 0.0; };  // int_0^h 2(ln(4L/s)-1)
  double total = sing(hi) - sing(lo);
  const double g[3] = {-0.7745966692414834, 0.0, 0.7745966692414834}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  for (int i = 0; i < 3; ++i) {
    const double s = 0.5 * (lo + hi) + 0.5 * width * g[i];
    total += 0.5 * width * w[i] * (f(s) - 2.0 * (std::log(4.0 * L / s) - 1.0));
  }
  if (lo <= 2.0 * width) return total;
  const double x = lo / width - 2.0, blend = x * x * (3.0 - 2.0 * x);
  return (1.0 - blend) * total + blend * midpoint;
}

}  // namespace

double ellipticKMinusEFast(double kp) {
  return fastKMinusE(kp);
}

NormalPatch kikPiotrowskiFromApproach(const SeparationProfile& sep, double approach, const ElasticMaterial& m,
                                      const KikPiotrowskiSettings& settings) {
  NormalPatch out;
  out.approach = std::max(approach, 0.0);
  if (out.approach <= 0.0 || sep.count == 0) return out;
  const double d0 = settings.reduction * out.approach;  // virtual penetration
  const double e_star = contactModulus(m);
  double influence = 0.0, load_per_p0 = 0.0, area = 0.0, l_max = 0.0;
  int first = -1, last = -1;  // the outermost strips inside the virtual penetration
  PatchStrips& st = out.strips;
  st.count = 0;
  for (int j = 0; j < sep.count && st.count < kMaxStrips; ++j) {
    const double f0 = d0 - sep.h[j];
    if (f0 <= 0.0 || sep.A[j] <= 0.0) continue;
    if (first < 0) first = j;
    last = j;
    const double L = std::sqrt(f0 / sep.A[j]);
    const double w = std::sqrt(f0 / d0);  // pressure factor of the strip
    double s0 = sep.s[j] - 0.5 * sep.ds, s1 = sep.s[j] + 0.5 * sep.ds;
    double infl = 0.0;
    if (s0 < 0.0 && s1 > 0.0)
      infl = stripInfluence(L, 0.0, -s0) + stripInfluence(L, 0.0, s1);
    else
      infl = stripInfluence(L, s0, s1);
    influence += w * infl;
    load_per_p0 += w * 0.5 * std::numbers::pi * L * sep.ds;
    area += 2.0 * L * sep.ds;
    l_max = std::max(l_max, L);
    const int k = st.count++;
    st.s[k] = sep.s[j];
    st.ds[k] = sep.ds;
    st.x_c[k] = sep.x_c[j];
    st.half_length[k] = L;
    st.p_peak[k] = w;  // scaled by p0 below
  }
  if (st.count == 0 || influence <= 0.0) return out;
  const double p0 = std::numbers::pi * e_star * out.approach / influence;
  for (int k = 0; k < st.count; ++k) st.p_peak[k] *= p0;
  out.p_max = p0;
  out.self_influence = influence;
  out.normal_force = p0 * load_per_p0;
  out.area = area;
  // Equivalent ellipse: same area and the same length-to-width ratio. The width runs between the points
  // where the virtual penetration meets the separation, interpolated between strip centres, so that it does
  // not jump by a strip as a strip enters or leaves (that jump reached FASTSIM through a/b and stalled the
  // implicit wheel-rail solves).
  // (Distance of the edge beyond strip j's centre; strips may run either way in s.)
  auto edge = [&](int j, int dir) {
    const double f_in = d0 - sep.h[j];
    const int k = j + dir;
    double f_out, reach = 1.0;  // to the next strip's centre
    if (k >= 0 && k < sep.count) {
      f_out = d0 - sep.h[k];
    } else {
      const int inner = j - dir;  // beyond the window's end (half a strip away): extrapolate linearly
      f_out = (inner >= 0 && inner < sep.count) ? 2.0 * f_in - (d0 - sep.h[inner]) : -f_in;
      reach = 0.5;
    }
    const double t = f_out < 0.0 ? std::min(f_in / (f_in - f_out), reach) : reach;
    return t * sep.ds;
  };
  // Over each run of strips inside the virtual penetration: an island of it that appears beyond a gap (a lobe
  // the window reaches over a ridge, "Merging lobes" in docs/contact.md) then adds its width from zero instead
  // of stretching the width over the gap at once.
  auto inside = [&](int j) { return d0 - sep.h[j] > 0.0 && sep.A[j] > 0.0; };
  double width = 0.0;
  for (int a = first; a <= last; ++a) {
    if (!inside(a)) continue;
    int b = a;
    while (b + 1 <= last && inside(b + 1)) ++b;
    width += std::abs(sep.s[b] - sep.s[a]) + edge(b, +1) + edge(a, -1);
    a = b;
  }
  const double half_width = 0.5 * width;
  const double ratio = l_max / half_width;
  out.a = std::sqrt(area * ratio / std::numbers::pi);
  out.b = out.a / ratio;
  return out;
}

double patchInfluenceAt(const NormalPatch& patch, double dx, double ds, double dn) {
  if (patch.p_max <= 0.0) return 0.0;
  const PatchStrips& st = patch.strips;
  double total = 0.0;
  for (int k = 0; k < st.count; ++k) {
    const double L = st.half_length[k];
    if (L <= 0.0) continue;
    const double off_x = st.x_c[k] - dx, off_s = st.s[k] - ds;
    const double d2 = off_s * off_s + dn * dn;
    // Strip at lateral distance sqrt(d2), offset off_x along x: the analytic x-integral (off_x is small
    // against the distance for a point outside the patch and is added to the distance).
    const double d = std::sqrt(d2 + off_x * off_x);
    // Far field: int sqrt(L^2 - x^2) dx / d = (pi L^2 / 2) / d, relative error ~ L^2 / (8 d^2) < 1e-3 beyond
    // 10 L; blended smoothly into the exact strip over 10 L ... 14 L so that the patches' interaction has no
    // jump where a strip changes rule.
    const double far = 0.5 * std::numbers::pi * L * L / d;
    const double w = std::clamp((d / L - 10.0) / 4.0, 0.0, 1.0);
    double strip = far;
    if (w < 1.0) {
      const double q = std::sqrt(L * L + d * d);
      const double blend = w * w * (3.0 - 2.0 * w);
      strip = (1.0 - blend) * 2.0 * q * fastKMinusE(d / q) + blend * far;
    }
    total += (st.p_peak[k] / patch.p_max) * strip / L * st.ds[k];
  }
  return total;
}

void rescalePressure(NormalPatch& patch, double p0) {
  if (patch.p_max <= 0.0) return;
  const double f = std::max(p0, 0.0) / patch.p_max;
  for (int k = 0; k < patch.strips.count; ++k) patch.strips.p_peak[k] *= f;
  patch.normal_force *= f;
  patch.p_max *= f;
}

double patchPressure(const NormalPatch& patch, double x, double s) {
  const PatchStrips& st = patch.strips;
  for (int k = 0; k < st.count; ++k) {
    if (std::abs(s - st.s[k]) <= 0.5 * st.ds[k]) {
      const double u = (x - st.x_c[k]) / st.half_length[k];
      return std::abs(u) < 1.0 ? st.p_peak[k] * std::sqrt(1.0 - u * u) : 0.0;
    }
  }
  return 0.0;
}

}  // namespace railflex::contact
