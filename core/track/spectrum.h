#pragma once
// Spectral check of sampled irregularities: Welch's averaged periodogram (core/base/welch.h, Hann window)
// as a one-sided PSD in m^2/(rad/m), and the RMS in wavelength bands against a target PSD.
#include <cstddef>
#include <vector>

namespace railflex::track {

class IrregularityPsd;
enum class Channel;

struct Spectrum {
  std::vector<double> omega;  // [rad/m]
  std::vector<double> psd;    // one-sided [m^2/(rad/m)]
  double domega = 0;          // bin width [rad/m]
  int segments = 0;           // segments averaged
};

// `segment`: samples per segment (rounded down to a power of two, at most the signal length).
Spectrum welchPsd(const std::vector<double>& x, double ds, size_t segment);

struct BandRms {
  double wavelength_lo = 0, wavelength_hi = 0;  // [m]
  double rms_signal = 0;                        // from the Welch PSD of the signal [m]
  double rms_target = 0;                        // sqrt of the integral of the target PSD [m]
};

// RMS in octave bands of wavelength from wavelength_min upwards (last band ends at wavelength_max).
std::vector<BandRms> octaveBandRms(const Spectrum& spectrum, const IrregularityPsd& target, Channel channel,
                                   double wavelength_min, double wavelength_max);

}  // namespace railflex::track
