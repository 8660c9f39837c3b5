// Fitness (docs/protocol.md section 5) on trajectories computed by hand.
#include "engine/fitness/fitness.h"
#include "engine/fitness/fitness_function.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forage {
namespace {

TEST(ApproachReward, ProductOfOnePlusDeltaOverTwoToTheS) {
  ApproachReward first(1, 10.0);
  first.Step(9.5);  // delta 0.5: factor 1 + 0.5 / 2 = 1.25
  first.Step(9.0);
  EXPECT_NEAR(std::exp(first.log_reward()), 1.5625, 1e-15);
  EXPECT_EQ(first.steps(), 2u);

  ApproachReward second(2, 10.0);  // the reward halves with each food absorbed
  second.Step(9.0);                // factor 1 + 1 / 4
  EXPECT_NEAR(std::exp(second.log_reward()), 1.25, 1e-15);

  ApproachReward third(3, 10.0);
  third.Step(10.8);  // receding: 1 - 0.8 / 8
  EXPECT_NEAR(std::exp(third.log_reward()), 0.9, 1e-15);

  ApproachReward broken(1, 10.0);
  broken.Step(13.0);  // receding by more than 2^s in one step: the factor is 0
  EXPECT_EQ(std::exp(broken.log_reward()), 0.0);
}

SimulationRecord Record() {
  SimulationRecord r;
  r.log_w_s = {std::log(1.5625), std::log(1.25)};
  r.absorbed = 1;
  r.active_steps = 100;
  r.first_position = {0, 0};
  r.last_position = {0.3, 0.4};  // 0.5 m
  return r;
}

TEST(Fitness, ComponentsOfOneSimulation) {
  const SimulationScore s = ScoreSimulation(Record(), *FindFitnessFunction("a"));
  EXPECT_NEAR(s.w_l, 50.0, 1e-12);  // C = 100 times 0.5 m
  ASSERT_EQ(s.w_s.size(), 2u);
  EXPECT_NEAR(s.w_s[0], 1.5625, 1e-14);
  EXPECT_NEAR(s.w_s[1], 1.25, 1e-14);
  const double w_r = std::pow(1.1, 100);  // S (1 + 10 S / T)^T with S = 1, T = 100
  EXPECT_NEAR(s.w_r, w_r, w_r * 1e-13);
  EXPECT_NEAR(s.w, 50 * 1.5625 * 1.25 + w_r, w_r * 1e-13);
}

TEST(Fitness, BSkipsTheFirstFoodSource) {
  const SimulationScore s = ScoreSimulation(Record(), *FindFitnessFunction("b"));
  EXPECT_NEAR(s.w, 50 * 1.25 + std::pow(1.1, 100), 1e-9);
}

TEST(Fitness, CCountsFoodSources) {
  EXPECT_EQ(ScoreSimulation(Record(), *FindFitnessFunction("c")).w, 1.0);
  SimulationRecord a = Record(), b = Record();
  b.absorbed = 3;
  EXPECT_EQ(CombineScores({ScoreSimulation(a, *FindFitnessFunction("c")),
                           ScoreSimulation(b, *FindFitnessFunction("c"))},
                          {a, b}, *FindFitnessFunction("c")),
            4.0);
}

TEST(Fitness, LocomotionIsCappedAtOneMetre) {
  SimulationRecord r = Record();
  r.last_position = {3, 4};
  EXPECT_EQ(ScoreSimulation(r, *FindFitnessFunction("a")).w_l, 100.0);
}

TEST(Fitness, NothingAbsorbedMeansNoFoodReward) {
  SimulationRecord r = Record();
  r.absorbed = 0;
  r.log_w_s = {std::log(2.0)};
  const SimulationScore s = ScoreSimulation(r, *FindFitnessFunction("a"));
  EXPECT_EQ(s.w_r, 0.0);
  EXPECT_NEAR(s.w, 100.0, 1e-12);
}

TEST(Fitness, WrExactFormNotItsLimit) {
  SimulationRecord r = Record();
  r.absorbed = 3;
  r.active_steps = 53;
  const double exact = 3 * std::pow(1 + 30.0 / 53, 53);
  EXPECT_NEAR(ScoreSimulation(r, *FindFitnessFunction("a")).w_r, exact, exact * 1e-13);
  EXPECT_LT(exact, 3 * std::exp(30.0));  // (1 + x/T)^T stays below e^x
}

TEST(Fitness, GeometricMeanOverSimulations) {
  SimulationScore four, nine, zero;
  four.w = 4;
  four.log_w = std::log(4.0);
  nine.w = 9;
  nine.log_w = std::log(9.0);
  zero.w = 0;
  zero.log_w = -INFINITY;
  const std::vector<SimulationRecord> records(2);
  EXPECT_NEAR(CombineScores({four, nine}, records, *FindFitnessFunction("a")), 6.0, 1e-14);
  EXPECT_EQ(CombineScores({four, zero}, records, *FindFitnessFunction("a")), 0.0);
}

TEST(Fitness, HugeProductsAreFormedInLogSpace) {
  SimulationRecord r = Record();
  r.log_w_s = {700.0, 700.0};  // e^1400: a plain product would overflow
  r.absorbed = 0;
  const SimulationScore big = ScoreSimulation(r, *FindFitnessFunction("a"));
  EXPECT_NEAR(big.log_w, std::log(50.0) + 1400.0, 1e-9);
  EXPECT_TRUE(std::isinf(big.w));  // W itself does not fit a double...
  SimulationScore small;
  small.w = 0;  // ...nor does e^-1390, which underflows
  small.log_w = -1390.0;
  // ...but their geometric mean does: exp((log 50 + 1400 - 1390) / 2).
  const double mean =
      CombineScores({big, small}, std::vector<SimulationRecord>(2), *FindFitnessFunction("a"));
  EXPECT_NEAR(mean, std::exp((std::log(50.0) + 10.0) / 2), 1e-9);
}

TEST(Fitness, DivergedSimulationScoresZero) {
  SimulationRecord r = Record();
  r.diverged = true;
  EXPECT_EQ(ScoreSimulation(r, *FindFitnessFunction("a")).w, 0.0);
  EXPECT_EQ(CombineScores({ScoreSimulation(r, *FindFitnessFunction("c"))}, {r},
                          *FindFitnessFunction("c")),
            0.0);
}

}  // namespace
}  // namespace forage
