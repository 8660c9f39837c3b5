#include "engine/brain/sims_controller.h"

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

std::unique_ptr<const ControllerModel> Model(const Genome& g, const Knockout& knockout = {}) {
  const Phenotype p = Grow(g, Options());
  const SensorLayout layout{static_cast<uint32_t>(p.blocks.size()), 3, 2};
  return std::move(BuildController(g, p, layout, knockout, {layout.Global(0), layout.Global(1)}))
      .value();
}

const std::vector<double>& Outputs(const ControllerState& state) {
  return static_cast<const SimsState&>(state).outputs;
}

TEST(SimsController, ResolvesTheHandGenome) {
  const Genome g = test::TwoBlocks();
  const auto brain = Model(g);
  EXPECT_EQ(brain->controller(), "sims");
  EXPECT_EQ(brain->neuron_count(), 1u);    // the root's Wave; the leg has no neurons
  EXPECT_EQ(brain->effector_count(), 1u);  // one hinge DOF
  EXPECT_EQ(brain->EffectorBlock(0), 1u);
  EXPECT_EQ(brain->sensors().size(), 3u * 2 + 2);
  EXPECT_TRUE(brain->HasSensorToEffectorPath());  // distance -> Wave -> leg effector

  // The leg's effector reads its parent's neuron 0 with weight -2.
  std::vector<double> sensors(brain->sensors().size(), 0.0);
  auto state = brain->NewState();
  brain->Update(*state, sensors, BrainClock{0.5, 0.01});  // Wave period 1.5, phase 0.25, input 0
  const double wave = Outputs(*state)[0];
  EXPECT_NEAR(wave, std::sin(2 * 3.14159265358979323846 * 0.5 / 1.5 + 0.25), 1e-15);
  EXPECT_NEAR(brain->Effector(*state, 0, sensors), -2 * wave, 1e-15);
  // A second state starts afresh: the model holds nothing that changes.
  EXPECT_EQ(Outputs(*brain->NewState())[0], 0.0);
}

TEST(SimsController, UpdatesAreSynchronous) {
  Genome g = test::TwoBlocks();
  Neuron reader;  // neuron 0: reads neuron 1's previous output
  reader.type = NeuronType::kSum;
  reader.inputs = {{SourceKind::kNeuron, Scope::kSelf, 0, 1, 1.0}};
  Neuron one;
  one.type = NeuronType::kConstant;
  one.params = {1.0};
  g.nodes[0].neurons = {reader, one};
  const auto brain = Model(g);
  std::vector<double> sensors(brain->sensors().size(), 0.0);
  auto state = brain->NewState();
  brain->Update(*state, sensors, BrainClock{});
  EXPECT_EQ(Outputs(*state)[0], 0.0);
  EXPECT_EQ(Outputs(*state)[1], 1.0);
  brain->Update(*state, sensors, BrainClock{});
  EXPECT_EQ(Outputs(*state)[0], 1.0);
}

TEST(SimsController, MissingParentOrChildReadsZeroAndBreaksThePath) {
  Genome g = test::TwoBlocks();
  // The leg's effector now reads the leg's child, which does not exist.
  g.nodes[1].effectors[0] = {SourceKind::kSensor, Scope::kParent, 0, 0, 1.0};
  g.nodes[0].neurons[0].inputs[0] = {SourceKind::kSensor, Scope::kParent, 0, 0,
                                     1.0};  // root has no parent
  const auto brain = Model(g);
  std::vector<double> sensors(brain->sensors().size(), 5.0);
  // The effector reads the root's contact sensor (parent of the leg): 5.
  EXPECT_EQ(brain->Effector(*brain->NewState(), 0, sensors), 5.0);
  EXPECT_TRUE(brain->HasSensorToEffectorPath());

  g.nodes[1].effectors[0] = {SourceKind::kNeuron, Scope::kSelf, 0, 0,
                             1.0};  // the leg has no neuron 0
  const auto broken = Model(g);
  EXPECT_EQ(broken->Effector(*broken->NewState(), 0, sensors), 0.0);
  EXPECT_FALSE(broken->HasSensorToEffectorPath());
}

TEST(SimsController, PathThroughAChainOfNeurons) {
  Genome g = test::TwoBlocks();
  Neuron a, b;
  a.type = NeuronType::kAbs;
  a.inputs = {{SourceKind::kSensor, Scope::kSelf, 0, 0, 1.0}};  // root contact
  b.type = NeuronType::kSigmoid;
  b.inputs = {{SourceKind::kNeuron, Scope::kSelf, 0, 0, 1.0}};
  g.nodes[0].neurons = {b, a};
  g.nodes[0].neurons[0].inputs[0].index = 1;                                   // b reads a
  g.nodes[1].effectors[0] = {SourceKind::kNeuron, Scope::kParent, 0, 0, 1.0};  // reads b
  EXPECT_TRUE(Model(g)->HasSensorToEffectorPath());
  g.nodes[0].neurons[1].inputs[0] = {SourceKind::kConstant, Scope::kSelf, 0, 0, 1.0};
  EXPECT_FALSE(Model(g)->HasSensorToEffectorPath());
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
  const auto brain = Model(g);
  auto state = brain->NewState();
  std::vector<double> sensors(brain->sensors().size(), 0.0);
  const double dt = 0.02;
  const uint32_t updates = 2;
  double integral = 0, smooth = 0, previous = 0;
  for (uint32_t step = 0; step < 5; ++step) {
    const double d = 10.0 - 0.1 * step;  // the creature closes 0.1 m per step: 5 m/s
    sensors[brain->sensors().Global(1)] = d;
    double t = 0;
    for (uint32_t u = 0; u < updates; ++u) {
      t = static_cast<double>(step * updates + u) * (dt / updates);
      brain->Update(*state, sensors, BrainClock{t, dt / updates, updates});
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
    EXPECT_NEAR(brain->Effector(*state, 0, sensors), expected, 1e-9) << "step " << step;
    if (c.type == NeuronType::kDifferentiate && step > 0) {
      EXPECT_NEAR(brain->Effector(*state, 0, sensors), -5.0, 1e-9) << "the motor must see -5 m/s";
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
