// Unit tests of ui/widgets/plot_layout.cpp: the plot layout file written and read back, and the errors of
// a bad one naming the field.
#include "ui/widgets/plot_layout.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/base/error.h"
#include "test_support.h"

namespace railflex {
namespace {

TEST(PlotLayout, LivesBesideTheScenario) {
  EXPECT_EQ(widgets::plotLayoutFile("/a/b/klingel.json"), std::filesystem::path("/a/b/klingel.plots.json"));
}

TEST(PlotLayout, WrittenAndReadBack) {
  widgets::PlotLayoutEntry a, b;
  a.channels = {"/wheelset1/y", "/wheelset1/yaw"};
  a.options.x_axis = "s";
  b.channels = {"/wheelset1/contact/left/fy"};
  b.options.psd = true;
  b.options.welch.resolution = 0.5;
  b.options.welch.window = results::SpectralWindow::Rectangular;
  b.options.f_min = 1;
  b.options.f_max = 40;
  const auto file = testing::scratchDir() / "s.plots.json";
  widgets::writePlotLayout(file, {a, b});
  const auto back = widgets::readPlotLayout(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].channels, a.channels);
  EXPECT_EQ(back[0].options.x_axis, "s");
  EXPECT_FALSE(back[0].options.psd);
  EXPECT_EQ(back[1].channels, b.channels);
  EXPECT_TRUE(back[1].options.psd);
  EXPECT_DOUBLE_EQ(back[1].options.welch.resolution, 0.5);
  EXPECT_EQ(back[1].options.welch.window, results::SpectralWindow::Rectangular);
  EXPECT_DOUBLE_EQ(back[1].options.f_min, 1);
  EXPECT_DOUBLE_EQ(back[1].options.f_max, 40);
}

TEST(PlotLayout, ABadFieldIsNamed) {
  const auto file = testing::scratchDir() / "bad.plots.json";
  std::ofstream(file) << R"({"format": "railflex-plot-layout", "version": 1,
                             "plots": [{"channels": ["/a"]}, {"channels": ["/b"], "psd_window": "hamming"}]})";
  try {
    widgets::readPlotLayout(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/plots/1/psd_window"), std::string::npos) << e.what();
  }
  std::ofstream(file) << R"({"format": "railflex-scenario", "version": 1, "plots": []})";
  EXPECT_THROW(widgets::readPlotLayout(file), InputError);
}

}  // namespace
}  // namespace railflex
