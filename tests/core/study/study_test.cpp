// Study files (core/study/study.h): parsing with named errors, variant expansion (grid, Latin hypercube, random),
// the variants checked as scenarios, quantity statistics and the Nadal ratio.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/base/json_file.h"
#include "core/study/quantity.h"
#include "core/study/sampling.h"
#include "core/study/study.h"
#include "core/study/study_folder.h"
#include "test_support.h"

namespace fs = std::filesystem;
using nlohmann::json;
using railflex::InputError;
using railflex::Issue;
using namespace railflex::study;

namespace {

json minimalStudy() {
  return json::parse(R"({"format": "railflex-study", "version": 1, "scenario": "../examples/wheelset-klingel.json",
    "variables": [{"pointer": "/simulation/speed", "values": [3, 5, 7]}],
    "quantities": [{"name": "y_max", "channel": "/wheelset1/y", "statistic": "max"}]})");
}

// The study file as if it lay in the source tree's tests/ folder (so "../examples/..." resolves).
fs::path studyPath() {
  return railflex::testing::sourceDir() / "tests" / "study.json";
}

std::vector<Issue> issuesOf(const json& document) {
  try {
    studyFromJson(document, studyPath());
  } catch (const InputError& e) {
    return e.issues();
  }
  return {};
}

// Whether some issue is at `location` and its message contains `text`.
bool hasIssue(const std::vector<Issue>& issues, const std::string& location, const std::string& text) {
  return std::any_of(issues.begin(), issues.end(), [&](const Issue& i) {
    return i.location == location && i.message.find(text) != std::string::npos;
  });
}

std::string dump(const std::vector<Issue>& issues) {
  std::string text;
  for (const auto& i : issues) text += i.toString() + "\n";
  return text;
}

}  // namespace

TEST(StudyFile, MinimalFormReadsAndExpands) {
  const Study s = studyFromJson(minimalStudy(), studyPath());
  EXPECT_EQ(s.scenario_file, railflex::testing::exampleScenario().lexically_normal());
  ASSERT_EQ(s.variables.size(), 1u);
  EXPECT_EQ(s.sampling.method, SamplingMethod::Grid);
  const auto variants = expandVariants(s);
  ASSERT_EQ(variants.size(), 3u);
  EXPECT_EQ(variants[0][0], 3);
  EXPECT_EQ(variants[2][0], 7);
  const json doc = applyVariant(s.scenario, s.variables, variants[1]);
  EXPECT_EQ(doc["simulation"]["speed"], 5);
  EXPECT_EQ(doc["simulation"]["end_time"], s.scenario["simulation"]["end_time"]);
  EXPECT_TRUE(validateVariants(s, variants).empty()) << dump(validateVariants(s, variants));
}

TEST(StudyFile, GridIsEveryCombinationFirstVariableSlowest) {
  json d = minimalStudy();
  d["variables"].push_back({{"pointer", "/vehicle/wheelsets/0/conicity"}, {"from", 0.05}, {"to", 0.2}, {"count", 4}});
  d["variables"].push_back({{"pointer", "/simulation/rtol"}, {"values", {1e-6, 1e-7}}});  // a default, not in the file
  const Study s = studyFromJson(d, studyPath());
  const auto variants = expandVariants(s);
  ASSERT_EQ(variants.size(), 3u * 4u * 2u);
  EXPECT_EQ(variants[0], (std::vector<json>{3, 0.05, 1e-6}));
  EXPECT_EQ(variants[1], (std::vector<json>{3, 0.05, 1e-7}));
  EXPECT_EQ(variants[2][1], 0.1);
  EXPECT_EQ(variants[7][1], 0.2);
  EXPECT_EQ(variants[8][0], 5);
  std::set<std::string> distinct;
  for (const auto& v : variants) distinct.insert(json(v).dump());
  EXPECT_EQ(distinct.size(), variants.size());
}

TEST(StudyFile, RangeByStep) {
  json d = minimalStudy();
  d["variables"][0] = {{"pointer", "/simulation/speed"}, {"from", 2}, {"to", 3}, {"step", 0.25}};
  const auto variants = expandVariants(studyFromJson(d, studyPath()));
  ASSERT_EQ(variants.size(), 5u);
  EXPECT_DOUBLE_EQ(variants[4][0].get<double>(), 3.0);
}

