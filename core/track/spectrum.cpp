#include "core/track/spectrum.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/base/welch.h"
#include "core/track/psd.h"

namespace railflex::track {

Spectrum welchPsd(const std::vector<double>& x, double ds, size_t segment) {
  const size_t n = largestPowerOfTwoAtMost(std::min(segment, x.size()));
  if (n < 8) throw std::invalid_argument("welchPsd: need at least 8 samples");
  const auto p = welchPeriodogram(x, ds, n);
  // Per cycle/m to per rad/m: divide by 2 pi.
  Spectrum sp;
  sp.segments = p.segments;
  sp.domega = 2 * std::numbers::pi * p.df;
  sp.psd.resize(p.psd.size());
  sp.omega.resize(p.psd.size());
  for (size_t k = 0; k < p.psd.size(); ++k) {
    sp.psd[k] = p.psd[k] / (2 * std::numbers::pi);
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
