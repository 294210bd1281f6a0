// Hostile numbers up front (issue 15 item 3): physically absurd magnitudes in a scenario are refused by the
// check that `railflex validate` and every run make, with the field and the bound's reason, instead of being
// stopped by the run guard seconds into the run (tests/core/engine/run_guard_test.cpp).
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/vehicle_builder.h"
#include "test_support.h"

using namespace railflex;

namespace {

nlohmann::json example(const char* name) {
  return readJsonFile(railflex::testing::sourceDir() / "examples" / name);
}

// The one issue of `document`, as "location: message" ("" when it has none, all of them when several); its
// relative paths resolve in examples/.
std::string issueOf(const nlohmann::json& document) {
  std::string text;
  const auto file = railflex::testing::sourceDir() / "examples" / "case.json";
  for (const auto& i : engine::checkScenarioDocument(document, file.string()))
    text += (text.empty() ? "" : " | ") + i.location + ": " + i.message;
  return text;
}

}  // namespace

// The three cases of the issue.
TEST(PlausibleInput, TheIssuesTyposAreRefusedWithFieldAndBound) {
  auto spin = example("bogie.json");
  spin["vehicle"]["joints"][0]["initial_velocity"][5] = 9.2e18;
  EXPECT_EQ(issueOf(spin),
            "/vehicle/joints/0/initial_velocity/5: must be within +-10000 rad/s, got 9.2e+18: a 0.46 m wheel turns at "
            "435 rad/s at 200 m/s; faster spin is a typo");

  auto position = example("curve-bogie.json");
  position["vehicle"]["joints"][0]["position_parent"][0] = -9.2e18;
  EXPECT_EQ(issueOf(position).rfind("/vehicle/joints/0/position_parent/0: must be within +-1000000 m, got -9.2e+18", 0),
            0u)
      << issueOf(position);

  auto spring = example("elastic-wheelset.json");
  spring["vehicle"]["force_elements"][0]["point_a"][1] = 1e12;
  EXPECT_EQ(issueOf(spring).rfind(
                "/vehicle/force_elements/0/point_a/1: must be within +-100 m, got 1000000000000: a point of "
                "a vehicle lies within 100 m of its body",
                0),
            0u)
      << issueOf(spring);
}

TEST(PlausibleInput, OutOfRangeValuesNameTheRule) {
  const std::vector<std::tuple<std::string, nlohmann::json, std::string>> cases = {
      {"/vehicle/bodies/0/mass", -5.0, "must be >= 1e-06 kg, <= 10000000 kg, got -5"},
      {"/vehicle/bodies/0/mass", 1e9, "must be >= 1e-06 kg, <= 10000000 kg, got 1000000000: 10,000 t"},
      {"/contact/nu", 0.5, "must be >= 0, < 0.5, got 0.5"},
      {"/simulation/speed", 300.0, "must be > 0 m/s, <= 200 m/s, got 300: faster than any railway vehicle"},
      {"/simulation/max_step", 0.0, "must be > 0 s, <= 1 s, got 0"},
      {"/simulation/output_rate", 1e9, "must be > 0 Hz, <= 1000000 Hz, got 1000000000"},
      {"/vehicle/wheelsets/0/radius", 0.0, "must be > 0 m, <= 100 m, got 0"},
      {"/vehicle/wheelsets/0/initial/y", 2.0, "must be >= -0.5 m, <= 0.5 m, got 2: a wheelset 0.5 m off"},
      {"/vehicle/force_elements/0/stiffness", 1e15,
       "must be >= -1000000000000 N/m, <= 1000000000000 N/m, got 1000000000000000: 1000 times"},
  };
  for (const auto& [pointer, value, expected] : cases) {
    auto document = example("bogie.json");
    document[nlohmann::json::json_pointer(pointer)] = value;
    const auto issue = issueOf(document);
    EXPECT_EQ(issue.rfind(pointer + ": " + expected, 0), 0u) << issue;
  }
}

// A number JSON cannot hold as a double (1e999) is refused with its line, not as a parser's exception.
TEST(PlausibleInput, AnOverflowingNumberIsNamedWithItsLine) {
  const auto file = railflex::testing::scratchDir() / "overflow.json";
  writeTextFileAtomic(file, "{\n  \"format\": \"railflex-scenario\",\n  \"mass\": 1e999\n}\n");
  try {
    readJsonFile(file);
    ADD_FAILURE() << "1e999 was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).location, "line 3");
    EXPECT_EQ(e.issues().at(0).message, "number 1e999 is beyond the range of a double: expected a finite number");
  }
}

// The check runs before a run: the model is never built, nothing is integrated.
TEST(PlausibleInput, ARunRefusesTheTypoBeforeItStarts) {
  auto spin = example("bogie.json");
  spin["vehicle"]["joints"][0]["initial_velocity"][5] = 9.2e18;
  const auto file = railflex::testing::scratchDir() / "spin.json";
  writeTextFileAtomic(file, spin.dump());
  try {
    engine::Model::load(file);
    ADD_FAILURE() << "the model loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).location, "/vehicle/joints/0/initial_velocity/5");
  }
}
