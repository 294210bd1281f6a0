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

// Plausibility bounds (core/base/plausible.h, issue 15 item 3): the reason is said with a value beyond the
// upper side or either side of a symmetric bound, a lower bound set before magnitude() stays, a vector of
// mixed units has a bound per element, below() is strict.
TEST(Schema, PlausibilityBoundsSayWhy) {
  constexpr plausible::Limit kBig{10.0, "m", "ten is a lot"};
  static const ObjectSpec spec{
      "thing",
      "A test object.",
      {number("a", "m", "A.").defaults(1.0).positive().upTo(kBig), number("b", "m", "B.").defaults(0.0).magnitude(kBig),
       number("c", "m", "C.").defaults(1.0).positive().magnitude(kBig),
       number("nu", "", "Ratio.").defaults(0.3).nonNegative().below(0.5),
       vector("v", 2, "m, rad", "Mixed.")
           .defaults(json::array({0, 0}))
           .magnitudes({kBig, {1.0, "rad", "one is enough"}})}};
  const auto messages = [&](const json& input) {
    IssueList issues;
    normalize(input, spec, "", issues);
    std::string text;
    for (const auto& i : issues.issues()) text += i.location + ": " + i.message + "\n";
    return text;
  };
  EXPECT_EQ(messages({{"a", 11.0}}), "/a: must be > 0 m, <= 10 m, got 11: ten is a lot\n");
  EXPECT_EQ(messages({{"a", -1.0}}), "/a: must be > 0 m, <= 10 m, got -1\n");
  EXPECT_EQ(messages({{"b", -11.0}}), "/b: must be >= -10 m, <= 10 m, got -11: ten is a lot\n");
  EXPECT_EQ(messages({{"c", 0.0}}), "/c: must be > 0 m, <= 10 m, got 0\n");
  EXPECT_EQ(messages({{"nu", 0.5}}), "/nu: must be >= 0, < 0.5, got 0.5\n");
  EXPECT_EQ(messages({{"nu", 0.4999}}), "");
  EXPECT_EQ(messages({{"v", {9.0, 2.0}}}), "/v/1: must be within +-1 rad, got 2: one is enough\n");
  EXPECT_EQ(messages({{"v", {-10.5, 0.5}}}), "/v/0: must be within +-10 m, got -10.5: ten is a lot\n");
  EXPECT_EQ(describeType(spec.fields[4]), "an array of 2 numbers [m, rad], |[0]| <= 10 m, |[1]| <= 1 rad");
}
