#include "core/results/power_spectrum.h"

#include <cmath>
#include <stdexcept>

namespace railflex::results {

PowerSpectrum welch(std::span<const double> x, double dt, const WelchSettings& settings) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("the sampling interval must be > 0");
  if (x.size() < 16) throw std::invalid_argument("a PSD needs at least 16 samples");
  const double fs = 1.0 / dt;
  size_t n = std::max<size_t>(16, largestPowerOfTwoAtMost(x.size() / 4));
  if (settings.resolution > 0) {
    n = 16;
    while (fs / static_cast<double>(n) > settings.resolution && n * 2 <= x.size()) n *= 2;
  }
  auto p = welchPeriodogram(x, dt, n, settings.window);
  PowerSpectrum out;
  out.psd = std::move(p.psd);
  out.df = p.df;
  out.segment_samples = p.segment_samples;
  out.segments = p.segments;
  out.frequency.resize(out.psd.size());
  double integral = 0;
  for (size_t k = 0; k < out.psd.size(); ++k) {
    out.frequency[k] = static_cast<double>(k) * out.df;
    integral += out.psd[k] * out.df;
  }
  out.rms = std::sqrt(integral);
  return out;
}

double bandRms(const PowerSpectrum& spectrum, double f_min, double f_max) {
  double integral = 0;
  for (size_t k = 0; k < spectrum.psd.size(); ++k) {
    const double f = spectrum.frequency[k];
    if (f >= f_min && (f_max <= 0 || f <= f_max)) integral += spectrum.psd[k] * spectrum.df;
  }
  return std::sqrt(integral);
}

}  // namespace railflex::results
