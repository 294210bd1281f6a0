// Tests of core/model/scenario.cpp: loading, strict validation, round trip, docs in sync.
#include <fstream>

#include <gtest/gtest.h>

#include "core/base/json_file.h"
#include "core/model/scenario.h"
#include "core/model/scenario_schema.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;

namespace {
json minimal() {
  return json::parse(R"({"format": "railflex-scenario", "version": 1,
    "vehicle": {"wheelsets": [{"name": "ws", "mass": 1500, "inertia": [800, 120, 800]}]}})");
}

std::string allMessages(const json& doc) {
  try {
    model::scenarioFromJson(doc, "case.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST(Scenario, ExampleLoads) {
  const auto s = model::loadScenario(railflex::testing::exampleScenario());
  ASSERT_EQ(s.wheelsets.size(), 1u);
  EXPECT_EQ(s.wheelsets[0].name, "wheelset1");
  EXPECT_DOUBLE_EQ(s.wheelsets[0].initial.y, 0.003);
}

TEST(Scenario, DefaultsFilledAndRoundTripIsLossless) {
  const auto s = model::scenarioFromJson(minimal());
  EXPECT_DOUBLE_EQ(s.wheelsets[0].radius, 0.46);
  EXPECT_DOUBLE_EQ(s.contact.nu, 0.28);
  const auto dir = railflex::testing::scratchDir();
  model::saveScenario(s, dir / "a.json");
  const json saved = railflex::readJsonFile(dir / "a.json");
  // Saved document = normalized input: every field present, and loading it again changes nothing.
  IssueList issues;
  EXPECT_EQ(saved, schema::normalize(minimal(), model::scenarioSchema(), "", issues));
  EXPECT_EQ(model::toJson(model::scenarioFromJson(saved)), saved);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.json.tmp"));
}

TEST(Scenario, AllErrorsOfAFileAtOnce) {
  json doc = minimal();
  doc["vehicle"]["wheelsets"][0]["mass"] = -5;
  doc["vehicle"]["wheelsets"][0]["inertia"] = json::array({800, "x", 800});
  doc["track"]["colour"] = "red";
  doc["simulation"]["speed"] = "fast";
  const std::string msg = allMessages(doc);
  EXPECT_NE(msg.find("case.json: /vehicle/wheelsets/0/mass: must be >= 0 kg, <= 10000000 kg, got -5"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("/vehicle/wheelsets/0/inertia/1: expected a number"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/track/colour: unknown field \"colour\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("/simulation/speed: expected a number [m/s]"), std::string::npos) << msg;
}

TEST(Scenario, MissingRequiredAndVersion) {
  json doc = minimal();
  doc["vehicle"]["wheelsets"][0].erase("name");
  doc["version"] = 7;
  const std::string msg = allMessages(doc);
  EXPECT_NE(msg.find("/vehicle/wheelsets/0/name: missing required field \"name\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("/version: must be >= 1, <= 1"), std::string::npos) << msg;
}

TEST(Scenario, DuplicateAndEmptyWheelsets) {
  json doc = minimal();
  doc["vehicle"]["wheelsets"].push_back(doc["vehicle"]["wheelsets"][0]);
  EXPECT_NE(allMessages(doc).find("/vehicle/wheelsets/1/name: duplicate wheelset name"), std::string::npos);
  doc["vehicle"]["wheelsets"] = json::array();
  EXPECT_NE(allMessages(doc).find("expected at least one wheelset"), std::string::npos);
}

TEST(Scenario, MalformedJsonNamesLineAndColumn) {
  const auto dir = railflex::testing::scratchDir();
  std::ofstream(dir / "bad.json") << "{\n  \"format\": \"railflex-scenario\",\n  \"version\": 1,,\n}\n";
  try {
    model::loadScenario(dir / "bad.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.json: line 3, column 16: malformed JSON"), std::string::npos) << msg;
  }
}

TEST(Scenario, MissingFile) {
  EXPECT_THROW(model::loadScenario("/nonexistent/x.json"), InputError);
}

// docs/scenario-reference.md is generated from the schema (railflex schema --markdown); it must
// not drift from the code.
TEST(Scenario, ReferenceDocsAreUpToDate) {
  std::ifstream in(railflex::testing::sourceDir() / "docs" / "scenario-reference.md");
  ASSERT_TRUE(in) << "docs/scenario-reference.md missing";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), model::scenarioReferenceMarkdown())
      << "regenerate with: build/bin/railflex schema --markdown > docs/scenario-reference.md";
}

TEST(Scenario, SpeedControlDefaultsToCoastingAndRoundTripsItsGains) {
  const auto coasting = model::scenarioFromJson(minimal());
  EXPECT_EQ(coasting.simulation.speed_control.mode, "none");
  EXPECT_DOUBLE_EQ(coasting.simulation.speed_control.time_constant, 1.0);
  EXPECT_FALSE(coasting.simulation.speed_control.kp);
  EXPECT_FALSE(coasting.simulation.speed_control.ki);
  json doc = minimal();
  doc["simulation"]["speed_control"] = {{"mode", "traction"}, {"kp", 5000.0}, {"ki", 2500.0}};
  const auto traction = model::scenarioFromJson(doc);
  EXPECT_EQ(traction.simulation.speed_control.mode, "traction");
  EXPECT_EQ(traction.simulation.speed_control.kp, 5000.0);
  EXPECT_EQ(traction.simulation.speed_control.ki, 2500.0);
  EXPECT_EQ(model::toJson(model::scenarioFromJson(model::toJson(traction))), model::toJson(traction));
}

TEST(Scenario, SpeedControlRejectsAnUnknownModeAndANegativeTimeConstantOrGain) {
  json doc = minimal();
  doc["simulation"]["speed_control"] = {{"mode", "cruise"}, {"time_constant", -1.0}, {"kp", -2.0}};
  const std::string msg = allMessages(doc);
  EXPECT_NE(msg.find("case.json: /simulation/speed_control/mode: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"cruise\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("/simulation/speed_control/time_constant: must be > 0 s, <= 100000 s, got -1"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("/simulation/speed_control/kp: must be >= 0"), std::string::npos) << msg;
  doc["simulation"]["speed_control"] = {{"mode", "traction"}, {"time_constant", 0.0}};
  EXPECT_NE(allMessages(doc).find("/simulation/speed_control/time_constant: must be > 0 s, <= 100000 s, got 0"),
            std::string::npos)
      << allMessages(doc);
}
