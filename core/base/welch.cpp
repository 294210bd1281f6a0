#include "core/base/welch.h"

#include <cmath>
#include <complex>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include <fftw3.h>

#include "core/base/fftw_planner.h"

namespace railflex {

size_t largestPowerOfTwoAtMost(size_t n) {
  size_t p = 1;
  while (p * 2 <= n) p *= 2;
  return p;
}

Periodogram welchPeriodogram(std::span<const double> x, double dx, size_t n, SpectralWindow window_kind) {
  if (!(dx > 0) || !std::isfinite(dx)) throw std::invalid_argument("the sampling interval must be > 0");
  if (n < 8 || n > x.size() || largestPowerOfTwoAtMost(n) != n)
    throw std::invalid_argument("Welch segments must be a power of two of at least 8 samples within the signal");
  std::vector<double> window(n), buffer(n);
  double w2 = 0;
  for (size_t i = 0; i < n; ++i) {
    window[i] = window_kind == SpectralWindow::Hann
                    ? 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n))
                    : 1.0;
    w2 += window[i] * window[i];
  }
  std::vector<std::complex<double>> spectrum(n / 2 + 1);
  fftw_plan plan = nullptr;
  {
    const std::lock_guard lock(fftwPlannerMutex());
    plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), buffer.data(), reinterpret_cast<fftw_complex*>(spectrum.data()),
                                FFTW_ESTIMATE);
  }
  if (!plan) throw std::runtime_error("FFTW: cannot create the FFT plan");
  Periodogram p;
  p.segment_samples = static_cast<int>(n);
  p.df = 1.0 / (static_cast<double>(n) * dx);
  p.psd.assign(n / 2 + 1, 0.0);
  for (size_t start = 0; start + n <= x.size(); start += n / 2) {
    double mean = 0;
    for (size_t i = 0; i < n; ++i) mean += x[start + i];
    mean /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) buffer[i] = (x[start + i] - mean) * window[i];
    fftw_execute(plan);
    for (size_t k = 0; k <= n / 2; ++k) p.psd[k] += std::norm(spectrum[k]);
    ++p.segments;
  }
  {
    const std::lock_guard lock(fftwPlannerMutex());
    fftw_destroy_plan(plan);
  }
  // One-sided: 2 dx |X_k|^2 / sum(w^2), the DC and Nyquist bins once.
  for (size_t k = 0; k <= n / 2; ++k) {
    const double one_sided = (k == 0 || k == n / 2) ? 1.0 : 2.0;
    p.psd[k] *= one_sided * dx / (w2 * p.segments);
  }
  return p;
}

}  // namespace railflex
