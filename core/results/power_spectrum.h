#pragma once
// Power spectral density of a uniformly sampled result channel: Welch's averaged periodogram
// (core/base/welch.h) with the segment chosen from a wanted resolution. One-sided, in unit^2/Hz, scaled so
// that the integral over frequency is the mean square of the signal (Parseval): rms = sqrt(sum psd df).
#include <span>
#include <vector>

#include "core/base/welch.h"

namespace railflex::results {

using railflex::SpectralWindow;

struct WelchSettings {
  // Wanted bin width [Hz]: the shortest power-of-two segment that reaches it (at most the signal). 0: the
  // longest power-of-two segment with at least 7 segments averaged (a quarter of the signal).
  double resolution = 0;
  SpectralWindow window = SpectralWindow::Hann;
};

struct PowerSpectrum {
  std::vector<double> frequency;  // bin centres 0 .. fs/2 [Hz]
  std::vector<double> psd;        // one-sided [unit^2/Hz]
  double df = 0;                  // bin width [Hz]
  int segment_samples = 0;
  int segments = 0;
  double rms = 0;  // sqrt of the integral of the PSD over all bins [unit]
};

// `x` sampled every `dt` seconds. Throws std::invalid_argument for fewer than 16 samples or a bad dt.
PowerSpectrum welch(std::span<const double> x, double dt, const WelchSettings& settings = {});

// The rms of the part of the signal in the band f_min <= f <= f_max (f_max <= 0: no upper limit): the square
// root of the PSD integrated over the bins whose centres lie in the band [unit]. The whole band gives `rms`.
double bandRms(const PowerSpectrum& spectrum, double f_min, double f_max);

}  // namespace railflex::results
