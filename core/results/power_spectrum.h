#pragma once
// Power spectral density of a uniformly sampled result channel by Welch's averaged periodogram: segments of
// a power-of-two length with 50 % overlap, each with its mean removed and windowed (Hann by default), FFT
// (FFTW), averaged. One-sided, in unit^2/Hz, scaled so that the integral over frequency is the mean square
// of the signal (Parseval): rms = sqrt(sum psd df). Reference: P.D. Welch, "The use of fast Fourier
// transform for the estimation of power spectra", IEEE Trans. Audio Electroacoust. 15 (1967) 70-73.
#include <span>
#include <vector>

namespace railflex::results {

enum class SpectralWindow { Hann, Rectangular };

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

}  // namespace railflex::results
