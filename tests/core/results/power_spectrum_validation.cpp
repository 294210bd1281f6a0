// Validation of the Welch PSD (core/results/power_spectrum.h) on signals whose spectrum is known:
// - a sum of sines A_i sin(2 pi f_i t): the PSD peaks at f_i and the power around each peak integrates to
//   A_i^2 / 2; the total rms is Parseval-consistent with the time signal;
// - white noise of variance sigma^2 sampled at fs: a flat one-sided PSD of 2 sigma^2 / fs.
// Reference: P.D. Welch (1967), and J.S. Bendat, A.G. Piersol, Random Data (4th ed., 2010), sec. 11.5.
// Tolerances: what the estimator achieves here (the Hann window's leakage into neighbouring bins is
// integrated with the peak; the noise level is averaged over 63 bins of 639 segments, a spread of 0.5 %).
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/results/power_spectrum.h"

namespace railflex::results {
namespace {

double timeRms(const std::vector<double>& x) {
  double mean = 0, square = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) square += (v - mean) * (v - mean);
  return std::sqrt(square / static_cast<double>(x.size()));
}

// Power of the bins within `half` bins of the one nearest f.
double powerAround(const PowerSpectrum& s, double f, int half) {
  const int k0 = static_cast<int>(std::lround(f / s.df));
  double p = 0;
  for (int k = std::max(0, k0 - half); k <= std::min<int>(static_cast<int>(s.psd.size()) - 1, k0 + half); ++k)
    p += s.psd[static_cast<size_t>(k)] * s.df;
  return p;
}

TEST(PowerSpectrumValidation, SumOfSinesPeaksAndPowers) {
  const double fs = 2000, duration = 4;
  const double A1 = 2.0, f1 = 50.3, A2 = 0.5, f2 = 312.7;
  std::vector<double> x(static_cast<size_t>(fs * duration));
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = 0.7 + A1 * std::sin(2 * std::numbers::pi * f1 * t) + A2 * std::sin(2 * std::numbers::pi * f2 * t + 1.0);
  }
  for (auto window : {SpectralWindow::Hann, SpectralWindow::Rectangular}) {
    const auto s = welch(x, 1 / fs, {2.0, window});
    EXPECT_LE(s.df, 2.0);
    EXPECT_GE(s.segments, 7);
    size_t peak = 1;
    for (size_t k = 1; k < s.psd.size(); ++k)
      if (s.psd[k] > s.psd[peak]) peak = k;
    EXPECT_NEAR(s.frequency[peak], f1, s.df);
    if (window == SpectralWindow::Hann) {  // the rectangular window leaks too far to integrate a peak
      EXPECT_NEAR(powerAround(s, f1, 3), A1 * A1 / 2, 0.01 * A1 * A1 / 2);
      EXPECT_NEAR(powerAround(s, f2, 3), A2 * A2 / 2, 0.01 * A2 * A2 / 2);
    }
    // Parseval: the PSD's rms equals the rms of the signal about its mean within 1 %.
    EXPECT_NEAR(s.rms, timeRms(x), 0.01 * timeRms(x));
    EXPECT_DOUBLE_EQ(bandRms(s, 0, 0), s.rms);
    if (window == SpectralWindow::Hann) {
      // A band around one sine holds that sine's rms, A / sqrt(2) (1 %: the leakage beyond 10 bins).
      EXPECT_NEAR(bandRms(s, f1 - 10 * s.df, f1 + 10 * s.df), A1 / std::sqrt(2.0), 0.01 * A1 / std::sqrt(2.0));
      EXPECT_NEAR(bandRms(s, 200, 0), A2 / std::sqrt(2.0), 0.01 * A2 / std::sqrt(2.0));  // above 200 Hz: f2 only
    }
    EXPECT_LT(s.psd[0], 1e-3 * s.psd[peak]);  // the mean is removed
  }
}

TEST(PowerSpectrumValidation, WhiteNoiseIsFlatAtTwoSigmaSquaredOverFs) {
  const double fs = 1000, sigma = 0.3;
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> x(40960);
  for (double& v : x) v = noise(random);
  const auto s = welch(x, 1 / fs, {10.0, SpectralWindow::Hann});
  const double level = 2 * sigma * sigma / fs;
  double mean = 0;
  for (size_t k = 1; k + 1 < s.psd.size(); ++k) mean += s.psd[k];
  mean /= static_cast<double>(s.psd.size() - 2);
  EXPECT_NEAR(mean, level, 0.02 * level);  // averaged over all bins
  EXPECT_NEAR(s.rms, sigma, 0.01 * sigma);
}

}  // namespace
}  // namespace railflex::results
