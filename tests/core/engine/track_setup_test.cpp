// The scenario's track object in the engine: every problem reported with its JSON pointer at once, track
// models that the engine does not run rejected clearly, the rail channels present, the track round-trips.
#include <gtest/gtest.h>

#include "core/engine/model.h"
#include "core/engine/vehicle_builder.h"
#include "core/model/scenario.h"
#include "core/model/scenario_schema.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;

namespace {
json scenario(const json& track) {
  return {{"format", "railflex-scenario"},
          {"version", 1},
          {"vehicle", {{"wheelsets", {{{"name", "ws"}, {"mass", 1500}, {"inertia", {800, 120, 800}}}}}}},
          {"track", track}};
}

bool has(const std::vector<Issue>& issues, const std::string& location, const std::string& text) {
  for (const auto& i : issues)
    if (i.location == location && i.message.find(text) != std::string::npos) return true;
  return false;
}

std::vector<Issue> finalizeIssues(const json& doc) {
  try {
    engine::Model::finalize(model::scenarioFromJson(doc, "case.json"));
  } catch (const InputError& e) {
    return e.issues();
  }
  return {};
}
}  // namespace

TEST(TrackSetup, ElasticTrackTooShortForTheVehicleIsRejectedClearly) {
  const auto issues = finalizeIssues(scenario({{"model", {{"type", "elastic"}, {"elastic", {{"sleepers", 8}}}}}}));
  EXPECT_TRUE(has(issues, "/track/model/elastic/sleepers", "too short for the wheelsets")) << issues.size();
  EXPECT_TRUE(finalizeIssues(scenario({{"model", {{"type", "elastic"}}}})).empty());
}

TEST(TrackSetup, MasslessRailNeedsDamping) {
  const auto issues =
      finalizeIssues(scenario({{"model", {{"type", "massless"}, {"massless", {{"vertical_damping", 0}}}}}}));
  EXPECT_TRUE(has(issues, "/track/model/massless", "damping > 0"));
}

TEST(TrackSetup, EveryProblemOfTrackAndVehicleAtOnce) {
  json doc = scenario({{"route", {{"elements", {{{"type", "curve"}, {"length", 100}}}}}}});
  doc["vehicle"]["wheelsets"][0]["mass"] = -1;
  // Schema error elsewhere: the track's own checks still run.
  auto issues = engine::checkScenarioDocument(doc, "case.json");
  EXPECT_TRUE(has(issues, "/vehicle/wheelsets/0/mass", ">= 0"));
  EXPECT_TRUE(has(issues, "/track/route/elements/0/radius", "a curve needs"));
  // A schema error inside the track is reported once, by the schema.
  doc["track"]["route"]["elements"][0]["radius"] = "big";
  issues = engine::checkScenarioDocument(doc, "case.json");
  EXPECT_TRUE(has(issues, "/track/route/elements/0/radius", "expected a number"));
  int count = 0;
  for (const auto& i : issues) count += i.location == "/track/route/elements/0/radius";
  EXPECT_EQ(count, 1);
  // Valid vehicle, bad track file: found by the engine's check.
  doc = scenario({{"irregularities", {{"source", "measured"}, {"file", "missing.csv"}}}});
  EXPECT_FALSE(engine::checkScenarioDocument(doc, "case.json").empty());
}

TEST(TrackSetup, RailChannelsAndTrackRoundTrip) {
  const json track = {{"route",
                       {{"elements",
                         {{{"type", "straight"}, {"length", 10}},
                          {{"type", "curve"}, {"length", 50}, {"radius", 400}, {"cant", 0.05}}}}}},
                      {"model", {{"type", "inertial"}}}};
  const auto s = model::scenarioFromJson(scenario(track));
  EXPECT_EQ(s.track.model, "inertial");
  EXPECT_DOUBLE_EQ(s.track.sleeper_spacing, 0.6);
  EXPECT_EQ(model::toJson(model::scenarioFromJson(model::toJson(s))), model::toJson(s));
  EXPECT_EQ(model::toJson(s)["track"]["route"]["elements"][1]["radius"], 400);
  const auto m = engine::Model::finalize(s);
  for (const char* c : {"/ws/rail/left/y", "/ws/rail/left/z", "/ws/rail/right/fy", "/ws/rail/right/fz"})
    EXPECT_GE(engine::findChannel(m->channels(), c), 0) << c;
  EXPECT_EQ(m->system().stateSize(), 2 * m->system().tree().coordinateCount() + 2 * 3);  // rail body y, z, roll
}

TEST(TrackSetup, ReferenceDocumentsTheTrackFields) {
  const auto md = model::scenarioReferenceMarkdown();
  for (const char* section : {"### scenario / track / route", "### scenario / track / model / inertial",
                              "### scenario / track / irregularities", "`rail_head_radius`"})
    EXPECT_NE(md.find(section), std::string::npos) << section;
}