TEST(Sampling, LatinHypercubeHasOneSamplePerStratumOfEveryVariable) {
  const int n = 17;
  const auto points = latinHypercube(n, 3, 42);
  ASSERT_EQ(points.size(), static_cast<size_t>(n));
  for (int d = 0; d < 3; ++d) {
    std::set<int> strata;
    for (const auto& p : points) {
      ASSERT_GE(p[d], 0.0);
      ASSERT_LT(p[d], 1.0);
      strata.insert(static_cast<int>(std::floor(p[d] * n)));
    }
    EXPECT_EQ(strata.size(), static_cast<size_t>(n)) << "dimension " << d;
  }
  EXPECT_EQ(latinHypercube(n, 3, 42), points);  // seeded: the same design again
  EXPECT_NE(latinHypercube(n, 3, 43), points);
}

TEST(Sampling, StudyWithLatinHypercubeSamplesRangesAndLists) {
  json d = minimalStudy();
  d["variables"][0] = {{"pointer", "/simulation/speed"}, {"from", 2}, {"to", 10}};
  d["variables"].push_back({{"pointer", "/simulation/integrator"}, {"values", {"cvode_bdf", "park"}}});
  d["sampling"] = {{"method", "latin_hypercube"}, {"count", 10}, {"seed", 7}};
  const Study s = studyFromJson(d, studyPath());
  const auto variants = expandVariants(s);
  ASSERT_EQ(variants.size(), 10u);
  std::set<int> strata;
  int park = 0;
  for (const auto& v : variants) {
    const double speed = v[0].get<double>();
    EXPECT_GE(speed, 2.0);
    EXPECT_LT(speed, 10.0);
    strata.insert(static_cast<int>(std::floor((speed - 2) / 8 * 10)));
    park += v[1] == "park";
  }
  EXPECT_EQ(strata.size(), 10u);
  EXPECT_EQ(park, 5);  // two list entries: five strata each
}

TEST(Sampling, RandomIsSeededAndInRange) {
  json d = minimalStudy();
  d["variables"][0] = {{"pointer", "/simulation/speed"}, {"from", 2}, {"to", 10}};
  d["sampling"] = {{"method", "random"}, {"count", 50}, {"seed", 3}};
  const Study s = studyFromJson(d, studyPath());
  const auto a = expandVariants(s), b = expandVariants(s);
  EXPECT_EQ(a, b);
  for (const auto& v : a) {
    EXPECT_GE(v[0].get<double>(), 2.0);
    EXPECT_LT(v[0].get<double>(), 10.0);
  }
}

