#include "core/track/spectrum.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include <fftw3.h>

#include "core/track/fftw_planner.h"
#include "core/track/psd.h"

namespace railflex::track {

Spectrum welchPsd(const std::vector<double>& x, double ds, size_t segment) {
  size_t n = 1;
  while (n * 2 <= std::min(segment, x.size())) n *= 2;
  if (n < 8) throw std::invalid_argument("welchPsd: need at least 8 samples");
  std::vector<double> window(n), buffer(n);
  double w2 = 0;
  for (size_t i = 0; i < n; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
    w2 += window[i] * window[i];
  }
  std::vector<std::complex<double>> out(n / 2 + 1);
  fftw_plan plan = nullptr;
  {
    const std::lock_guard lock(fftwPlannerMutex());
    plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), buffer.data(), reinterpret_cast<fftw_complex*>(out.data()),
                                FFTW_ESTIMATE);
  }
  if (!plan) throw std::runtime_error("FFTW: cannot create the FFT plan");
  Spectrum sp;
  sp.psd.assign(n / 2 + 1, 0.0);
  const size_t hop = n / 2;
  for (size_t start = 0; start + n <= x.size(); start += hop) {
    double mean = 0;
    for (size_t i = 0; i < n; ++i) mean += x[start + i];
    mean /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) buffer[i] = (x[start + i] - mean) * window[i];
    fftw_execute(plan);
    for (size_t k = 0; k <= n / 2; ++k) sp.psd[k] += std::norm(out[k]);
    ++sp.segments;
  }
  {
    const std::lock_guard lock(fftwPlannerMutex());
    fftw_destroy_plan(plan);
  }
  // One-sided PSD per cycle/m is 2 ds |X|^2 / sum(w^2); per rad/m divide by 2 pi.
  sp.domega = 2 * std::numbers::pi / (static_cast<double>(n) * ds);
  sp.omega.resize(n / 2 + 1);
  for (size_t k = 0; k <= n / 2; ++k) {
    const double one_sided = (k == 0 || k == n / 2) ? 1.0 : 2.0;
    sp.psd[k] *= one_sided * ds / (w2 * sp.segments) / (2 * std::numbers::pi);
    sp.omega[k] = static_cast<double>(k) * sp.domega;
  }
  return sp;
}

std::vector<BandRms> octaveBandRms(const Spectrum& sp, const IrregularityPsd& target, Channel channel,
                                   double wavelength_min, double wavelength_max) {
  std::vector<BandRms> bands;
  for (double lo = wavelength_min; lo < wavelength_max * (1 - 1e-12); lo *= 2) {
    BandRms b;
    b.wavelength_lo = lo;
    b.wavelength_hi = std::min(2 * lo, wavelength_max);
    const double W_lo = 2 * std::numbers::pi / b.wavelength_hi, W_hi = 2 * std::numbers::pi / b.wavelength_lo;
    // Signal: each bin carries S dOmega over [Omega_k - dOmega/2, Omega_k + dOmega/2]; bins straddling a
    // band edge count with the fraction inside, so bands need not align with the bins.
    double var = 0;
    for (size_t k = 1; k < sp.omega.size(); ++k) {
      const double inside =
          std::min(W_hi, sp.omega[k] + 0.5 * sp.domega) - std::max(W_lo, sp.omega[k] - 0.5 * sp.domega);
      if (inside > 0) var += sp.psd[k] * inside;
    }
    b.rms_signal = std::sqrt(var);
    b.rms_target = std::sqrt(target.bandVariance(channel, W_lo, W_hi));
    bands.push_back(b);
  }
  return bands;
}

}  // namespace railflex::track
