// The chart of `railflex plot` (ui/scene/channel_chart.h): a time series and a spectrum on log-log axes,
// against baselines (a missing baseline fails and writes the candidate, tests/ui/image_compare.h).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/results/power_spectrum.h"
#include "ui/image_compare.h"
#include "ui/scene/channel_chart.h"
#include "ui/scene/snapshot.h"

namespace railflex {
namespace {

std::vector<double> sines(size_t n, double fs) {
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = 2.0 * std::sin(2 * std::numbers::pi * 50 * t) + 0.5 * std::sin(2 * std::numbers::pi * 310 * t);
  }
  return x;
}

TEST(ChannelChartRender, TimeSeriesAndSpectrumMatchBaselines) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const double fs = 2000;
  const auto x = sines(4000, fs);
  scene::ChartCurve series{"signal [m]", {}, x};
  for (size_t i = 0; i < x.size(); ++i) series.x.push_back(static_cast<double>(i) / fs);
  series.x.resize(200), series.y.resize(200);  // 0.1 s
  scene::ChannelChart chart;
  chart.show({"Two sines", "time t [s]", "value [m]", false, false, {series}});
  EXPECT_TRUE(test::checkAgainstBaseline(scene::renderImage(chart.renderer(), 800, 450), "chart_time_series").empty());

  const auto s = results::welch(x, 1 / fs, {5.0, results::SpectralWindow::Hann});
  chart.show({"Power spectral density",
              "frequency f [Hz]",
              "PSD [m^2/Hz]",
              true,
              true,
              {{"signal [m], rms 1.46", s.frequency, s.psd}}});
  const std::string problem =
      test::checkAgainstBaseline(scene::renderImage(chart.renderer(), 800, 450), "chart_psd_loglog");
  EXPECT_TRUE(problem.empty()) << problem;
}

}  // namespace
}  // namespace railflex