TEST(StudyFile, BadInputsNameTheField) {
  auto with = [](auto edit) {
    json d = minimalStudy();
    edit(d);
    return issuesOf(d);
  };
  auto i = with([](json& d) { d["variables"][0]["pointer"] = "simulation/speed"; });
  EXPECT_TRUE(hasIssue(i, "/variables/0/pointer", "is not a JSON pointer")) << dump(i);
  i = with([](json& d) { d["variables"][0]["pointer"] = "/simulation/sped"; });
  EXPECT_TRUE(hasIssue(i, "/variables/0/pointer", "does not exist in the scenario")) << dump(i);
  i = with([](json& d) { d["variables"][0]["pointer"] = "/vehicle/force_elements/3/stiffness"; });
  EXPECT_TRUE(hasIssue(i, "/variables/0/pointer", "does not exist")) << dump(i);
  i = with([](json& d) { d["variables"][0]["values"] = {3, "fast"}; });
  EXPECT_TRUE(hasIssue(i, "/variables/0/values/1", "expected a number")) << dump(i);
  i = with([](json& d) { d["variables"][0]["values"] = json::array(); });
  EXPECT_TRUE(hasIssue(i, "/variables/0/values", "non-empty list")) << dump(i);
  i = with([](json& d) { d["quantities"][0]["statistic"] = "median"; });
  EXPECT_TRUE(hasIssue(i, "/quantities/0/statistic", "unknown statistic \"median\"")) << dump(i);
  i = with([](json& d) { d["quantities"][0]["statistic"] = "value"; });
  EXPECT_TRUE(hasIssue(i, "/quantities/0/at", "needs \"at\"")) << dump(i);
  i = with([](json& d) { d["variables"][0]["valeus"] = {1}; });
  EXPECT_TRUE(hasIssue(i, "/variables/0/valeus", "unknown field")) << dump(i);
  i = with([](json& d) { d["scenario"] = "nowhere.json"; });
  EXPECT_TRUE(hasIssue(i, "/scenario", "does not exist")) << dump(i);
  i = with([](json& d) { d["version"] = 2; });
  EXPECT_TRUE(hasIssue(i, "/version", "expected 1")) << dump(i);
  i = with([](json& d) { d["sampling"] = {{"method", "latin_hypercube"}}; });
  EXPECT_TRUE(hasIssue(i, "/sampling/count", "required")) << dump(i);
  i = with([](json& d) { d["variables"][0] = {{"pointer", "/simulation/speed"}, {"from", 1}, {"to", 3}}; });
  EXPECT_TRUE(hasIssue(i, "/variables/0", "needs \"count\"")) << dump(i);
  i = with([](json& d) { d["quantities"].push_back(d["quantities"][0]); });
  EXPECT_TRUE(hasIssue(i, "/quantities/1/name", "already a column")) << dump(i);
  i = with([](json& d) { d["quantities"][0]["name"] = "y/max"; });
  EXPECT_TRUE(hasIssue(i, "/quantities/0/name", "not a column name")) << dump(i);
  i = with([](json& d) { d["variables"] = json::array(); });
  EXPECT_TRUE(hasIssue(i, "/variables", "non-empty list")) << dump(i);
  // Every problem at once, each with the study file.
  i = with([](json& d) {
    d["variables"][0]["pointer"] = "/nope";
    d["quantities"][0]["statistic"] = "median";
  });
  EXPECT_EQ(i.size(), 2u) << dump(i);
  for (const auto& issue : i) EXPECT_EQ(issue.file, studyPath().string());
}

