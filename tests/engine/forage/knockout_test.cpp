// Knockout analysis on genomes whose wiring is known: silencing the pacemaker that drives the
// only motor changes the walk, silencing a neuron nothing reads changes nothing, and the food
// sensors matter exactly when a motor reads them. The same bits on 1 and 2 threads.
#include "engine/forage/knockout.h"

#include <gtest/gtest.h>

#include "engine/genome/test_genomes.h"

namespace forage {
namespace {

GrowthOptions Growth() {
  GrowthOptions o;
  o.block_cap = 32;
  return o;
}

EvaluationSpec Spec() {
  EvaluationSpec spec;
  spec.directions = 1;
  spec.timer = 2.0;
  return spec;
}

TEST(Knockout, ThePacemakerMattersAndAnUnreadNeuronDoesNot) {
  Genome g = test::TwoBlocks();  // the leg's motor reads the root's Wave (neuron 0)
  Neuron unread;
  unread.type = NeuronType::kConstant;
  unread.params = {0.5};
  g.nodes[0].neurons.push_back(unread);  // neuron 1: nothing reads it
  Result<KnockoutReport> r =
      ComputeKnockouts(g, Spec(), PhysicsConfig{}, Growth(), LocalEvaluator(1));
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->valid) << r->invalid_reason;
  ASSERT_EQ(r->knockouts.size(), 3u);  // two neurons, then the food sensors
  EXPECT_EQ(r->knockouts[0].type, NeuronType::kWave);
  EXPECT_EQ(r->knockouts[0].block, 0);
  EXPECT_NE(r->knockouts[0].trajectory_hash, r->trajectory_hash) << "the pacemaker is neutral?";
  EXPECT_EQ(r->knockouts[1].trajectory_hash, r->trajectory_hash);
  EXPECT_EQ(r->knockouts[1].fitness, r->fitness);
  // The Wave's input is the food distance (weight 0.5): without it the phase changes.
  EXPECT_TRUE(r->knockouts[2].food_sensors);
  EXPECT_NE(r->knockouts[2].trajectory_hash, r->trajectory_hash);
}

TEST(Knockout, FoodSensorsThatNothingReadsAreNeutral) {
  Genome g = test::TwoBlocks();
  g.nodes[0].neurons[0].inputs[0].weight = 0.0;  // the Wave no longer hears the food distance
  g.nodes[0].neurons[0].inputs[0] = {SourceKind::kSensor, Scope::kSelf, 0, 0, 1.0};  // contact
  Result<KnockoutReport> r =
      ComputeKnockouts(g, Spec(), PhysicsConfig{}, Growth(), LocalEvaluator(1));
  ASSERT_TRUE(r.ok() && r->valid);
  EXPECT_EQ(r->knockouts.back().trajectory_hash, r->trajectory_hash);
}

TEST(Knockout, TheSameBitsOnAnyThreadCount) {
  const Genome g = test::TwoBlocks();
  Result<KnockoutReport> one =
      ComputeKnockouts(g, Spec(), PhysicsConfig{}, Growth(), LocalEvaluator(1));
  Result<KnockoutReport> two =
      ComputeKnockouts(g, Spec(), PhysicsConfig{}, Growth(), LocalEvaluator(2));
  ASSERT_TRUE(one.ok() && two.ok());
  ASSERT_EQ(one->knockouts.size(), two->knockouts.size());
  EXPECT_EQ(one->trajectory_hash, two->trajectory_hash);
  for (size_t i = 0; i < one->knockouts.size(); ++i) {
    EXPECT_EQ(one->knockouts[i].trajectory_hash, two->knockouts[i].trajectory_hash) << i;
    EXPECT_EQ(one->knockouts[i].fitness, two->knockouts[i].fitness) << i;
  }
}

}  // namespace
}  // namespace forage
