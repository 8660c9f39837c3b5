// The protocol's defences against results that a control also reaches (docs/protocol.md
// section 3, docs/foraging.md): food placed only once the brain takes control, one solver
// shuffle seed per evaluation, and food-sensor ablations that leave a food-blind body alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "engine/genome/description.h"
#include "engine/genome/test_genomes.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/evaluator.h"

namespace forage {
namespace {

const GrowthOptions& Growth() {
  static const GrowthOptions growth = GrowthOptions::FromDescription(DefaultDescription());
  return growth;
}

EvaluationResult EvaluateOk(const Genome& g, const EvaluationSpec& spec,
                            const TraceSink* trace = nullptr, const Knockout* knockout = nullptr,
                            const GrowthOptions& growth = Growth()) {
  Result<EvaluationResult> r = Evaluate(g, spec, PhysicsConfig{}, growth, trace, knockout);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? *r : EvaluationResult{};
}

// A tower built to fall toward +x: a 4 m pole standing on a 0.3 m base, with a 2 m arm near the
// top of its +x face. Its centre of mass stands beyond the base's edge, so it topples toward +x
// while the brain is off (its root travels about 3 m); its brain merely holds the arm's joint.
// Blocks this tall need growth options beyond the built-in description's 1 m.
Genome Faller() {
  Genome g = test::TwoBlocks();
  g.nodes[0].size = {0.3, 0.3, 4.0};
  g.nodes[0].connections[0].v = 0.9;  // near the top of the +x face
  g.nodes[1].size = {2.0, 0.5, 0.5};
  return g;
}

const GrowthOptions& TallGrowth() {
  static const GrowthOptions growth = [] {
    GrowthOptions g = Growth();
    g.max_extent = 10.0;
    return g;
  }();
  return growth;
}

EvaluationResult EvaluateFaller(const EvaluationSpec& spec, const TraceSink* trace = nullptr) {
  return EvaluateOk(Faller(), spec, trace, nullptr, TallGrowth());
}

EvaluationSpec ForwardFood(double distance) {
  EvaluationSpec spec;
  spec.directions = 1;  // the food straight ahead, +x: where the faller falls
  spec.noise = 0;
  spec.food_distance = distance;
  spec.timer = 1.0;
  return spec;
}

TEST(Activation, AFallerReallyFallsTowardItsFood) {
  // The control of the tests below: under the protocol of engine 4 (food placed at birth) the
  // faller arrives more than 1 m closer to its food when the brain takes control.
  EvaluationSpec spec = ForwardFood(10.0);
  spec.first_food_from = FoodAnchor::kBirth;
  const EvaluationResult r = EvaluateFaller(spec);
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  const SimulationResult& s = r.simulations[0];
  EXPECT_GT(s.first_position[0], 2.0) << "the faller did not fall toward +x";
  EXPECT_LT(s.episodes[0].start_distance, 8.0);
}

TEST(Activation, FoodStandsAtItsDistanceWhenTheBrainTakesControl) {
  std::vector<TraceRow> rows;
  const TraceSink sink = [&](const TraceRow& row) { rows.push_back(row); };
  const EvaluationResult r = EvaluateFaller(ForwardFood(10.0), &sink);
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  const SimulationResult& s = r.simulations[0];
  ASSERT_EQ(s.foods.size(), 1u);
  // Exactly 10 m straight ahead of where the fall left the root (no noise).
  EXPECT_EQ(s.foods[0][0], s.first_position[0] + 10.0);
  EXPECT_EQ(s.foods[0][1], s.first_position[1]);
  EXPECT_EQ(s.episodes[0].start_distance, 10.0);
  // While the brain is off there is no food at all: no distance, nothing absorbed.
  const size_t settle = SettleSteps(ForwardFood(10.0), PhysicsConfig{});
  ASSERT_GT(rows.size(), settle);
  for (size_t i = 0; i < settle; ++i) {
    EXPECT_FALSE(rows[i].active) << i;
    EXPECT_TRUE(std::isnan(rows[i].food_x)) << i;
    EXPECT_TRUE(std::isnan(rows[i].distance)) << i;
    EXPECT_FALSE(rows[i].absorbed) << i;
    EXPECT_EQ(rows[i].foods_absorbed, 0u) << i;
  }
  EXPECT_TRUE(rows[settle].active);
  EXPECT_EQ(rows[settle].food_x, s.foods[0][0]);
}

TEST(Activation, FallingIntoTheAbsorptionRadiusWinsNothing) {
  // Food 4 m ahead: the faller of engine 4 lands within the 2 m radius and absorbs it on its
  // first active step; placed at activation, the food is 4 m away whatever the fall did.
  EvaluationSpec birth = ForwardFood(4.0);
  birth.first_food_from = FoodAnchor::kBirth;
  const EvaluationResult cheated = EvaluateFaller(birth);
  ASSERT_TRUE(cheated.valid);
  EXPECT_EQ(cheated.simulations[0].foods_absorbed, 1u) << "the control did not cheat";
  EXPECT_LE(cheated.simulations[0].episodes[0].start_distance, 2.0);

  const EvaluationResult honest = EvaluateFaller(ForwardFood(4.0));
  ASSERT_TRUE(honest.valid);
  const SimulationResult& s = honest.simulations[0];
  EXPECT_EQ(s.episodes[0].start_distance, 4.0);
  EXPECT_EQ(s.foods_absorbed, 0u);
  // W_l counts from activation: the 3 m fall is not locomotion.
  EXPECT_LT(std::hypot(s.last_position[0] - s.first_position[0],
                       s.last_position[1] - s.first_position[1]),
            1.0);
}

// The reference walker's brain never reads its food sensors: it is food-blind.
TEST(ShuffleSeed, AFoodBlindBodyMovesTheSameInEverySimulationOfAnEvaluation) {
  const Genome walker = test::ReferenceWalker();
  ASSERT_EQ(ReadsFoodSensors(walker, EvaluationSpec{}, Growth()), std::optional<bool>(false));
  EvaluationSpec spec;  // four directions
  spec.timer = 4.0;
  const EvaluationResult shared = EvaluateOk(walker, spec);
  ASSERT_EQ(shared.simulations.size(), 4u);
  for (const SimulationResult& s : shared.simulations) {
    EXPECT_EQ(s.trajectory_hash, shared.simulations[0].trajectory_hash) << s.index;
    EXPECT_EQ(s.last_position, shared.simulations[0].last_position) << s.index;
    EXPECT_EQ(s.score.w_l, shared.simulations[0].score.w_l) << s.index;
  }
  // The control: with a seed per simulation (engine 4), the same body walks four paths.
  spec.shuffle = ShuffleScope::kSimulation;
  const EvaluationResult own = EvaluateOk(walker, spec);
  bool any_differs = false;
  for (const SimulationResult& s : own.simulations)
    any_differs |= s.trajectory_hash != own.simulations[0].trajectory_hash;
  EXPECT_TRUE(any_differs);
}

TEST(Ablation, NamesRoundTrip) {
  for (FoodAblation a : {FoodAblation::kZero, FoodAblation::kFrozen, FoodAblation::kDecoy})
    EXPECT_EQ(ParseFoodAblation(Name(a)), std::optional<FoodAblation>(a));
  EXPECT_FALSE(ParseFoodAblation("none").has_value());
}

TEST(Ablation, EveryModeLeavesAFoodBlindBodyBitForBit) {
  const Genome walker = test::ReferenceWalker();
  EvaluationSpec spec;
  spec.timer = 3.0;
  const EvaluationResult intact = EvaluateOk(walker, spec);
  for (FoodAblation mode : {FoodAblation::kZero, FoodAblation::kFrozen, FoodAblation::kDecoy}) {
    const Knockout blind{{}, true, mode};
    const EvaluationResult ablated = EvaluateOk(walker, spec, nullptr, &blind);
    EXPECT_EQ(ablated.trajectory_hash, intact.trajectory_hash) << Name(mode);
    EXPECT_EQ(ablated.fitness, intact.fitness) << Name(mode);
  }
}

TEST(Ablation, EachModeFeedsTheFoodSensorsWhatItSays) {
  // The demo forager reads its food sensors; the three modes must each change what it does,
  // and differently.
  const Genome forager = test::DemoForager();
  ASSERT_EQ(ReadsFoodSensors(forager, EvaluationSpec{}, Growth()), std::optional<bool>(true));
  EvaluationSpec spec;
  spec.timer = 3.0;
  const uint64_t intact = EvaluateOk(forager, spec).trajectory_hash;
  std::vector<uint64_t> seen{intact};
  for (FoodAblation mode : {FoodAblation::kZero, FoodAblation::kFrozen, FoodAblation::kDecoy}) {
    const Knockout blind{{}, true, mode};
    const uint64_t h = EvaluateOk(forager, spec, nullptr, &blind).trajectory_hash;
    for (uint64_t other : seen) EXPECT_NE(h, other) << Name(mode);
    seen.push_back(h);
  }
}

TEST(Ablation, SameBitsOnManyThreads) {
  const Genome forager = test::DemoForager();
  EvaluationSpec spec;
  spec.timer = 2.0;
  const Knockout frozen{{}, true, FoodAblation::kFrozen};
  const Knockout decoy{{}, true, FoodAblation::kDecoy};
  std::vector<EvaluationJob> jobs;
  for (int i = 0; i < 4; ++i) {
    jobs.push_back({&forager, spec, &frozen});
    jobs.push_back({&forager, spec, &decoy});
  }
  std::vector<uint64_t> serial;
  for (const EvaluationJob& j : jobs)
    serial.push_back(EvaluateOk(*j.genome, j.spec, nullptr, j.knockout).trajectory_hash);
  Result<std::vector<EvaluationResult>> parallel =
      LocalEvaluator(2).EvaluateAll(jobs, PhysicsConfig{}, Growth());
  ASSERT_TRUE(parallel.ok()) << parallel.status().message();
  for (size_t i = 0; i < jobs.size(); ++i)
    EXPECT_EQ((*parallel)[i].trajectory_hash, serial[i]) << i;
}

}  // namespace
}  // namespace forage
