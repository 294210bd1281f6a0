#pragma once
// Welch's averaged periodogram of a uniformly sampled signal, the one estimator behind the result PSDs
// (core/results/power_spectrum.h) and the irregularity check (core/track/spectrum.h): segments of n samples
// (a power of two) with 50 % overlap, each with its mean removed and windowed, FFT (FFTW), averaged.
// One-sided, per unit of the sampling coordinate's frequency (Hz for time, cycles/m for distance), scaled
// so that sum(psd) df is the mean square (Parseval). Reference: P.D. Welch, IEEE Trans. Audio
// Electroacoust. 15 (1967) 70-73.
#include <cstddef>
#include <span>
#include <vector>

namespace railflex {

enum class SpectralWindow { Hann, Rectangular };

struct Periodogram {
  std::vector<double> psd;  // bins k = 0 .. n/2 at frequency k df
  double df = 0;            // 1 / (n dx)
  int segment_samples = 0;  // n
  int segments = 0;
};

// `x` sampled every `dx`; `n` a power of two with 8 <= n <= x.size(). Throws std::invalid_argument otherwise.
Periodogram welchPeriodogram(std::span<const double> x, double dx, size_t n,
                             SpectralWindow window = SpectralWindow::Hann);

// The largest power of two that is at most `n` (1 for n < 2).
size_t largestPowerOfTwoAtMost(size_t n);

}  // namespace railflex
