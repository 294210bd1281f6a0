// The track object: defaults, strict validation with JSON pointers, CSV inputs with line-numbered errors.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/track/csv_table.h"
#include "core/track/elastic_track.h"
#include "core/track/irregularity.h"
#include "core/track/track_geometry.h"
#include "core/track/track_schema.h"

namespace railflex::track {
namespace {

using nlohmann::json;

std::vector<Issue> issuesOf(const json& j, const std::filesystem::path& base = ".") {
  try {
    readTrack(j, base, "t.json", "/track");
  } catch (const InputError& e) {
    return e.issues();
  }
  return {};
}

bool hasIssue(const std::vector<Issue>& issues, const std::string& location, const std::string& text) {
  for (const auto& i : issues)
    if (i.location == location && i.message.find(text) != std::string::npos) return true;
  return false;
}

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "railflex_track_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(TrackSchema, DefaultsFillEveryField) {
  const auto d = readTrack(json{{"route", {{"elements", {{{"type", "straight"}, {"length", 100}}}}}}}, ".", "t.json");
  EXPECT_EQ(d.model.type, TrackModelType::Rigid);
  EXPECT_DOUBLE_EQ(d.route.gauge, 1.435);
  EXPECT_DOUBLE_EQ(d.model.elastic.sleeper_spacing, 0.6);
  EXPECT_DOUBLE_EQ(d.model.elastic.rail.I_vertical, 3038.3e-8);
  EXPECT_EQ(d.irregularities.source, IrregularitySource::None);
  EXPECT_EQ(trackSchema().name, "track");
}

TEST(TrackSchema, ReportsEveryProblemWithItsPointer) {
  const json j = {{"route",
                   {{"elements",
                     {{{"type", "curve"}, {"length", 100}},
                      {{"type", "straight"}, {"length", -1}},
                      {{"type", "spiral"}, {"length", 10}}}}}},
                  {"model", {{"type", "elastic"}, {"elastic", {{"element_length", 0.25}, {"colour", 1}}}}}};
  const auto issues = issuesOf(j);
  EXPECT_TRUE(hasIssue(issues, "/track/route/elements/1/length", "> 0")) << issues.size();
  EXPECT_TRUE(hasIssue(issues, "/track/route/elements/2/type", "straight"));
  EXPECT_TRUE(hasIssue(issues, "/track/model/elastic/colour", "unknown field"));
}

TEST(TrackSchema, CurveNeedsRadiusAndSpacingMustBeMultipleOfElement) {
  const json j = {{"route", {{"elements", {{{"type", "curve"}, {"length", 100}}}}}},
                  {"model", {{"elastic", {{"element_length", 0.25}}}}}};
  const auto issues = issuesOf(j);
  EXPECT_TRUE(hasIssue(issues, "/track/route/elements/0/radius", "needs \"radius\""));
  EXPECT_TRUE(hasIssue(issues, "/track/model/elastic/element_length", "whole multiple"));
  EXPECT_TRUE(hasIssue(issuesOf(json::object()), "/track/route", "expected a route"));
}

TEST(TrackSchema, RouteTableFileWithBadLineNamesTheLine) {
  writeFile("route_bad.csv", "# comment\ns,curvature,cant\n0,0,0\n10,0.001,abc\n");
  try {
    readTrack(json{{"route", {{"table_file", "route_bad.csv"}}}},
              std::filesystem::temp_directory_path() / "railflex_track_test", "t.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].location, "line 4");
    EXPECT_NE(e.issues()[0].message.find("column \"cant\""), std::string::npos);
  }
  writeFile("route.csv", "s,curvature,cant\n0,0,0\n50,0.002,0.05\n100,0.002,0.05\n");
  const auto d = readTrack(json{{"route", {{"table_file", "route.csv"}}}},
                           std::filesystem::temp_directory_path() / "railflex_track_test", "t.json");
  const auto g = buildTrackGeometry(d);
  EXPECT_DOUBLE_EQ(g.alignment.length(), 100.0);
  EXPECT_DOUBLE_EQ(g.alignment.evaluate(25).curvature, 0.001);
}

TEST(TrackSchema, CsvErrors) {
  EXPECT_THROW(parseCsvTable("", "f.csv", {"s"}), InputError);
  EXPECT_THROW(parseCsvTable("s,x\n1,2,3\n", "f.csv", {"s"}), InputError);
  EXPECT_THROW(parseCsvTable("x\n1\n", "f.csv", {"s"}), InputError);
  EXPECT_THROW(parseCsvTable("s,foo\n1,2\n", "f.csv", {"s"}, {"s", "bar"}), InputError);
  try {
    const auto t = parseCsvTable("s;v\n0;1\n2;3\n1;4\n", "f.csv", {"s"});
    requireIncreasing(t, "s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].location, "line 4");
  }
}

TEST(TrackSchema, MeasuredIrregularitiesRailWiseAndPrimary) {
  const auto f = writeFile(
      "meas.csv", "s,vertical_left,vertical_right,alignment\n0,0.001,-0.001,0\n1,0.003,0.001,0.002\n2,0,0,0\n");
  const auto irr = Irregularities::fromCsv(f.string());
  const auto p = irr.evaluate(1.0);
  EXPECT_NEAR(p.verticalLeft(), 0.003, 1e-15);
  EXPECT_NEAR(p.verticalRight(), 0.001, 1e-15);
  EXPECT_NEAR(p.lateralLeft(), 0.002, 1e-15);
  const auto bad = writeFile("meas_bad.csv", "s,vertical_left,vertical\n0,0,0\n1,0,0\n");
  EXPECT_THROW(Irregularities::fromCsv(bad.string()), InputError);
  const auto bad2 = writeFile("meas_bad2.csv", "s,vertical_left\n0,0\n1,0\n");
  EXPECT_THROW(Irregularities::fromCsv(bad2.string()), InputError);
}

TEST(TrackSchema, ElasticModelParametersReachTheTrack) {
  const json j = {{"route", {{"elements", {{{"type", "straight"}, {"length", 50}}}}}},
                  {"model",
                   {{"type", "elastic"},
                    {"elastic",
                     {{"rail", {{"section", "UIC60"}, {"E", 2.0e11}}},
                      {"pad", {{"vertical_stiffness", 1.2e9}}},
                      {"sleepers", 11},
                      {"element_length", 0.3},
                      {"ends", "pinned"}}}}}};
  const auto d = readTrack(j, ".", "t.json");
  ASSERT_EQ(d.model.type, TrackModelType::Elastic);
  const auto& e = d.model.elastic;
  EXPECT_DOUBLE_EQ(e.rail.E, 2.0e11);
  EXPECT_DOUBLE_EQ(e.rail.I_vertical, 3055e-8);  // from the UIC60 section
  EXPECT_DOUBLE_EQ(e.pad.vertical_stiffness, 1.2e9);
  EXPECT_EQ(e.ends, EndCondition::Pinned);
  const ElasticTrack t(e, d.route.rail_distance);
  // Pinned ends keep the rotations: 2 rails x 21 nodes x 5 DOFs - 2 x 2 ends x 3 + 11 sleepers x 3.
  EXPECT_EQ(t.dofs(), 2 * 21 * 5 - 12 + 33);
}

TEST(TrackSchema, UserPsdTableInterpolatesLogLogAndSynthesizes) {
  const auto f = writeFile("psd.csv", "wavenumber,vertical,gauge\n0.1,1e-5,1e-7\n1,1e-7,1e-7\n10,1e-9,1e-8\n");
  const auto psd = IrregularityPsd::fromCsv(f.string());
  EXPECT_NEAR(psd(Channel::Vertical, std::sqrt(0.1)), 1e-6, 1e-15);  // log-log midpoint
  EXPECT_DOUBLE_EQ(psd(Channel::Vertical, 0.05), 0.0);               // outside the table
  EXPECT_DOUBLE_EQ(psd(Channel::Alignment, 1.0), 0.0);               // channel not given
  const auto d =
      readTrack(json{{"route", {{"elements", {{{"type", "straight"}, {"length", 500}}}}}},
                     {"irregularities", {{"source", "psd"}, {"spectrum", "table"}, {"table_file", "psd.csv"}}}},
                f.parent_path(), "t.json");
  const auto g = buildTrackGeometry(d);
  EXPECT_FALSE(g.irregularities.empty());
  EXPECT_NE(g.irregularities.evaluate(100).value[0], 0.0);
  EXPECT_EQ(g.irregularities.evaluate(100).value[1], 0.0);
  const auto bad = writeFile("psd_bad.csv", "wavenumber,vertical\n0.1,1e-5\n1,-1\n");
  try {
    IrregularityPsd::fromCsv(bad.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].location, "line 3");
  }
  EXPECT_TRUE(hasIssue(issuesOf(json{{"route", {{"elements", {{{"type", "straight"}, {"length", 5}}}}}},
                                     {"irregularities", {{"source", "psd"}, {"spectrum", "table"}}}}),
                       "/track/irregularities/table_file", "needs"));
}

TEST(TrackSchema, ScenarioTrackWithoutRouteIsAStraightOfItsLength) {
  const auto d = readScenarioTrack(json{{"length", 250.0}, {"rail_head_radius", 0.2}}, ".", "s.json");
  ASSERT_EQ(d.route.elements.size(), 1u);
  EXPECT_EQ(d.route.elements[0].type, RouteElementType::Straight);
  EXPECT_DOUBLE_EQ(d.route.elements[0].length, 250.0);
  EXPECT_DOUBLE_EQ(d.rail_head_radius, 0.2);
  EXPECT_DOUBLE_EQ(d.length, 250.0);
  // Errors of a scenario's track point below /track.
  try {
    readScenarioTrack(json{{"length", -1.0}}, ".", "s.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(hasIssue(e.issues(), "/track/length", "> 0"));
  }
}

}  // namespace
}  // namespace railflex::track
