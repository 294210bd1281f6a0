#include "core/track/irregularity.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>

#include <fftw3.h>
#include <fmt/format.h>

#include "core/base/error.h"
#include "core/base/fftw_planner.h"
#include "core/track/csv_table.h"

namespace railflex::track {

namespace {

// At most this many resampled points per channel of measured irregularities (4 channels: 320 MB):
// 1000 km at 0.1 m.
constexpr double kMaxResampledPoints = 1e7;

size_t nextPowerOfTwo(size_t n) {
  size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// Inverse real FFT of a half spectrum X[0..N/2] into N samples: x_j = sum_k X_k e^{2 pi i j k / N} + c.c.
std::vector<double> inverseRealFft(std::vector<std::complex<double>> half, size_t n) {
  std::vector<double> out(n);
  fftw_plan plan = nullptr;
  {
    const std::lock_guard lock(fftwPlannerMutex());
    plan = fftw_plan_dft_c2r_1d(static_cast<int>(n), reinterpret_cast<fftw_complex*>(half.data()), out.data(),
                                FFTW_ESTIMATE);
  }
  if (!plan) throw std::runtime_error("FFTW: cannot create the inverse FFT plan");
  fftw_execute(plan);
  const std::lock_guard lock(fftwPlannerMutex());
  fftw_destroy_plan(plan);
  return out;
}
}  // namespace

Irregularities Irregularities::synthesize(const IrregularityPsd& psd, SynthesisBand band, double length, double ds,
                                          std::uint64_t seed, double scale) {
  if (!(ds > 0) || !(length > 0) || !(band.wavelength_min < band.wavelength_max) || band.wavelength_min < 2 * ds)
    throw std::invalid_argument("irregularity synthesis: need 0 < 2 ds <= wavelength_min < wavelength_max");
  Irregularities r;
  r.ds_ = ds;
  const size_t needed = static_cast<size_t>(std::ceil(length / ds)) + 1;
  // The signal is periodic over N ds; the period covers the route and at least 4 longest wavelengths, so
  // the band holds many components even for short routes.
  const size_t n = nextPowerOfTwo(std::max(needed, static_cast<size_t>(std::ceil(4 * band.wavelength_max / ds))));
  const double dW = 2 * std::numbers::pi / (static_cast<double>(n) * ds);
  const double W_lo = 2 * std::numbers::pi / band.wavelength_max;
  const double W_hi = 2 * std::numbers::pi / band.wavelength_min;
  for (const auto c : kChannels) {
    std::mt19937_64 rng(seed ^ (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(c) + 1)));
    std::vector<std::complex<double>> half(n / 2 + 1);
    for (size_t k = 1; k < n / 2; ++k) {
      // Draw a phase for every k so each component keeps its phase when the band changes.
      const double phase = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2 * std::numbers::pi;
      const double W = static_cast<double>(k) * dW;
      if (W < W_lo || W > W_hi) continue;
      const double amplitude = scale * std::sqrt(2.0 * psd(c, W) * dW);
      half[k] = 0.5 * amplitude * std::polar(1.0, phase);
    }
    auto x = inverseRealFft(std::move(half), n);
    x.resize(needed);
    r.samples_[static_cast<size_t>(c)] = std::move(x);
  }
  return r;
}

Irregularities Irregularities::fromCsv(const std::string& file, double scale) {
  static const std::vector<std::string> rail = {"vertical_left", "vertical_right", "lateral_left", "lateral_right"};
  static const std::vector<std::string> primary = {"vertical", "alignment", "cross_level", "gauge"};
  std::vector<std::string> allowed = {"s"};
  allowed.insert(allowed.end(), rail.begin(), rail.end());
  allowed.insert(allowed.end(), primary.begin(), primary.end());
  const auto t = readCsvTable(file, {"s"}, allowed);
  requireIncreasing(t, "s");
  if (t.rows() < 2) throw InputError(file, "line 2", "measured irregularities need at least two rows");
  const auto pairCheck = [&](const std::string& a, const std::string& b, const std::string& p, const std::string& q) {
    if ((t.has(a) || t.has(b)) && (t.has(p) || t.has(q)))
      throw InputError(file, "line 1",
                       fmt::format("give either rail-wise columns ({}, {}) or {} / {}, not both", a, b, p, q));
    if (t.has(a) != t.has(b)) throw InputError(file, "line 1", fmt::format("columns {} and {} come together", a, b));
  };
  pairCheck("vertical_left", "vertical_right", "vertical", "cross_level");
  pairCheck("lateral_left", "lateral_right", "alignment", "gauge");
  const auto& s = t.column("s");
  const size_t rows = t.rows();
  std::array<std::vector<double>, 4> raw;
  for (auto& v : raw) v.assign(rows, 0.0);
  for (size_t i = 0; i < rows; ++i) {
    const auto get = [&](const std::string& name) { return t.has(name) ? t.column(name)[i] : 0.0; };
    if (t.has("vertical_left")) {
      raw[0][i] = 0.5 * (get("vertical_left") + get("vertical_right"));
      raw[2][i] = get("vertical_left") - get("vertical_right");
    } else {
      raw[0][i] = get("vertical");
      raw[2][i] = get("cross_level");
    }
    if (t.has("lateral_left")) {
      raw[1][i] = 0.5 * (get("lateral_left") + get("lateral_right"));
      raw[3][i] = get("lateral_left") - get("lateral_right");
    } else {
      raw[1][i] = get("alignment");
      raw[3][i] = get("gauge");
    }
  }
  double min_step = s.back() - s.front();
  size_t min_row = 1;
  for (size_t i = 1; i < rows; ++i)
    if (s[i] - s[i - 1] < min_step) {
      min_step = s[i] - s[i - 1];
      min_row = i;
    }
  Irregularities r;
  r.s0_ = s.front();
  r.ds_ = std::max(min_step, 1e-3);
  // The grid spans the file at its smallest spacing: one close pair of rows in a long file would ask for
  // more samples than memory holds (1000 km at 1 mm: 1e9 per channel), so that is refused up front.
  const double points = std::floor((s.back() - s.front()) / r.ds_ + 1e-9) + 1;
  if (!(points <= kMaxResampledPoints))
    throw InputError(
        file, fmt::format("line {}", t.lines[min_row]),
        fmt::format("the rows span {:g} m at a smallest spacing of {:g} m (here): {:.3g} resampled points, "
                    "more than {:g}; give the data at a uniform spacing or split the file",
                    s.back() - s.front(), r.ds_, points, kMaxResampledPoints));
  const auto n = static_cast<size_t>(points);
  for (size_t c = 0; c < 4; ++c) {
    auto& out = r.samples_[c];
    out.resize(n);
    size_t j = 0;
    for (size_t k = 0; k < n; ++k) {
      const double sk = std::min(s.front() + static_cast<double>(k) * r.ds_, s.back());
      while (j + 2 < rows && s[j + 1] < sk) ++j;
      const double f = (sk - s[j]) / (s[j + 1] - s[j]);
      out[k] = scale * (raw[c][j] + f * (raw[c][j + 1] - raw[c][j]));
    }
  }
  return r;
}

IrregularityPoint Irregularities::evaluate(double s) const {
  IrregularityPoint p;
  if (empty()) return p;
  const auto& first = samples_[0];
  const double u = std::clamp((s - s0_) / ds_, 0.0, static_cast<double>(first.size() - 1));
  const auto n = static_cast<long>(first.size());
  const long i = std::min(static_cast<long>(u), n - 2 < 0 ? 0 : n - 2);
  const double t = u - static_cast<double>(i);
  for (size_t c = 0; c < 4; ++c) {
    const auto& x = samples_[c];
    if (n < 2) {
      p.value[c] = x[0];
      continue;
    }
    const auto at = [&](long k) { return x[static_cast<size_t>(std::clamp(k, 0L, n - 1))]; };
    // Catmull-Rom cubic Hermite: C1, exact for quadratics, tangent from the neighbouring samples.
    const double p0 = at(i), p1 = at(i + 1);
    const double m0 = 0.5 * (p1 - at(i - 1)), m1 = 0.5 * (at(i + 2) - p0);
    const double t2 = t * t, t3 = t2 * t;
    p.value[c] = (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
    p.slope[c] =
        ((6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p1 + (3 * t2 - 2 * t) * m1) / ds_;
  }
  return p;
}

}  // namespace railflex::track
