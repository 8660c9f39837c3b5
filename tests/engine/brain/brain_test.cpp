#include "engine/brain/brain.h"

#include <gtest/gtest.h>

#include "engine/genome/test_genomes.h"

namespace forage {
namespace {

GrowthOptions Options() {
  GrowthOptions o;
  o.block_cap = 32;
  return o;
}

TEST(Brain, ResolvesTheHandGenome) {
  const Genome g = test::TwoBlocks();
  const Phenotype p = Grow(g, Options());
  const Brain brain = Brain::Build(g, p);
  EXPECT_EQ(brain.neuron_count(), 1u);    // the root's Wave; the leg has no neurons
  EXPECT_EQ(brain.effector_count(), 1u);  // one hinge DOF
  EXPECT_EQ(brain.EffectorBlock(0), 1u);
  EXPECT_EQ(brain.sensor_count(), 3u * 2 + 2);
  EXPECT_TRUE(brain.HasSensorToEffectorPath());  // distance -> Wave -> leg effector

  // The leg's effector reads its parent's neuron 0 with weight -2.
  std::vector<double> sensors(brain.sensor_count(), 0.0);
  Brain running = brain;
  running.Update(sensors, BrainClock{0.5, 0.01});  // Wave period 1.5, phase 0.25, input 0
  const double wave = running.outputs()[0];
  EXPECT_NEAR(wave, std::sin(2 * 3.14159265358979323846 * 0.5 / 1.5 + 0.25), 1e-15);
  EXPECT_NEAR(running.Effector(0, sensors), -2 * wave, 1e-15);
}

TEST(Brain, UpdatesAreSynchronous) {
  Genome g = test::TwoBlocks();
  Neuron reader;  // neuron 0: reads neuron 1's previous output
  reader.type = NeuronType::kSum;
  reader.inputs = {{SourceKind::kNeuron, Scope::kSelf, 0, 1, 1.0}};
  Neuron one;
  one.type = NeuronType::kConstant;
  one.params = {1.0};
  g.nodes[0].neurons = {reader, one};
  const Phenotype p = Grow(g, Options());
  Brain brain = Brain::Build(g, p);
  std::vector<double> sensors(brain.sensor_count(), 0.0);
  brain.Update(sensors, BrainClock{});
  EXPECT_EQ(brain.outputs()[0], 0.0);
  EXPECT_EQ(brain.outputs()[1], 1.0);
  brain.Update(sensors, BrainClock{});
  EXPECT_EQ(brain.outputs()[0], 1.0);
}

TEST(Brain, MissingParentOrChildReadsZeroAndBreaksThePath) {
  Genome g = test::TwoBlocks();
  // The leg's effector now reads the leg's child, which does not exist.
  g.nodes[1].effectors[0] = {SourceKind::kSensor, Scope::kParent, 0, 0, 1.0};
  g.nodes[0].neurons[0].inputs[0] = {SourceKind::kSensor, Scope::kParent, 0, 0,
                                     1.0};  // root has no parent
  const Phenotype p = Grow(g, Options());
  const Brain brain = Brain::Build(g, p);
  std::vector<double> sensors(brain.sensor_count(), 5.0);
  // The effector reads the root's contact sensor (parent of the leg): 5.
  EXPECT_EQ(brain.Effector(0, sensors), 5.0);
  EXPECT_TRUE(brain.HasSensorToEffectorPath());

  g.nodes[1].effectors[0] = {SourceKind::kNeuron, Scope::kSelf, 0, 0,
                             1.0};  // the leg has no neuron 0
  const Brain broken = Brain::Build(g, Grow(g, Options()));
  EXPECT_EQ(broken.Effector(0, sensors), 0.0);
  EXPECT_FALSE(broken.HasSensorToEffectorPath());
}

TEST(Brain, PathThroughAChainOfNeurons) {
  Genome g = test::TwoBlocks();
  Neuron a, b;
  a.type = NeuronType::kAbs;
  a.inputs = {{SourceKind::kSensor, Scope::kSelf, 0, 0, 1.0}};  // root contact
  b.type = NeuronType::kSigmoid;
  b.inputs = {{SourceKind::kNeuron, Scope::kSelf, 0, 0, 1.0}};
  g.nodes[0].neurons = {b, a};
  g.nodes[0].neurons[0].inputs[0].index = 1;                                   // b reads a
  g.nodes[1].effectors[0] = {SourceKind::kNeuron, Scope::kParent, 0, 0, 1.0};  // reads b
  EXPECT_TRUE(Brain::Build(g, Grow(g, Options())).HasSensorToEffectorPath());
  g.nodes[0].neurons[1].inputs[0] = {SourceKind::kConstant, Scope::kSelf, 0, 0, 1.0};
  EXPECT_FALSE(Brain::Build(g, Grow(g, Options())).HasSensorToEffectorPath());
}

}  // namespace
}  // namespace forage
