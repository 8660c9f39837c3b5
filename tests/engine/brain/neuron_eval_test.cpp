// Every neuron type against values computed by hand from docs/neurons.md.
#include "engine/brain/neuron_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace forage {
namespace {

double Eval(NeuronType type, std::vector<double> inputs, std::vector<double> params = {},
            double time = 0.0) {
  NeuronState state;
  BrainClock clock{time, 0.01};
  return EvaluateNeuron(type, params, inputs, state, clock);
}

constexpr double kPi = 3.14159265358979323846;

TEST(Neuron, Sum) {
  EXPECT_EQ(Eval(NeuronType::kSum, {1.5, -0.25, 2}), 3.25);
  EXPECT_EQ(Eval(NeuronType::kSum, {}), 0.0);
}

TEST(Neuron, Product) {
  EXPECT_EQ(Eval(NeuronType::kProduct, {2, -3, 0.5}), -3.0);
  EXPECT_EQ(Eval(NeuronType::kProduct, {1e3, 1e3, 1e3}), kNeuronLimit);  // clamped as it goes
}

TEST(Neuron, Divide) {
  EXPECT_EQ(Eval(NeuronType::kDivide, {3, -4}), -0.75);
  EXPECT_EQ(Eval(NeuronType::kDivide, {3, 0}), 0.0);      // divide by zero reads 0
  EXPECT_EQ(Eval(NeuronType::kDivide, {3, 1e-10}), 0.0);  // |divisor| < 1e-9 counts as 0
  EXPECT_EQ(Eval(NeuronType::kDivide, {1, 1e-8}), kNeuronLimit);
}

TEST(Neuron, SumThreshold) {
  EXPECT_EQ(Eval(NeuronType::kSumThreshold, {0.3, 0.3}, {0.5}), 1.0);
  EXPECT_EQ(Eval(NeuronType::kSumThreshold, {0.3, 0.2}, {0.5}), -1.0);  // not strictly above
}

TEST(Neuron, GreaterThanSignOfMinMaxAbs) {
  EXPECT_EQ(Eval(NeuronType::kGreaterThan, {2, 1}), 1.0);
  EXPECT_EQ(Eval(NeuronType::kGreaterThan, {1, 1}), -1.0);
  EXPECT_EQ(Eval(NeuronType::kSignOf, {-0.1}), -1.0);
  EXPECT_EQ(Eval(NeuronType::kSignOf, {0.0}), 0.0);
  EXPECT_EQ(Eval(NeuronType::kSignOf, {7}), 1.0);
  EXPECT_EQ(Eval(NeuronType::kMin, {2, -1}), -1.0);
  EXPECT_EQ(Eval(NeuronType::kMax, {2, -1}), 2.0);
  EXPECT_EQ(Eval(NeuronType::kAbs, {-2.5}), 2.5);
}

TEST(Neuron, IfAndInterpolate) {
  EXPECT_EQ(Eval(NeuronType::kIf, {0.1, 5, 7}), 5.0);
  EXPECT_EQ(Eval(NeuronType::kIf, {0.0, 5, 7}), 7.0);
  EXPECT_EQ(Eval(NeuronType::kInterpolate, {2, 4, 0.25}), 2.5);
  EXPECT_EQ(Eval(NeuronType::kInterpolate, {2, 4, 3}), 4.0);  // t clamped to [0, 1]
  EXPECT_EQ(Eval(NeuronType::kInterpolate, {2, 4, -1}), 2.0);
}

TEST(Neuron, Trigonometry) {
  EXPECT_NEAR(Eval(NeuronType::kSin, {kPi / 6}), 0.5, 1e-15);
  EXPECT_NEAR(Eval(NeuronType::kCos, {kPi / 3}), 0.5, 1e-15);
  EXPECT_NEAR(Eval(NeuronType::kAtan, {1}), kPi / 4, 1e-15);
  EXPECT_NEAR(Eval(NeuronType::kAtan, {-1e9}), -kPi / 2 + 1e-9, 1e-15);  // atan(-x) = -pi/2 + 1/x
}

TEST(Neuron, LogExpSigmoid) {
  EXPECT_NEAR(Eval(NeuronType::kLog, {std::exp(2.0)}), 2.0, 1e-15);
  EXPECT_EQ(Eval(NeuronType::kLog, {0}), 0.0);  // log of <= 0 reads 0
  EXPECT_EQ(Eval(NeuronType::kLog, {-3}), 0.0);
  EXPECT_NEAR(Eval(NeuronType::kExp, {1}), std::exp(1.0), 1e-15);
  EXPECT_NEAR(Eval(NeuronType::kExp, {100}), kNeuronLimit, 1e-9);  // capped, never inf
  EXPECT_EQ(Eval(NeuronType::kSigmoid, {0}), 0.5);
  EXPECT_NEAR(Eval(NeuronType::kSigmoid, {2}), 1 / (1 + std::exp(-2.0)), 1e-16);
  EXPECT_LT(Eval(NeuronType::kSigmoid, {-1e4}), 1e-300);  // argument clamped to -700: tiny, not NaN
}

TEST(Neuron, IntegrateAccumulatesOverTime) {
  NeuronState state;
  BrainClock clock{0, 0.1};
  const std::vector<double> none;
  EXPECT_NEAR(EvaluateNeuron(NeuronType::kIntegrate, none, std::vector<double>{2.0}, state, clock),
              0.2, 1e-16);
  EXPECT_NEAR(EvaluateNeuron(NeuronType::kIntegrate, none, std::vector<double>{-1.0}, state, clock),
              0.1, 1e-16);
}

TEST(Neuron, DifferentiateStartsAtZero) {
  NeuronState state;
  BrainClock clock{0, 0.1};
  const std::vector<double> none;
  EXPECT_EQ(
      EvaluateNeuron(NeuronType::kDifferentiate, none, std::vector<double>{5.0}, state, clock),
      0.0);
  EXPECT_NEAR(
      EvaluateNeuron(NeuronType::kDifferentiate, none, std::vector<double>{5.5}, state, clock), 5.0,
      1e-12);
}

TEST(Neuron, DifferentiateLooksOnePhysicsStepBack) {
  // Two updates per physics step of 0.02 s (brain dt 0.01): the input is a sensor that holds
  // 1.0 through step 0 and 1.1 through step 1, so its rate is 0.1 / 0.02 = 5 per second, and
  // both updates of step 1 must say so (the last is what an effector reads).
  NeuronState state;
  BrainClock clock{0, 0.01, 2};
  const std::vector<double> none;
  auto at = [&](double x) {
    return EvaluateNeuron(NeuronType::kDifferentiate, none, std::vector<double>{x}, state, clock);
  };
  EXPECT_EQ(at(1.0), 0.0);
  EXPECT_EQ(at(1.0), 0.0);  // no full step seen yet
  EXPECT_NEAR(at(1.1), 5.0, 1e-12);
  EXPECT_NEAR(at(1.1), 5.0, 1e-12);
  EXPECT_NEAR(at(1.1), 0.0, 1e-12);  // step 2: no change over the last step
}

TEST(Neuron, SmoothMovesAFractionTowardTheInput) {
  NeuronState state;
  BrainClock clock{0, 0.01};  // the reference brain dt: the rate applies as it is
  const std::vector<double> rate{0.25};
  EXPECT_EQ(EvaluateNeuron(NeuronType::kSmooth, rate, std::vector<double>{4.0}, state, clock), 1.0);
  EXPECT_EQ(EvaluateNeuron(NeuronType::kSmooth, rate, std::vector<double>{4.0}, state, clock),
            1.75);
}

TEST(Neuron, SmoothSettlesEquallyFastAtAnyUpdateCount) {
  // Two updates of 0.005 s close as much of the gap as one of 0.01 s: 1 - 0.75 = 0.25 of 4.
  NeuronState state;
  BrainClock clock{0, 0.005, 4};
  const std::vector<double> rate{0.25};
  (void)EvaluateNeuron(NeuronType::kSmooth, rate, std::vector<double>{4.0}, state, clock);
  EXPECT_NEAR(EvaluateNeuron(NeuronType::kSmooth, rate, std::vector<double>{4.0}, state, clock),
              1.0, 1e-14);
}

TEST(Neuron, MemoryHoldsUntilTriggered) {
  NeuronState state;
  BrainClock clock{0, 0.1};
  const std::vector<double> none;
  EXPECT_EQ(EvaluateNeuron(NeuronType::kMemory, none, std::vector<double>{3, 1}, state, clock),
            3.0);
  EXPECT_EQ(EvaluateNeuron(NeuronType::kMemory, none, std::vector<double>{9, 0}, state, clock),
            3.0);
  EXPECT_EQ(EvaluateNeuron(NeuronType::kMemory, none, std::vector<double>{9, -1}, state, clock),
            3.0);
  EXPECT_EQ(EvaluateNeuron(NeuronType::kMemory, none, std::vector<double>{9, 0.5}, state, clock),
            9.0);
}

TEST(Neuron, WaveAndSaw) {
  // Wave: sin(2 pi t / period + phase + input). Period 2 s at t = 0.5 s: a quarter turn.
  EXPECT_NEAR(Eval(NeuronType::kWave, {0}, {2.0, 0.0}, 0.5), 1.0, 1e-15);
  EXPECT_NEAR(Eval(NeuronType::kWave, {kPi / 2}, {2.0, 0.0}, 0.5), 0.0, 1e-15);
  // Saw: 2 frac(t / period + (phase + input) / 2 pi) - 1: at a quarter period, -0.5.
  EXPECT_NEAR(Eval(NeuronType::kSaw, {0}, {2.0, 0.0}, 0.5), -0.5, 1e-15);
  EXPECT_NEAR(Eval(NeuronType::kSaw, {0}, {2.0, kPi}, 0.5), 0.5, 1e-15);
  EXPECT_NEAR(Eval(NeuronType::kSaw, {0}, {2.0, 0.0}, 0.0), -1.0, 1e-15);
}

TEST(Neuron, Constant) {
  EXPECT_EQ(Eval(NeuronType::kConstant, {}, {0.75}), 0.75);
}

TEST(Neuron, OutputsAreAlwaysFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const NeuronTypeInfo& info : AllNeuronTypes()) {
    for (double x : {nan, inf, -inf, 1e308, -1e308, 0.0}) {
      std::vector<double> inputs(3, x);
      std::vector<double> params(info.params.size(), 1.0);
      NeuronState state;
      const double out = EvaluateNeuron(info.type, params, inputs, state, BrainClock{1e9, 0.01});
      EXPECT_TRUE(std::isfinite(out)) << info.name << " on " << x;
      EXPECT_LE(std::fabs(out), kNeuronLimit) << info.name;
    }
  }
  EXPECT_EQ(Sanitize(nan), 0.0);
  EXPECT_EQ(Sanitize(-inf), 0.0);
  EXPECT_EQ(Sanitize(-2e4), -kNeuronLimit);
}

}  // namespace
}  // namespace forage
