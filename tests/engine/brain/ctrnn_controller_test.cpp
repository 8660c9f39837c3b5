#include "engine/brain/ctrnn_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/brain/ctrnn_math.h"
#include "engine/genome/genome_check.h"
#include "engine/genome/test_genomes.h"

namespace forage {
namespace {

double Sigma(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

TEST(CtrnnMath, OutputIsTheLogisticOfGainTimesStatePlusBias) {
  EXPECT_EQ(ctrnn::Output(0.0, 0.0, 1.0), 0.5);
  EXPECT_NEAR(ctrnn::Output(0.0, 0.5, 2.0), 0.7310585786300049, 1e-16);   // sigma(1)
  EXPECT_NEAR(ctrnn::Output(1.0, 1.0, 2.0), 0.9820137900379085, 1e-16);   // sigma(4)
  EXPECT_NEAR(ctrnn::Output(0.0, -1.0, 1.0), 0.2689414213699951, 1e-16);  // sigma(-1)
  EXPECT_EQ(ctrnn::Output(-1e6, 0.0, 5.0), 0.0);  // saturates without overflow or NaN
  EXPECT_EQ(ctrnn::Output(1e6, 0.0, 5.0), 1.0);
}

TEST(CtrnnMath, EulerStepMovesDtOverTauOfTheWayToTheInput) {
  // tau dy/dt = -y + I, one step of dt: y + (dt / tau) (I - y).
  EXPECT_NEAR(ctrnn::EulerStep(0.0, 0.5, 1.0, 0.01), 0.02, 1e-17);
  EXPECT_NEAR(ctrnn::EulerStep(1.0, 0.1, -1.0, 0.01), 0.8, 1e-16);
  // A neuron faster than the clock follows its input at once (dt / tau capped at 1).
  EXPECT_EQ(ctrnn::EulerStep(3.0, 0.005, -2.0, 0.01), -2.0);
  // Constant input: y approaches I geometrically, y_k = I (1 - (1 - dt/tau)^k).
  double y = 0;
  for (int k = 0; k < 10; ++k) y = ctrnn::EulerStep(y, 0.2, 1.0, 0.01);
  EXPECT_NEAR(y, 1.0 - std::pow(0.95, 10), 1e-15);
}

// TwoBlocks with its brain replaced by two CTRNN neurons in the root:
//   n0: tau 0.1, bias 0.5, gain 2, input 0.5 x the food distance
//   n1: tau 0.2, bias -1,  gain 1, input 2 x n0's output
// and the leg's effector reading n1 (its parent's neuron 1) with weight 1.5.
Genome TwoNeurons() {
  Genome g = test::TwoBlocks();
  g.controller = "ctrnn";
  Neuron n0, n1;
  n0.type = n1.type = NeuronType::kCtrnn;
  n0.params = {0.1, 0.5, 2.0};
  n0.inputs = {{SourceKind::kSensor, Scope::kGlobal, 0, 1, 0.5}};
  n1.params = {0.2, -1.0, 1.0};
  n1.inputs = {{SourceKind::kNeuron, Scope::kSelf, 0, 0, 2.0}};
  g.nodes[0].neurons = {n0, n1};
  g.global_neurons.clear();
  for (BlockNode& node : g.nodes) {
    for (Neuron& n : node.neurons) n.type = NeuronType::kCtrnn;
  }
  g.nodes[1].neurons.clear();
  g.nodes[1].effectors[0] = {SourceKind::kNeuron, Scope::kParent, 0, 1, 1.5};
  return g;
}

std::unique_ptr<const ControllerModel> Model(const Genome& g, const Knockout& knockout = {}) {
  GrowthOptions o;
  o.block_cap = 32;
  const Phenotype p = Grow(g, o);
  const SensorLayout layout{static_cast<uint32_t>(p.blocks.size()), 3, 2};
  return std::move(BuildController(g, p, layout, knockout, {layout.Global(0), layout.Global(1)}))
      .value();
}

const CtrnnState& State(const ControllerState& s) {
  return static_cast<const CtrnnState&>(s);
}

TEST(CtrnnController, TheHandGenomeIsAValidCtrnnGenome) {
  ASSERT_TRUE(CheckGenome(TwoNeurons()).ok()) << CheckGenome(TwoNeurons()).message();
  Genome mixed = TwoNeurons();
  mixed.nodes[0].neurons[0].type = NeuronType::kSum;
  mixed.nodes[0].neurons[0].params.clear();
  const Status s = CheckGenome(mixed);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("Sum is a neuron of the sims controller"), std::string::npos)
      << s.message();
  Genome slow = TwoNeurons();
  slow.nodes[0].neurons[1].params[0] = 0.0;
  EXPECT_NE(CheckGenome(slow).message().find("tau: must be positive"), std::string::npos)
      << CheckGenome(slow).message();
}

TEST(CtrnnController, TwoUpdatesByHand) {
  const auto brain = Model(TwoNeurons());
  EXPECT_EQ(brain->controller(), "ctrnn");
  ASSERT_EQ(brain->neuron_count(), 2u);
  ASSERT_EQ(brain->effector_count(), 1u);
  EXPECT_TRUE(brain->HasSensorToEffectorPath());
  std::vector<double> sensors(brain->sensors().size(), 0.0);
  sensors[brain->sensors().Global(1)] = 4.0;  // food 4 m away
  const BrainClock clock{0.0, 0.01, 2};
  auto state = brain->NewState();

  // Switched on: y = 0, o0 = sigma(2 (0 + 0.5)) = sigma(1), o1 = sigma(-1).
  EXPECT_NEAR(State(*state).outputs[0], 0.7310585786300049, 1e-16);
  EXPECT_NEAR(State(*state).outputs[1], 0.2689414213699951, 1e-16);
  // The effector reads n1 centred: 1.5 (2 sigma(-1) - 1).
  EXPECT_NEAR(brain->Effector(*state, 0, sensors), 1.5 * (2 * 0.2689414213699951 - 1), 1e-15);

  // Update 1, every neuron from the state before it:
  //   y0 = 0 + (0.01 / 0.1)(0.5 x 4 - 0)        = 0.2
  //   y1 = 0 + (0.01 / 0.2)(2 sigma(1) - 0)      = 0.05 x 1.4621171572600098
  brain->Update(*state, sensors, clock);
  const double y0 = 0.2, y1 = 0.05 * 2 * 0.7310585786300049;
  EXPECT_NEAR(State(*state).y[0], y0, 1e-16);
  EXPECT_NEAR(State(*state).y[1], y1, 1e-16);
  const double o0 = Sigma(2 * (y0 + 0.5)), o1 = Sigma(y1 - 1);
  EXPECT_NEAR(State(*state).outputs[0], o0, 1e-15);
  EXPECT_NEAR(State(*state).outputs[1], o1, 1e-15);
  EXPECT_NEAR(brain->Effector(*state, 0, sensors), 1.5 * (2 * o1 - 1), 1e-15);

  // Update 2: y0 = 0.2 + 0.1 (2 - 0.2) = 0.38; y1 = y1 + 0.05 (2 o0 - y1).
  brain->Update(*state, sensors, clock);
  EXPECT_NEAR(State(*state).y[0], 0.38, 1e-15);
  EXPECT_NEAR(State(*state).y[1], y1 + 0.05 * (2 * o0 - y1), 1e-15);
}

TEST(CtrnnController, KnockoutsSilenceANeuronOrTheFoodSensors) {
  std::vector<double> sensors(8, 0.0);
  sensors[7] = 4.0;  // the food distance of a 2-block body: slot 3 x 2 + 1
  const BrainClock clock{0.0, 0.01, 2};

  const auto silenced = Model(TwoNeurons(), Knockout{{1}, false});
  auto a = silenced->NewState();
  silenced->Update(*a, sensors, clock);
  EXPECT_EQ(State(*a).outputs[1], 0.0);
  EXPECT_EQ(silenced->Effector(*a, 0, sensors), 0.0);  // no drive at all, not 2 x 0 - 1

  const auto blind = Model(TwoNeurons(), Knockout{{}, true});
  auto b = blind->NewState();
  blind->Update(*b, sensors, clock);
  EXPECT_EQ(State(*b).y[0], 0.0);  // the distance reads 0
  EXPECT_FALSE(blind->ReadsSensor(7));
  // The path is the intact network's: a knockout never makes the organism invalid.
  EXPECT_TRUE(blind->HasSensorToEffectorPath());
}

TEST(CtrnnController, StatesAreIndependentAndTheModelUnchanged) {
  const auto brain = Model(TwoNeurons());
  std::vector<double> sensors(brain->sensors().size(), 0.0);
  sensors[brain->sensors().Global(1)] = 4.0;
  const BrainClock clock{0.0, 0.01, 2};
  auto first = brain->NewState();
  for (int k = 0; k < 50; ++k) brain->Update(*first, sensors, clock);
  auto second = brain->NewState();
  for (int k = 0; k < 50; ++k) brain->Update(*second, sensors, clock);
  EXPECT_EQ(State(*first).y, State(*second).y);  // bit for bit
  EXPECT_NE(State(*first).y[0], 0.0);
}

TEST(CtrnnController, OutputsStayFiniteOnHostileSensors) {
  const auto brain = Model(TwoNeurons());
  const BrainClock clock{0.0, 0.01, 2};
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {std::nan(""), inf, -inf, 1e308, -1e308}) {
    std::vector<double> sensors(brain->sensors().size(), x);
    auto state = brain->NewState();
    for (int k = 0; k < 5; ++k) brain->Update(*state, sensors, clock);
    EXPECT_TRUE(std::isfinite(State(*state).y[0])) << x;
    EXPECT_TRUE(std::isfinite(brain->Effector(*state, 0, sensors))) << x;
  }
}

}  // namespace
}  // namespace forage
