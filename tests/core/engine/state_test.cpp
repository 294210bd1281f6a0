// The run state (core/engine/state.h): a run advanced in chunks, or stopped and resumed, equals a straight
// run bit for bit; the state cannot be copied by accident and its snapshot shares nothing with the
// integrator.
#include <type_traits>

#include <gtest/gtest.h>

#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "test_support.h"

using namespace railflex;

namespace {

std::shared_ptr<const engine::Model> example(const char* name, double end_time) {
  auto document = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / name);
  document["simulation"]["end_time"] = end_time;
  return engine::Model::finalize(model::scenarioFromJson(document, name));
}

// Stops the run at the n-th poll of the stop flag, once.
class StopOnce : public Monitor {
 public:
  explicit StopOnce(int polls) : polls_(polls) {}
  bool stopRequested() const override { return ++count_ == polls_; }

 private:
  int polls_;
  mutable int count_ = 0;
};

void expectChunkedEqualsStraight(const char* name, double end_time, int chunks) {
  const auto model = example(name, end_time);
  Monitor monitor;
  engine::State straight = engine::initialState(*model);
  ASSERT_EQ(engine::advance(*model, straight, end_time, monitor), engine::AdvanceStatus::Reached);

  engine::State chunked = engine::initialState(*model);
  for (int i = 1; i <= chunks; ++i) engine::advance(*model, chunked, end_time * i / chunks, monitor);
  EXPECT_EQ(chunked.t, straight.t);
  EXPECT_EQ(chunked.x, straight.x) << name << ": chunked advance differs from the straight run";
  EXPECT_EQ(chunked.stats.steps, straight.stats.steps);

  engine::State resumed = engine::initialState(*model);
  StopOnce stop(7);
  ASSERT_EQ(engine::advance(*model, resumed, end_time, stop), engine::AdvanceStatus::Stopped);
  EXPECT_LT(resumed.stats.steps, straight.stats.steps);
  ASSERT_EQ(engine::advance(*model, resumed, end_time, monitor), engine::AdvanceStatus::Reached);
  EXPECT_EQ(resumed.x, straight.x) << name << ": a stopped and resumed run differs from the straight run";
}

}  // namespace

TEST(State, ChunkedAndResumedRunsEqualAStraightRun) {
  expectChunkedEqualsStraight("wheelset-s1002.json", 0.2, 20);
}

TEST(State, ChunkedAndResumedRunsEqualAStraightRunOnTheElasticTrack) {
  // The track model's own state (periodic update) is part of the run state too.
  expectChunkedEqualsStraight("elastic-track.json", 0.01, 10);
}

TEST(State, CannotBeCopiedAndItsSnapshotSharesNothing) {
  static_assert(!std::is_copy_constructible_v<engine::State>);
  static_assert(!std::is_copy_assignable_v<engine::State>);
  static_assert(std::is_nothrow_move_constructible_v<engine::State>);
  const auto model = example("wheelset-klingel.json", 0.2);
  Monitor monitor;
  engine::State state = engine::initialState(*model);
  engine::advance(*model, state, 0.1, monitor);
  const engine::StateSnapshot snapshot = state.snapshot();
  EXPECT_EQ(snapshot.t, state.t);
  EXPECT_EQ(snapshot.x, state.x);
  EXPECT_NE(snapshot.x.data(), state.x.data());
  engine::advance(*model, state, 0.2, monitor);  // the integrator goes on; the snapshot stays as it was
  EXPECT_EQ(snapshot.t, 0.1);
  EXPECT_NE(snapshot.x, state.x);
  EXPECT_LT(snapshot.stats.steps, state.stats.steps);
}
