// The formula of every neuron type (docs/neurons.md). Pure functions of the weighted inputs,
// the neuron's parameters, its state and the brain clock, so each type is testable by hand.
#pragma once

#include <span>

#include "engine/genome/neuron_type.h"

namespace forage {

// Outputs are clamped to [-kNeuronLimit, kNeuronLimit]; a non-finite result becomes 0.
inline constexpr double kNeuronLimit = 1e4;

struct NeuronState {
  double value = 0.0;     // Integrate, Smooth, Memory: the held value
  double previous = 0.0;  // Differentiate: the last input
  bool started = false;   // Differentiate: whether `previous` has been set
};

struct BrainClock {
  double time = 0.0;  // seconds since the brain was switched on (step * dt, never summed)
  double dt = 0.02;   // seconds per brain update
};

// `inputs` are already weighted (weight x source value).
double EvaluateNeuron(NeuronType type, std::span<const double> params,
                      std::span<const double> inputs, NeuronState& state, const BrainClock& clock);

// Clamps to the neuron range and maps NaN and infinities to 0.
double Sanitize(double value);

}  // namespace forage
