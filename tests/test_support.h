#pragma once
// Helpers shared by tests: paths of the source tree, a scratch folder per test, running commands.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace railflex::testing {

inline std::filesystem::path sourceDir() {
  return RAILFLEX_SOURCE_DIR;
}
inline std::filesystem::path sharedDir() {
  return RAILFLEX_SHARED_DIR;
}
inline std::filesystem::path binaryDir() {
  return RAILFLEX_BINARY_DIR;
}
inline std::filesystem::path exampleScenario() {
  return sourceDir() / "examples" / "wheelset-klingel.json";
}

// Wheelset geometries that scenarios name are reduced into the build tree's cache, not the user's (an
// inline variable: set once per test program, before any test runs; an explicit setting wins).
inline const bool kTestReductionCache = [] {
  ::setenv("RAILFLEX_CACHE_DIR", (binaryDir() / "test-scratch" / "reduction-cache").c_str(), 0);
  return true;
}();

// An empty folder named after the running test, under the build tree.
inline std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = binaryDir() / "test-scratch" / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace railflex::testing
