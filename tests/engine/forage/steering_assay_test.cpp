// The steering assay (docs/foraging.md): its test against hand-computed cases, a food-blind
// walker that must not pass, an evolved steerer that must, and the same bits on any thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/forage/steering_assay.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"

namespace forage {
namespace {

const GrowthOptions& Growth() {
  static const GrowthOptions growth = GrowthOptions::FromDescription(DefaultDescription());
  return growth;
}

AssayReport Assay(const Genome& g, const AssaySettings& settings, unsigned threads = 2,
                  EvaluationSpec spec = {}) {
  Result<AssayReport> r =
      RunSteeringAssay(g, spec, settings, PhysicsConfig{}, Growth(), LocalEvaluator(threads));
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? *r : AssayReport{};
}

TEST(SignFlip, HandComputedCases) {
  // Every difference 0: every flipped sum is 0, at least the observed 0: p = 1 exactly.
  EXPECT_EQ(SignFlipPValue(std::vector<double>(40, 0.0), 1000, 1), 1.0);
  // Ten positive differences: only the all-plus assignment (1 in 1024) reaches the observed sum,
  // so p is about 1/1024 + 1/(permutations + 1).
  const double p = SignFlipPValue(std::vector<double>(10, 1.0), 20000, 1);
  EXPECT_GT(p, 0.0005);
  EXPECT_LT(p, 0.002);
  // (1, -1): of the four assignments the sums are 0, 2, -2, 0; three reach the observed 0.
  EXPECT_NEAR(SignFlipPValue({1.0, -1.0}, 20000, 1), 0.75, 0.02);
  // Ten negative differences: every assignment but the all-plus one exceeds the observed sum.
  EXPECT_GT(SignFlipPValue(std::vector<double>(10, -1.0), 20000, 1), 0.99);
}

TEST(SignFlip, KeyedBySeed) {
  const std::vector<double> d = {0.5, -0.2, 0.9, 0.1, -0.4, 0.3, 0.7, -0.1};
  EXPECT_EQ(SignFlipPValue(d, 5000, 3), SignFlipPValue(d, 5000, 3));
}

TEST(SteeringAssay, AFoodBlindWalkerDoesNotSteer) {
  // The reference walker's brain never reads the food sensors: ablated, it moves bit for bit
  // as intact, so every paired difference is 0 and p = 1, whichever way it walks.
  AssaySettings s;
  s.first_seed = 1;
  s.last_seed = 2;
  const AssayReport r = Assay(test::ReferenceWalker(), s);
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  EXPECT_FALSE(r.steers);
  EXPECT_EQ(r.p_value, 1.0);
  ASSERT_EQ(r.intact.size(), 8u);
  EXPECT_EQ(r.intact, r.ablated);
  EXPECT_NE(r.reading.find("does not steer"), std::string::npos);
}

TEST(SteeringAssay, AStage1SteererSteers) {
  // Evolved with the paper's stage 1 settings, whose protocol (10 m, 10 s, 0.1 % noise, the
  // built-in physics and description) is the default spec.
  const AssayReport r = Assay(test::Stage1Steerer(), AssaySettings{});
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  EXPECT_TRUE(r.steers) << r.reading;
  EXPECT_LT(r.p_value, 0.01);
  EXPECT_GE(r.directions_approached, 6u);
  EXPECT_GT(r.mean_intact, r.mean_ablated + 0.5);
  EXPECT_NE(r.reading.find("steers: approaches food in"), std::string::npos);
}

TEST(SteeringAssay, AFrozenAblationKeepsTheFirstBearing) {
  // Why decoy is the default: frozen sensors keep the bearing the steerer read when its brain
  // took control, which still points at the one food, so the frozen control approaches it as
  // well as the intact organism and the test cannot tell them apart.
  AssaySettings s;
  s.ablation = FoodAblation::kFrozen;
  const AssayReport r = Assay(test::Stage1Steerer(), s);
  ASSERT_TRUE(r.valid);
  EXPECT_FALSE(r.steers) << r.reading;
  EXPECT_GT(r.mean_ablated, 0.5);
}

TEST(SteeringAssay, SettingsOutOfRangeAreRefused) {
  AssaySettings s;
  s.directions = 3;
  EXPECT_FALSE(Validate(s).ok());
  s = {};
  s.first_seed = 5;
  s.last_seed = 4;
  EXPECT_NE(Validate(s).message().find("the last is below the first"), std::string::npos);
  s = {};
  s.alpha = 0;
  EXPECT_FALSE(Validate(s).ok());
}

TEST(SteeringAssay, SameBitsOnOneThreadAndTwo) {
  AssaySettings s;
  s.first_seed = 3;
  s.last_seed = 3;
  s.directions = 4;
  const AssayReport one = Assay(test::DemoForager(), s, 1);
  const AssayReport two = Assay(test::DemoForager(), s, 2);
  EXPECT_EQ(AssayJson(one, s), AssayJson(two, s));
  EXPECT_EQ(one.intact.size(), 4u);
}

}  // namespace
}  // namespace forage
