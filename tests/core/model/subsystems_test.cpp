// Unit tests of subsystem expansion (core/model/subsystems.h, docs/subsystems.md).
#include <gtest/gtest.h>

#include "core/base/json_file.h"
#include "core/model/scenario.h"
#include "core/model/subsystems.h"

namespace railflex::model {
namespace {

using json = nlohmann::json;

// The two-axle bogie of examples/bogie.json as a subsystem with the primary spring stiffness as a
// parameter, placed twice under a car body frame.
json twoBogieDocument() {
  json bogie = readJsonFile(RAILFLEX_SOURCE_DIR "/examples/bogie.json");
  json part = bogie["vehicle"];
  for (auto& e : part["force_elements"])
    if (e["type"] == "point_to_point") e["stiffness"] = "$primary_stiffness";
  json doc = bogie;
  doc["subsystems"] = {{"bogie", {{"parameters", {{"primary_stiffness", 1.2e6}}}, {"vehicle", part}}}};
  doc["vehicle"] = {{"instances",
                     {{{"name", "front"}, {"subsystem", "bogie"}, {"offset", {9.5, 0, 0}}},
                      {{"name", "rear"},
                       {"subsystem", "bogie"},
                       {"offset", {-9.5, 0, 0}},
                       {"parameters", {{"primary_stiffness", 1.5e6}}}}}}};
  return doc;
}

const json* findByName(const json& array, const std::string& name) {
  for (const auto& item : array)
    if (item["name"] == name) return &item;
  return nullptr;
}

TEST(Subsystems, TwoInstancesOfABogieExpandIntoAValidFlatVehicle) {
  const json doc = twoBogieDocument();
  ASSERT_TRUE(hasSubsystems(doc));
  IssueList issues("test.json");
  const json flat = expandSubsystems(doc, issues);
  ASSERT_TRUE(issues.empty()) << issues.issues().front().toString();
  EXPECT_FALSE(flat.contains("subsystems"));
  EXPECT_FALSE(flat["vehicle"].contains("instances"));
  EXPECT_EQ(flat["vehicle"]["wheelsets"].size(), 4u);
  EXPECT_EQ(flat["vehicle"]["bodies"].size(), 10u);
  EXPECT_EQ(flat["vehicle"]["joints"].size(), 8u);
  EXPECT_EQ(flat["vehicle"]["force_elements"].size(), 16u);
  // The flat document is exactly what the plain schema accepts.
  EXPECT_TRUE(validateScenario(flat, "test.json").empty()) << validateScenario(flat, "test.json").front().toString();

  const json original = readJsonFile(RAILFLEX_SOURCE_DIR "/examples/bogie.json")["vehicle"];
  const auto& v = flat["vehicle"];
  // Names prefixed, references inside the instance follow them.
  const json* spring = findByName(v["force_elements"], "rear_spring1_left");
  ASSERT_NE(spring, nullptr);
  EXPECT_EQ((*spring)["body_a"], "rear_box1_left");
  EXPECT_EQ((*spring)["body_b"], "rear_frame");
  const json* bearing = findByName(v["joints"], "front_bearing2_right");
  ASSERT_NE(bearing, nullptr);
  EXPECT_EQ((*bearing)["parent"], "front_wheelset2");
  EXPECT_EQ((*bearing)["child"], "front_box2_right");
  // Parameters: the default in the front bogie, the instance's value in the rear one.
  EXPECT_EQ((*findByName(v["force_elements"], "front_spring2_right"))["stiffness"], 1.2e6);
  EXPECT_EQ((*spring)["stiffness"], 1.5e6);
  // Offsets move the positions given in the track frame; points on bodies stay in the body frames.
  const json& frame0 = *findByName(original["bodies"], "frame");
  const json& front_frame = *findByName(v["bodies"], "front_frame");
  EXPECT_DOUBLE_EQ(front_frame["position"][0].get<double>(), frame0["position"][0].get<double>() + 9.5);
  EXPECT_DOUBLE_EQ(front_frame["position"][2].get<double>(), frame0["position"][2].get<double>());
  const double s0 = (*findByName(original["wheelsets"], "wheelset1")).value("position", 0.0);
  EXPECT_DOUBLE_EQ((*findByName(v["wheelsets"], "rear_wheelset1"))["position"].get<double>(), s0 - 9.5);
  EXPECT_EQ((*spring)["point_a"], (*findByName(original["force_elements"], "spring1_left"))["point_a"]);
}

TEST(Subsystems, ADocumentWithoutSubsystemsIsUnchanged) {
  const json doc = readJsonFile(RAILFLEX_SOURCE_DIR "/examples/bogie.json");
  EXPECT_FALSE(hasSubsystems(doc));
  IssueList issues;
  EXPECT_EQ(expandSubsystems(doc, issues), doc);
  EXPECT_TRUE(issues.empty());
}

TEST(Subsystems, ElementsOnTheGroundMoveWithTheInstance) {
  json doc = {{"subsystems",
               {{"rig",
                 {{"vehicle",
                   {{"bodies", {{{"name", "mass"}, {"mass", 10}, {"inertia", {1, 1, 1}}}}},
                    {"joints", {{{"name", "slide"}, {"type", "prismatic"}, {"child", "mass"}, {"axis", "z"}}}},
                    {"force_elements",
                     {{{"type", "point_to_point"},
                       {"name", "spring"},
                       {"body_a", "ground"},
                       {"point_a", {0, 0, 1}},
                       {"body_b", "mass"},
                       {"free_length", 1}}}}}}}}}},
              {"vehicle", {{"instances", {{{"name", "a"}, {"subsystem", "rig"}, {"offset", {2, 3, 0}}}}}}}};
  IssueList issues;
  const json flat = expandSubsystems(doc, issues);
  ASSERT_TRUE(issues.empty());
  const auto& v = flat["vehicle"];
  EXPECT_EQ(v["joints"][0]["position_parent"], json::array({2.0, 3.0, 0.0}));
  EXPECT_EQ(v["force_elements"][0]["point_a"], json::array({2.0, 3.0, 1.0}));
  EXPECT_FALSE(v["force_elements"][0].contains("point_b")) << "the point on the body stays in its frame";
  EXPECT_EQ(v["force_elements"][0]["body_a"], "ground");
  EXPECT_EQ(v["bodies"][0]["position"], json::array({2.0, 3.0, 0.0}));
}

TEST(Subsystems, MistakesAreReportedWithTheirPointers) {
  json doc = twoBogieDocument();
  doc["vehicle"]["instances"][1]["name"] = "front";                          // duplicate
  doc["vehicle"]["instances"][1]["parameters"] = {{"primary_stifness", 1}};  // misspelt
  doc["vehicle"]["instances"].push_back({{"name", "c"}, {"subsystem", "bogy"}});
  doc["subsystems"]["bogie"]["vehicle"]["bodies"][0]["mass"] = "$box_mass";  // undeclared
  IssueList issues("cars.json");
  expandSubsystems(doc, issues);
  auto has = [&](const std::string& location, const std::string& text) {
    for (const auto& i : issues.issues())
      if (i.location == location && i.message.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("/vehicle/instances/1/name", "used twice"));
  EXPECT_TRUE(has("/vehicle/instances/1/parameters/primary_stifness", "is not one"));
  EXPECT_TRUE(has("/vehicle/instances/2/subsystem", "defined: bogie"));
  EXPECT_TRUE(has("/subsystems/bogie/vehicle/bodies/0/mass", "$box_mass"));

  json missing = twoBogieDocument();
  missing["subsystems"]["bogie"]["parameters"]["primary_stiffness"] = nullptr;  // no default
  IssueList more;
  expandSubsystems(missing, more);
  ASSERT_EQ(more.issues().size(), 1u) << "only the front instance lacks the value";
  EXPECT_EQ(more.issues().front().location, "/vehicle/instances/0/parameters");
}

}  // namespace
}  // namespace railflex::model
