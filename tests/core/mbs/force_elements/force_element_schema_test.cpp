// Tests of reading force elements from scenario JSON: every type builds, defaults apply, and bad
// input is reported with the JSON pointer of the field and what was expected.
#include <gtest/gtest.h>

#include "core/mbs/force_elements/bump_stop.h"
#include "core/mbs/force_elements/bushing.h"
#include "core/mbs/force_elements/force_element_schema.h"
#include "core/mbs/force_elements/friction_damper.h"
#include "core/mbs/force_elements/point_to_point.h"
#include "core/mbs/force_elements/series_spring_damper.h"

using namespace railflex;
using namespace railflex::mbs;
using nlohmann::json;

namespace {
const std::string kAt = "/vehicle/force_elements/2";

std::string allMessages(const IssueList& issues) {
  return issues.empty() ? "" : InputError(issues.issues()).what();
}

bool hasIssueAt(const IssueList& issues, const std::string& location) {
  for (const auto& i : issues.issues())
    if (i.location == location) return true;
  return false;
}
}  // namespace

TEST(ForceElementSchema, ReadsLinearPointToPoint) {
  IssueList issues;
  const auto e = readForceElement(json::parse(R"({"type": "point_to_point", "name": "primary_spring_1",
      "body_a": "bogie", "point_a": [1.25, 0.95, 0.1], "body_b": "axlebox_1", "point_b": [0, 0, 0.15],
      "free_length": 0.35, "stiffness": 1.2e6, "preload": -5e4, "damping": 1e4})"),
                                  kAt, issues);
  ASSERT_TRUE(e) << allMessages(issues);
  const auto& p = dynamic_cast<const PointToPointElement&>(*e).params();
  EXPECT_EQ(p.name, "primary_spring_1");
  EXPECT_EQ(p.a.body, "bogie");
  EXPECT_EQ(p.b.point_body.z(), 0.15);
  EXPECT_FALSE(p.spring.use_table);
  EXPECT_EQ(p.spring.value(0.01), -5e4 + 1.2e4);
  EXPECT_EQ(p.damper.value(0.1), 1e3);
}

TEST(ForceElementSchema, ReadsTablesAndEveryOtherType) {
  const json elements = json::parse(R"([
    {"type": "point_to_point", "name": "p", "free_length": 0.3, "spring": "table",
     "spring_table": {"x": [-0.05, 0, 0.05], "y": [-1e4, 0, 3e4]}, "damper": "table",
     "damper_table": {"x": [-0.1, 0.1], "y": [-500, 500], "extrapolation": "constant"}},
    {"type": "bushing", "name": "b", "stiffness": [1e6, 1e6, 2e6, 1e3, 1e3, 1e3]},
    {"type": "friction_damper", "name": "f", "mu_static": 0.35, "stick_stiffness": 1e8, "normal_model": "wedge",
     "wedge_angle": 0.7, "spring_stiffness": 4e5, "spring_preload": 8e3},
    {"type": "bump_stop", "name": "s", "clearance": 0.02, "stiffness": 2e6, "sides": "negative"},
    {"type": "series_spring_damper", "name": "m", "free_length": 0.5, "stiffness": 1e7, "damping": 1e5}])");
  IssueList issues;
  std::vector<std::unique_ptr<ForceElement>> built;
  for (size_t i = 0; i < elements.size(); ++i)
    built.push_back(readForceElement(elements[i], "/force_elements/" + std::to_string(i), issues));
  ASSERT_TRUE(issues.empty()) << allMessages(issues);
  const auto& p = dynamic_cast<const PointToPointElement&>(*built[0]).params();
  EXPECT_TRUE(p.spring.use_table);
  EXPECT_EQ(p.spring.value(0.025), 1.5e4);
  EXPECT_EQ(p.damper.value(1.0), 500.0);                                                   // constant beyond the end
  EXPECT_EQ(dynamic_cast<const BushingElement&>(*built[1]).params().damping.norm(), 0.0);  // default
  const auto& f = dynamic_cast<const FrictionDamperElement&>(*built[2]).params();
  EXPECT_EQ(f.normal_model, NormalForceModel::Wedge);
  EXPECT_EQ(f.mu_kinetic, 0.35);  // defaults to mu_static
  EXPECT_EQ(f.presliding_ratio, 0.8);
  EXPECT_EQ(built[2]->stateSize(), 1);
  EXPECT_EQ(dynamic_cast<const BumpStopElement&>(*built[3]).params().sides, BumpStopSides::Negative);
  EXPECT_EQ(built[4]->stateSize(), 1);
}

