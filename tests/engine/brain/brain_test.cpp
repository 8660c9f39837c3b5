#include "engine/brain/brain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

namespace forage {
namespace {

// Every time-dependent neuron, fed by a real sensor slot (the food distance, which changes
// once per physics step) and read by a real effector after the step's last brain update,
// at the default 2 updates per 0.02 s step: the effector sees the hand-computed value.
struct TimeCase {
  NeuronType type;
  std::vector<double> params;
  bool trigger;  // Memory: a second input, the constant 1
};

class TimeDependentNeuron : public ::testing::TestWithParam<TimeCase> {};

TEST_P(TimeDependentNeuron, ReachesTheEffectorWithItsHandComputedValue) {
  const TimeCase& c = GetParam();
  Genome g = test::TwoBlocks();
  Neuron n;
  n.type = c.type;
  n.params = c.params;
  n.inputs = {{SourceKind::kSensor, Scope::kGlobal, 0, 1, 1.0}};  // the food distance
  if (c.trigger) n.inputs.push_back({SourceKind::kConstant, Scope::kSelf, 0, 0, 1.0});
  g.nodes[0].neurons = {n};
  g.nodes[1].effectors[0] = {SourceKind::kNeuron, Scope::kParent, 0, 0, 1.0};
  GrowthOptions o;
  o.block_cap = 32;
  Brain brain = Brain::Build(g, Grow(g, o));
  std::vector<double> sensors(brain.sensor_count(), 0.0);
  const double dt = 0.02;
  const uint32_t updates = 2;
  double integral = 0, smooth = 0, previous = 0;
  for (uint32_t step = 0; step < 5; ++step) {
    const double d = 10.0 - 0.1 * step;  // the creature closes 0.1 m per step: 5 m/s
    sensors[brain.FoodDistanceSlot()] = d;
    double t = 0;
    for (uint32_t u = 0; u < updates; ++u) {
      t = static_cast<double>(step * updates + u) * (dt / updates);
      brain.Update(sensors, BrainClock{t, dt / updates, updates});
      integral += d * (dt / updates);
      smooth += c.params.empty() ? 0 : c.params[0] * (d - smooth);
    }
    double expected = 0;
    switch (c.type) {
      case NeuronType::kDifferentiate:
        expected = step == 0 ? 0.0 : (d - previous) / dt;
        break;
      case NeuronType::kIntegrate:
        expected = integral;
        break;
      case NeuronType::kSmooth:
        expected = smooth;
        break;
      case NeuronType::kMemory:
        expected = d;
        break;
      case NeuronType::kWave:
        expected = std::sin(2 * std::numbers::pi * t / c.params[0] + c.params[1] + d);
        break;
      default:
        FAIL();
    }
    previous = d;
    EXPECT_NEAR(brain.Effector(0, sensors), expected, 1e-9) << "step " << step;
    if (c.type == NeuronType::kDifferentiate && step > 0) {
      EXPECT_NEAR(brain.Effector(0, sensors), -5.0, 1e-9) << "the motor must see -5 m/s";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Types, TimeDependentNeuron,
                         ::testing::Values(TimeCase{NeuronType::kDifferentiate, {}, false},
                                           TimeCase{NeuronType::kIntegrate, {}, false},
                                           TimeCase{NeuronType::kSmooth, {0.5}, false},
                                           TimeCase{NeuronType::kMemory, {}, true},
                                           TimeCase{NeuronType::kWave, {1.5, 0.25}, false}),
                         [](const auto& test) { return std::string(Info(test.param.type).name); });

}  // namespace
}  // namespace forage
