// The formula of every neuron type (docs/neurons.md). Pure functions of the weighted inputs,
// the neuron's parameters, its state and the brain clock, so each type is testable by hand.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/genome/neuron_type.h"

namespace forage {

// Outputs are clamped to [-kNeuronLimit, kNeuronLimit]; a non-finite result becomes 0.
inline constexpr double kNeuronLimit = 1e4;

struct NeuronState {
  double value = 0.0;           // Integrate, Smooth, Memory: the held value
  std::vector<double> history;  // Differentiate: the inputs of the last physics step's updates
  uint64_t seen = 0;            // Differentiate: inputs seen so far
};

// Sensors are read once per physics step and hold their value through the step's brain
// updates, so a neuron that measures change must look one physics step back, not one update.
struct BrainClock {
  double time = 0.0;  // seconds since the brain was switched on (step * dt, never summed)
  double dt = 0.02;   // seconds per brain update
  uint32_t updates_per_step = 1;  // brain updates per physics step
};

// Smooth's rate is the fraction of the gap closed per this much brain time (one update at the
// default 2 updates per 0.02 s step), so that it settles equally fast at any update count.
inline constexpr double kSmoothReferenceDt = 0.01;

// `inputs` are already weighted (weight x source value).
double EvaluateNeuron(NeuronType type, std::span<const double> params,
                      std::span<const double> inputs, NeuronState& state, const BrainClock& clock);

// Clamps to the neuron range and maps NaN and infinities to 0.
double Sanitize(double value);

}  // namespace forage
