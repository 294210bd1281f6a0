// Display units, min/max decimation and the run list of a scenario (core/results/result_display.h).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "core/results/result_display.h"

namespace railflex::results {
namespace {

TEST(ResultDisplay, DisplayUnits) {
  EXPECT_EQ(displayUnit("m").unit, "mm");
  EXPECT_DOUBLE_EQ(displayUnit("m").scale, 1e3);
  EXPECT_EQ(displayUnit("N").unit, "kN");
  EXPECT_DOUBLE_EQ(displayUnit("Pa").scale, 1e-6);
  EXPECT_EQ(displayUnit("m/s^2").unit, "m/s^2");
  EXPECT_DOUBLE_EQ(displayUnit("m/s^2").scale, 1.0);
}

TEST(ResultDisplay, SiUnitsShowTheFileValuesAsTheyAre) {
  for (const char* unit : {"m", "N", "N m", "Pa", "rad", "m/s^2"}) {
    EXPECT_EQ(displayUnit(unit, UnitSystem::SI).unit, unit);
    EXPECT_DOUBLE_EQ(displayUnit(unit, UnitSystem::SI).scale, 1.0) << unit;
  }
  EXPECT_EQ(displayUnit("N m", UnitSystem::Engineering).unit, "kN m");
  EXPECT_DOUBLE_EQ(displayUnit("rad", UnitSystem::Engineering).scale, 1e3);
}

TEST(ResultDisplay, DecimationKeepsEveryPeakAndBothEnds) {
  const size_t n = 100000;
  std::vector<double> x(n), y(n);
  for (size_t i = 0; i < n; ++i) {
    x[i] = 1e-4 * static_cast<double>(i);
    y[i] = std::sin(0.01 * static_cast<double>(i));
  }
  y[54321] = 7.0;  // a one-sample spike
  y[12345] = -5.0;
  std::vector<double> xd, yd;
  decimateMinMax(x, y, 2000, xd, yd);
  ASSERT_EQ(xd.size(), yd.size());
  EXPECT_LE(xd.size(), 2000u);
  EXPECT_GE(xd.size(), 1900u);
  EXPECT_DOUBLE_EQ(xd.front(), x.front());
  EXPECT_DOUBLE_EQ(xd.back(), x.back());
  EXPECT_DOUBLE_EQ(*std::max_element(yd.begin(), yd.end()), 7.0);
  EXPECT_DOUBLE_EQ(*std::min_element(yd.begin(), yd.end()), -5.0);
  for (size_t i = 1; i < xd.size(); ++i) EXPECT_LT(xd[i - 1], xd[i]);
  decimateMinMax(std::span(x).first(500), std::span(y).first(500), 2000, xd, yd);  // short: copied
  EXPECT_EQ(xd.size(), 500u);
  EXPECT_DOUBLE_EQ(yd[499], y[499]);
}

TEST(ResultDisplay, RunFolderAndRunListOfAScenario) {
  const auto dir = std::filesystem::temp_directory_path() / "railflex-result-display-test";
  std::filesystem::remove_all(dir);
  const auto scenario = dir / "bogie.json";
  EXPECT_EQ(runFolder(scenario, "20260101-120000"), dir / "results" / "bogie-20260101-120000");
  EXPECT_TRUE(listRuns(scenario, "results.h5").empty());  // no results folder yet
  for (const char* stamp : {"20260101-120000", "20260102-090000"}) {
    std::filesystem::create_directories(runFolder(scenario, stamp));
    std::ofstream(runFolder(scenario, stamp) / "results.h5") << "not hdf5";
  }
  std::filesystem::create_directories(dir / "results" / "other-20260103-000000");  // another scenario's
  std::ofstream(dir / "results" / "other-20260103-000000" / "results.h5") << "x";
  const auto runs = listRuns(scenario, "results.h5");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].folder, "bogie-20260102-090000");  // newest first
  EXPECT_EQ(runs[0].status.rfind("unreadable: ", 0), 0u) << runs[0].status;
  EXPECT_EQ(listRuns(scenario, "results.h5", 1).size(), 1u);
  EXPECT_EQ(listRuns(dir / "elsewhere" / "bogie.json", "results.h5", 20, dir / "results").size(), 2u);  // another root
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railflex::results
