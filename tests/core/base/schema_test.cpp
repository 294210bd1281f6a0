// Tests of core/model/schema.cpp: strict validation, defaults, pointers in messages.
#include <gtest/gtest.h>

#include "core/base/schema.h"

using namespace railflex;
using namespace railflex::schema;
using nlohmann::json;

namespace {
const ObjectSpec& testSpec() {
  static const ObjectSpec spec{
      "thing",
      "A test object.",
      {number("mass", "kg", "Mass.").isRequired().positive(), number("length", "m", "Length.").defaults(2.0),
       choice("kind", {"a", "b"}, "Kind.").defaults("a"),
       vector("v", 3, "m", "Vector.").defaults(json::array({0, 0, 0}))}};
  return spec;
}
}  // namespace

TEST(Schema, FillsDefaults) {
  IssueList issues;
  const json out = normalize(json{{"mass", 3.0}}, testSpec(), "", issues);
  EXPECT_TRUE(issues.empty());
  EXPECT_EQ(out["length"], 2.0);
  EXPECT_EQ(out["kind"], "a");
  EXPECT_EQ(out["v"].size(), 3u);
}

TEST(Schema, ReportsAllProblemsWithPointers) {
  IssueList issues("f.json");
  normalize(json{{"mass", -1.0}, {"kind", "c"}, {"colour", 1}, {"v", json::array({1, "x", 3})}}, testSpec(), "/obj",
            issues);
  ASSERT_EQ(issues.issues().size(), 4u);
  std::vector<std::string> where;
  for (const auto& i : issues.issues()) where.push_back(i.location);
  EXPECT_NE(std::find(where.begin(), where.end(), "/obj/mass"), where.end());
  EXPECT_NE(std::find(where.begin(), where.end(), "/obj/kind"), where.end());
  EXPECT_NE(std::find(where.begin(), where.end(), "/obj/colour"), where.end());
  EXPECT_NE(std::find(where.begin(), where.end(), "/obj/v/1"), where.end());
  EXPECT_EQ(issues.issues()[0].file, "f.json");
}

TEST(Schema, MissingRequiredAndWrongType) {
  IssueList issues;
  normalize(json{{"length", "long"}}, testSpec(), "", issues);
  ASSERT_EQ(issues.issues().size(), 2u);
  const std::string all = InputError(issues.issues()).what();
  EXPECT_NE(all.find("/length: expected a number"), std::string::npos) << all;
  EXPECT_NE(all.find("/mass: missing required field \"mass\""), std::string::npos) << all;
}

TEST(Schema, FindFieldByPointer) {
  EXPECT_EQ(findField(testSpec(), "/mass")->unit, "kg");
  EXPECT_EQ(findField(testSpec(), "/v/2")->key, "v");
  EXPECT_EQ(findField(testSpec(), "/nothing"), nullptr);
}
