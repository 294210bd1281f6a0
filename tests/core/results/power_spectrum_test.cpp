// Segment choice and bad input of the Welch PSD (core/results/power_spectrum.h, core/base/welch.h) and of
// the sample windows of result files (core/results/result_file.h).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/base/welch.h"
#include "core/results/power_spectrum.h"
#include "core/results/result_file.h"

namespace railflex::results {
namespace {

TEST(PowerSpectrum, DefaultSegmentsAndBadInput) {
  std::vector<double> x(1601, 0.0);
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.1 * static_cast<double>(i));
  const auto s = welch(x, 0.005);
  EXPECT_EQ(s.segment_samples, 256);  // the largest power of two within a quarter of the signal
  EXPECT_GE(s.segments, 7);
  EXPECT_DOUBLE_EQ(s.df, 200.0 / 256);
  EXPECT_EQ(welch(x, 0.005, {0.1, SpectralWindow::Hann}).segment_samples, 1024);  // as fine as the signal allows
  EXPECT_THROW(welch(std::vector<double>(10, 1.0), 0.01), std::invalid_argument);
  EXPECT_THROW(welch(x, 0.0), std::invalid_argument);
}

TEST(PowerSpectrum, PeriodogramRefusesSegmentsThatAreNoPowerOfTwo) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welchPeriodogram(x, 0.01, 48), std::invalid_argument);
  EXPECT_THROW(welchPeriodogram(x, 0.01, 4), std::invalid_argument);
  EXPECT_THROW(welchPeriodogram(x, 0.01, 128), std::invalid_argument);  // longer than the signal
  EXPECT_EQ(welchPeriodogram(x, 0.01, 64).segments, 2);
}

TEST(SampleWindow, SelectsTheTimesAndRefusesUnevenSteps) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  const auto all = sampleWindow(t, -1, -1);
  EXPECT_EQ(all.first, 0u);
  EXPECT_EQ(all.last, 6u);
  const auto part = sampleWindow(t, 0.15, 0.4);
  EXPECT_EQ(part.first, 2u);
  EXPECT_EQ(part.last, 5u);
  EXPECT_NEAR(uniformStep(t, all, "r.h5"), 0.1, 1e-15);
  const std::vector<double> uneven = {0.0, 0.1, 0.25, 0.3};
  try {
    uniformStep(uneven, sampleWindow(uneven, -1, -1), "r.h5");
    ADD_FAILURE() << "uneven steps passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not uniform"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("r.h5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace railflex::results
