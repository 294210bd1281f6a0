#include "core/results/power_spectrum.h"

#include <cmath>
#include <complex>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include <fftw3.h>

#include "core/track/fftw_planner.h"

namespace railflex::results {

namespace {
size_t largestPowerOfTwoAtMost(size_t n) {
  size_t p = 1;
  while (p * 2 <= n) p *= 2;
  return p;
}
}  // namespace

PowerSpectrum welch(std::span<const double> x, double dt, const WelchSettings& settings) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("the sampling interval must be > 0");
  if (x.size() < 16) throw std::invalid_argument("a PSD needs at least 16 samples");
  const double fs = 1.0 / dt;
  size_t n = largestPowerOfTwoAtMost(x.size() / 4);
  if (settings.resolution > 0) {
    n = 16;
    while (fs / static_cast<double>(n) > settings.resolution && n * 2 <= x.size()) n *= 2;
  }
  n = std::max<size_t>(n, 16);
  std::vector<double> window(n), buffer(n);
  double w2 = 0;
  for (size_t i = 0; i < n; ++i) {
    window[i] = settings.window == SpectralWindow::Hann
                    ? 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n))
                    : 1.0;
    w2 += window[i] * window[i];
  }
  std::vector<std::complex<double>> spectrum(n / 2 + 1);
  fftw_plan plan = nullptr;
  {
    const std::lock_guard lock(track::fftwPlannerMutex());
    plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), buffer.data(), reinterpret_cast<fftw_complex*>(spectrum.data()),
                                FFTW_ESTIMATE);
  }
  if (!plan) throw std::runtime_error("FFTW: cannot create the FFT plan");
  PowerSpectrum out;
  out.segment_samples = static_cast<int>(n);
  out.df = fs / static_cast<double>(n);
  out.psd.assign(n / 2 + 1, 0.0);
  for (size_t start = 0; start + n <= x.size(); start += n / 2) {
    double mean = 0;
    for (size_t i = 0; i < n; ++i) mean += x[start + i];
    mean /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) buffer[i] = (x[start + i] - mean) * window[i];
    fftw_execute(plan);
    for (size_t k = 0; k <= n / 2; ++k) out.psd[k] += std::norm(spectrum[k]);
    ++out.segments;
  }
  {
    const std::lock_guard lock(track::fftwPlannerMutex());
    fftw_destroy_plan(plan);
  }
  // One-sided: |X_k|^2 / (fs sum w^2), doubled but for the DC and Nyquist bins.
  double integral = 0;
  out.frequency.resize(n / 2 + 1);
  for (size_t k = 0; k <= n / 2; ++k) {
    const double side = (k == 0 || k == n / 2) ? 1.0 : 2.0;
    out.psd[k] *= side / (fs * w2 * out.segments);
    out.frequency[k] = static_cast<double>(k) * out.df;
    integral += out.psd[k] * out.df;
  }
  out.rms = std::sqrt(integral);
  return out;
}

}  // namespace railflex::results