TEST(StudyFile, MalformedJsonNamesTheFileAndLine) {
  const fs::path dir = railflex::testing::scratchDir();
  std::ofstream(dir / "bad.json") << "{\"format\": \"railflex-study\",\n \"version\": 1,,}";
  try {
    loadStudy(dir / "bad.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(StudyFile, VariantsAreValidatedAsScenariosAndChannelsAgainstTheModel) {
  json d = minimalStudy();
  d["variables"][0]["values"] = {5, -4};  // a negative speed is not a scenario's
  d["quantities"].push_back({{"name", "nope"}, {"channel", "/wheelset1/nope"}, {"statistic", "max"}});
  d["quantities"].push_back({{"name", "yq"},
                             {"derived", "nadal_ratio"},
                             {"wheelset", "wheelset1"},
                             {"side", "left"},
                             {"statistic", "abs_max"}});
  const Study s = studyFromJson(d, studyPath());
  const auto issues = validateVariants(s, expandVariants(s));
  EXPECT_TRUE(std::any_of(issues.begin(), issues.end(), [](const Issue& i) {
    return i.location.rfind("variant 1 (/simulation/speed = -4): /simulation/speed", 0) == 0;
  })) << dump(issues);
  EXPECT_TRUE(hasIssue(issues, "/quantities/1/channel", "no channel \"/wheelset1/nope\"")) << dump(issues);
  EXPECT_FALSE(std::any_of(issues.begin(), issues.end(), [](const Issue& i) {
    return i.location.rfind("/quantities/2", 0) == 0;
  })) << dump(issues);
  EXPECT_EQ(issues.size(), 2u) << dump(issues);
}

TEST(Quantity, StatisticsOverAWindowAndValueAtATime) {
  const std::vector<double> t = {0, 0.1, 0.2, 0.3, 0.4};
  const std::vector<double> v = {1, -3, 2, 4, -1};
  Quantity q;
  q.statistic = Statistic::Max;
  EXPECT_EQ(statistic(t, v, q), 4);
  q.statistic = Statistic::Min;
  EXPECT_EQ(statistic(t, v, q), -3);
  q.statistic = Statistic::AbsMax;
  EXPECT_EQ(statistic(t, v, q), 4);
  q.statistic = Statistic::Mean;
  EXPECT_DOUBLE_EQ(statistic(t, v, q), 0.6);
  q.statistic = Statistic::Rms;
  EXPECT_DOUBLE_EQ(statistic(t, v, q), std::sqrt(31.0 / 5));
  q.from = 0.05;
  q.to = 0.25;
  q.statistic = Statistic::AbsMax;
  EXPECT_EQ(statistic(t, v, q), 3);
  q.statistic = Statistic::Mean;
  EXPECT_DOUBLE_EQ(statistic(t, v, q), -0.5);
  q.from = 1;
  q.to = 2;
  EXPECT_TRUE(std::isnan(statistic(t, v, q)));
  q = {};
  q.statistic = Statistic::Value;
  q.at = 0.25;
  EXPECT_DOUBLE_EQ(statistic(t, v, q), 3);
  q.at = 0.3;
  EXPECT_DOUBLE_EQ(statistic(t, v, q), 4);
  q.at = 0.5;
  EXPECT_TRUE(std::isnan(statistic(t, v, q)));
}

TEST(Quantity, NadalRatioIsTheOutwardLateralForceOverTheLoad) {
  const std::vector<double> fy = {1000, -2000, 500};
  const std::vector<double> fz = {-50000, -40000, 10};  // the wheel pushes the rail down; the last: lifted
  const auto left = nadalRatio(fy, fz, true);
  EXPECT_DOUBLE_EQ(left[0], 0.02);
  EXPECT_DOUBLE_EQ(left[1], -0.05);
  EXPECT_TRUE(std::isnan(left[2]));
  const auto right = nadalRatio(fy, fz, false);
  EXPECT_DOUBLE_EQ(right[1], 0.05);
  Quantity q;
  q.statistic = Statistic::Max;
  EXPECT_DOUBLE_EQ(statistic(std::vector<double>{0, 1, 2}, left, q), 0.02);  // the lifted sample is left out
}

TEST(StudyFolder, PlanIsWrittenOnceAndAnotherStudyIsRefused) {
  const fs::path dir = railflex::testing::scratchDir();
  const Study s = studyFromJson(minimalStudy(), studyPath());
  const auto variants = expandVariants(s);
  writePlan(dir, makePlan(s, variants));
  EXPECT_TRUE(fs::exists(runFolder(dir, 2) / "scenario.json"));
  const Plan plan = readPlan(dir);
  EXPECT_EQ(plan.variants, variants);
  EXPECT_EQ(plan.quantities.size(), 1u);
  EXPECT_EQ(railflex::readJsonFile(runFolder(dir, 2) / "scenario.json")["simulation"]["speed"], 7);
  EXPECT_NO_THROW(writePlan(dir, makePlan(s, variants)));  // the same study again: resumable
  json other = minimalStudy();
  other["variables"][0]["values"] = {3, 5, 8};
  const Study o = studyFromJson(other, studyPath());
  EXPECT_THROW(writePlan(dir, makePlan(o, expandVariants(o))), InputError);
  EXPECT_EQ(runStatus(dir, 0), "missing");
  const Table table = statusTable(dir);
  EXPECT_EQ(table.missing, 3u);
  writeTableCsv(table, dir / "t.csv");
  std::ifstream in(dir / "t.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "index,status,/simulation/speed,y_max,message");
}

TEST(StudyFile, TheExampleStudyIsValid) {
  const fs::path file = railflex::testing::sourceDir() / "examples" / "studies" / "klingel-speeds.json";
  const Study s = loadStudy(file);
  const auto variants = expandVariants(s);
  EXPECT_EQ(variants.size(), 15u);
  EXPECT_EQ(s.quantities.size(), 6u);
  const auto issues = validateVariants(s, variants);
  EXPECT_TRUE(issues.empty()) << dump(issues);
}
