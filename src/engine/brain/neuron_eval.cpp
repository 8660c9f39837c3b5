#include "engine/brain/neuron_eval.h"

#include <algorithm>
#include <cmath>

#include "engine/brain/ctrnn_math.h"
#include "engine/math/det_math.h"

namespace forage {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
// Below this magnitude a divisor counts as zero.
constexpr double kDivideEpsilon = 1e-9;
// Exp's argument is capped so that its result stays within the neuron range.
constexpr double kExpCap = 9.210340371976184;  // log(1e4)

double At(std::span<const double> inputs, size_t i) {
  return i < inputs.size() ? inputs[i] : 0.0;
}

double Fraction(double x) {
  return x - std::floor(x);
}

}  // namespace

double Sanitize(double value) {
  if (!std::isfinite(value)) return 0.0;
  return std::clamp(value, -kNeuronLimit, kNeuronLimit);
}

double EvaluateNeuron(NeuronType type, std::span<const double> params,
                      std::span<const double> inputs, NeuronState& state, const BrainClock& clock) {
  const double x0 = At(inputs, 0), x1 = At(inputs, 1), x2 = At(inputs, 2);
  double out = 0.0;
  switch (type) {
    case NeuronType::kSum:
      for (double x : inputs) out += x;
      break;
    case NeuronType::kProduct:
      out = 1.0;
      for (double x : inputs) out = Sanitize(out * x);
      break;
    case NeuronType::kDivide:
      out = std::fabs(x1) < kDivideEpsilon ? 0.0 : x0 / x1;
      break;
    case NeuronType::kSumThreshold: {
      double sum = 0;
      for (double x : inputs) sum += x;
      out = sum > params[0] ? 1.0 : -1.0;
      break;
    }
    case NeuronType::kGreaterThan:
      out = x0 > x1 ? 1.0 : -1.0;
      break;
    case NeuronType::kSignOf:
      out = x0 > 0 ? 1.0 : (x0 < 0 ? -1.0 : 0.0);
      break;
    case NeuronType::kMin:
      out = std::min(x0, x1);
      break;
    case NeuronType::kMax:
      out = std::max(x0, x1);
      break;
    case NeuronType::kAbs:
      out = std::fabs(x0);
      break;
    case NeuronType::kIf:
      out = x0 > 0 ? x1 : x2;
      break;
    case NeuronType::kInterpolate:
      out = x0 + (x1 - x0) * std::clamp(x2, 0.0, 1.0);
      break;
    case NeuronType::kSin:
      out = det::Sin(x0);
      break;
    case NeuronType::kCos:
      out = det::Cos(x0);
      break;
    case NeuronType::kAtan:
      out = det::Atan(x0);
      break;
    case NeuronType::kLog:
      out = x0 > 0 ? det::Log(x0) : 0.0;
      break;
    case NeuronType::kExp:
      out = det::Exp(std::min(x0, kExpCap));
      break;
    case NeuronType::kSigmoid:
      out = 1.0 / (1.0 + det::Exp(-std::clamp(x0, -700.0, 700.0)));
      break;
    case NeuronType::kIntegrate:
      state.value = Sanitize(state.value + x0 * clock.dt);
      out = state.value;
      break;
    case NeuronType::kDifferentiate: {
      // A backward difference over one physics step: a sensor changes once per step, so a
      // difference over one update would see each change once at `updates` times its rate
      // and then 0, and an effector read after the step's last update would see only the 0.
      const uint32_t window = std::max<uint32_t>(1, clock.updates_per_step);
      if (state.history.size() != window) state.history.assign(window, 0.0);
      const size_t slot = static_cast<size_t>(state.seen % window);
      out = state.seen >= window
                ? (x0 - state.history[slot]) / (clock.dt * static_cast<double>(window))
                : 0.0;
      state.history[slot] = x0;
      ++state.seen;
      break;
    }
    case NeuronType::kSmooth: {
      const double steps = clock.dt / kSmoothReferenceDt;
      const double r = params[0];
      const double rate = steps == 1.0 ? r
                          : r >= 1.0   ? 1.0
                          : r <= 0.0   ? 0.0
                                       : 1.0 - det::Exp(steps * det::Log(1.0 - r));
      state.value = Sanitize(state.value + rate * (x0 - state.value));
      out = state.value;
      break;
    }
    case NeuronType::kMemory:
      if (x1 > 0) state.value = Sanitize(x0);
      out = state.value;
      break;
    case NeuronType::kWave:
      out = det::Sin(kTwoPi * clock.time / params[0] + params[1] + x0);
      break;
    case NeuronType::kSaw:
      out = 2.0 * Fraction(clock.time / params[0] + (params[1] + x0) / kTwoPi) - 1.0;
      break;
    case NeuronType::kConstant:
      out = params[0];
      break;
    case NeuronType::kCtrnn: {
      // The CTRNN controller integrates its own networks; this is the same neuron alone, so
      // that every type has one formula here (state.value holds y).
      double input = 0.0;
      for (double x : inputs) input += x;
      state.value = Sanitize(ctrnn::EulerStep(state.value, params[0], input, clock.dt));
      out = ctrnn::Output(state.value, params[1], params[2]);
      break;
    }
  }
  return Sanitize(out);
}

}  // namespace forage
