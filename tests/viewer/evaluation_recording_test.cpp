// The viewer's recording of an evaluation: one frame per physics step (the activation
// sequence's settle_time / dt steps, then the steps the evaluation counts), the page opening on
// the first simulation that absorbs food, refusals before simulating, the store check's words,
// and the same page bytes from any thread.
#include "viewer/evaluation_recording.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "engine/genome/description.h"
#include "engine/genome/test_genomes.h"
#include "viewer/watch_page.h"

namespace forage::viewer {
namespace {

const GrowthOptions& Growth() {
  static const GrowthOptions growth = GrowthOptions::FromDescription(DefaultDescription());
  return growth;
}

// The stage-1 steerer reaches a food 5 m away within 30 s only toward 135 degrees, the fourth
// of eight directions (tests/cli/watch_test.sh measures the same through the command).
EvaluationSpec EightDirections() {
  EvaluationSpec spec;
  spec.directions = 8;
  spec.food_distance = 5;
  spec.timer = 30;
  return spec;
}

TEST(EvaluationRecording, OneFramePerStepAndEveryBlockPosed) {
  const EvaluationSpec spec;  // 4 directions, 10 s timers, 2 s activation sequence
  const PhysicsConfig physics;
  Result<RecordedEvaluation> r =
      RecordEvaluation(test::ReferenceWalker(), spec, physics, Growth(), nullptr, std::nullopt);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->recording.simulations.size(), 4u);
  const uint32_t settle = static_cast<uint32_t>(spec.settle_time / physics.dt + 0.5);  // 100
  EXPECT_EQ(settle, 100u);
  for (size_t k = 0; k < 4; ++k) {
    const WatchSimulation& s = r->recording.simulations[k];
    EXPECT_EQ(s.settle_steps, settle);
    EXPECT_EQ(s.frames(), settle + r->result.simulations[k].steps) << "simulation " << k;
    EXPECT_EQ(s.poses.size(), s.frames() * s.blocks * 7);
    EXPECT_EQ(s.blocks, r->recording.block_sizes.size());
    EXPECT_EQ(s.foods.front().appear_step, settle + 1);  // the first food appears at activation
  }
  EXPECT_EQ(r->recording.fitness, r->result.fitness);
  EXPECT_EQ(r->recording.dt, physics.dt);
}

TEST(EvaluationRecording, OpensOnTheFirstSimulationThatAbsorbsFood) {
  Result<RecordedEvaluation> r = RecordEvaluation(test::Stage1Steerer(), EightDirections(),
                                                  PhysicsConfig{}, Growth(), nullptr, std::nullopt);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->recording.initial_simulation, 3u);
  EXPECT_EQ(r->result.simulations[3].foods_absorbed, 1u);
  ASSERT_TRUE(r->recording.simulations[3].foods[0].absorbed_at.has_value());
  // The second food appears at the step the first was absorbed.
  EXPECT_EQ(r->recording.simulations[3].foods[1].appear_step,
            *r->recording.simulations[3].foods[0].absorbed_at);
  Result<RecordedEvaluation> chosen = RecordEvaluation(test::Stage1Steerer(), EightDirections(),
                                                       PhysicsConfig{}, Growth(), nullptr, 0u);
  ASSERT_TRUE(chosen.ok());
  EXPECT_EQ(chosen->recording.initial_simulation, 0u);
}

TEST(EvaluationRecording, RefusesBeforeSimulating) {
  Result<RecordedEvaluation> r = RecordEvaluation(test::ReferenceWalker(), EvaluationSpec{},
                                                  PhysicsConfig{}, Growth(), nullptr, 4u);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("--sim 4: the evaluation has simulations 0..3"),
            std::string::npos)
      << r.status().message();
  EvaluationSpec huge;
  huge.directions = 8;
  huge.foods_per_simulation = 1000;
  huge.timer = 600;
  Result<RecordedEvaluation> big = RecordEvaluation(test::ReferenceWalker(), huge, PhysicsConfig{},
                                                    Growth(), nullptr, std::nullopt);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.status().code(), Status::Code::kLimitExceeded);
  EXPECT_NE(big.status().message().find("more than a page can carry"), std::string::npos);
}

TEST(EvaluationRecording, CheckAgainstStoreSaysWhetherTheTrajectoryMatches) {
  WatchRecording recording;
  EXPECT_TRUE(CheckAgainstStore(recording, "00ff", "00ff", "generation 2 of run 1"));
  EXPECT_EQ(recording.check, "trajectory 00ff matches the store (generation 2 of run 1)");
  EXPECT_FALSE(recording.check_failed);
  EXPECT_FALSE(CheckAgainstStore(recording, "00ff", "0000", "generation 2 of run 1"));
  EXPECT_EQ(recording.check, "the trajectory differs from the store (stored 0000, simulated 00ff)");
  EXPECT_TRUE(recording.check_failed);
  // The page carries the words, escaped for a script element.
  recording.check = "</script><b>";
  const std::string page = WatchPage(recording);
  EXPECT_NE(page.find("\"check\": \"\\u003c/script>\\u003cb>\""), std::string::npos);
  EXPECT_NE(page.find("\"check_failed\": true"), std::string::npos);
}

// The same evaluation recorded on two threads at once gives the same page, byte for byte.
TEST(EvaluationRecording, SamePageBytesOnAnyThread) {
  auto page = [] {
    Result<RecordedEvaluation> r = RecordEvaluation(
        test::Stage1Steerer(), EightDirections(), PhysicsConfig{}, Growth(), nullptr, std::nullopt);
    return r.ok() ? WatchPage(r->recording) : r.status().message();
  };
  const std::string here = page();
  std::string a, b;
  std::thread first([&] { a = page(); });
  std::thread second([&] { b = page(); });
  first.join();
  second.join();
  EXPECT_EQ(a, here);
  EXPECT_EQ(b, here);
  EXPECT_GT(here.size(), 100000u);  // three.js and the frames are in it
}

}  // namespace
}  // namespace forage::viewer