TEST(ForceElementSchema, BadTableNamesTheEntry) {
  IssueList issues("vehicle.json");
  const auto e = readForceElement(json::parse(R"({"type": "point_to_point", "name": "p", "free_length": 0.3,
      "spring": "table", "spring_table": {"x": [0, 0.02, 0.01], "y": [0, 1, 2]}})"),
                                  kAt, issues);
  EXPECT_FALSE(e);
  ASSERT_EQ(issues.issues().size(), 1u) << allMessages(issues);
  EXPECT_EQ(issues.issues()[0].location, kAt + "/spring_table/x/2");
  EXPECT_EQ(issues.issues()[0].file, "vehicle.json");
  EXPECT_NE(issues.issues()[0].message.find("increase strictly"), std::string::npos);

  IssueList short_table;
  readForceElement(json::parse(R"({"type": "bump_stop", "name": "s", "spring": "table",
      "spring_table": {"x": [0.0], "y": [0.0, 1.0]}})"),
                   kAt, short_table);
  EXPECT_TRUE(hasIssueAt(short_table, kAt + "/spring_table/x")) << allMessages(short_table);
  EXPECT_TRUE(hasIssueAt(short_table, kAt + "/spring_table/y")) << allMessages(short_table);
}

TEST(ForceElementSchema, SchemaErrorsCarryPointers) {
  IssueList issues;
  EXPECT_FALSE(readForceElement(json::parse(R"({"type": "bushing", "name": "b", "stifness": [1, 2, 3, 4, 5, 6],
      "point_a": [0, 0]})"),
                                kAt, issues));
  EXPECT_TRUE(hasIssueAt(issues, kAt + "/stifness")) << allMessages(issues);   // unknown field
  EXPECT_TRUE(hasIssueAt(issues, kAt + "/stiffness")) << allMessages(issues);  // missing
  EXPECT_TRUE(hasIssueAt(issues, kAt + "/point_a")) << allMessages(issues);    // wrong length

  IssueList type_issues;
  EXPECT_FALSE(readForceElement(json::parse(R"({"type": "spring", "name": "x"})"), kAt, type_issues));
  ASSERT_EQ(type_issues.issues().size(), 1u);
  EXPECT_EQ(type_issues.issues()[0].location, kAt + "/type");
  EXPECT_NE(type_issues.issues()[0].message.find("\"bump_stop\""), std::string::npos);
}

TEST(ForceElementSchema, ElementChecksCarryPointers) {
  IssueList issues;
  EXPECT_FALSE(readForceElement(json::parse(R"({"type": "friction_damper", "name": "f", "mu_static": 0.4,
      "stick_stiffness": 1e8, "normal_model": "wedge", "wedge_angle": 0.3, "mu_kinetic": 0.5})"),
                                kAt, issues));
  EXPECT_TRUE(hasIssueAt(issues, kAt + "/wedge_angle")) << allMessages(issues);  // tan 0.3 < 0.4
  EXPECT_TRUE(hasIssueAt(issues, kAt + "/mu_kinetic")) << allMessages(issues);

  IssueList missing;
  EXPECT_FALSE(readForceElement(json::parse(R"({"type": "friction_damper", "name": "f", "mu_static": 0.4,
      "stick_stiffness": 1e8, "normal_model": "wedge"})"),
                                kAt, missing));
  EXPECT_TRUE(hasIssueAt(missing, kAt + "/wedge_angle")) << allMessages(missing);
}

TEST(ForceElementSchema, EveryTypeHasADocumentedSchema) {
  ASSERT_EQ(forceElementTypes().size(), 5u);
  for (const auto& type : forceElementTypes()) {
    const auto& spec = forceElementSpec(type);
    EXPECT_FALSE(spec.description.empty()) << type;
    for (const auto& f : spec.fields) EXPECT_FALSE(f.description.empty()) << type << "/" << f.key;
    EXPECT_NE(schema::toMarkdown(spec).find("| `name` |"), std::string::npos);
  }
}
