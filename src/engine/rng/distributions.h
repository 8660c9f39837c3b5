// The few distributions forage needs, written here because std:: distributions give
// different numbers on different standard libraries. Each consumes a documented number of
// words from the stream so that results are reproducible from the stream name alone.
#pragma once

#include <cstdint>
#include <span>

#include "engine/rng/philox_stream.h"

namespace forage {

// Uniform in [0, 1) with 53 random bits; one word.
double Uniform01(RandomStream& stream);

// Uniform in [lo, hi]; one word. Requires lo <= hi.
double UniformReal(RandomStream& stream, double lo, double hi);

// Uniform integer in [lo, hi] inclusive, without modulo bias (Lemire's method); usually one
// word, occasionally more. Requires lo <= hi.
int64_t UniformInt(RandomStream& stream, int64_t lo, int64_t hi);

// Normal(mean, sd) by Marsaglia's polar method, using forage's own logarithm so the value
// does not depend on which libm variant the CPU selects; two words per attempt, the second
// variate of each accepted pair is discarded.
double Normal(RandomStream& stream, double mean, double sd);

// True with probability p; one word.
bool Bernoulli(RandomStream& stream, double p);

// Index i with probability weights[i] / sum(weights); one word. Requires a positive sum.
size_t WeightedIndex(RandomStream& stream, std::span<const double> weights);

}  // namespace forage
