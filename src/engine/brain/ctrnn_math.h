// The continuous-time recurrent neuron of Beer (1995), integrated by forward Euler:
//
//   tau * dy/dt = -y + I        output  o = sigma(gain * (y + bias)),  sigma(x) = 1 / (1 + e^-x)
//
// where I is the neuron's summed weighted input (other neurons' outputs o, sensors, the
// constant 1). docs/neurons.md gives the worked numbers the tests check.
#pragma once

#include <algorithm>

#include "engine/math/det_math.h"

namespace forage::ctrnn {

// The logistic output of a neuron in state y.
inline double Output(double y, double bias, double gain) {
  return 1.0 / (1.0 + det::Exp(-gain * (y + bias)));
}

// One Euler step of dt seconds. The step's share of the way to the input, dt / tau, is capped
// at 1: a neuron faster than the brain's clock follows its input at once instead of
// overshooting it (Euler is unstable beyond dt / tau = 2). tau > 0.
inline double EulerStep(double y, double tau, double input, double dt) {
  const double rate = std::min(dt / tau, 1.0);
  return y + rate * (input - y);
}

}  // namespace forage::ctrnn
