#include "engine/rng/distributions.h"

#include <cassert>
#include <cmath>

#include "engine/math/det_math.h"

namespace forage {
namespace {
// 128-bit products for Lemire's method; a GCC/Clang extension on every x86-64 target.
__extension__ typedef unsigned __int128 Uint128;
}  // namespace

double Uniform01(RandomStream& stream) {
  return static_cast<double>(stream.NextU64() >> 11) * 0x1.0p-53;
}

double UniformReal(RandomStream& stream, double lo, double hi) {
  assert(lo <= hi);
  double value = lo + (hi - lo) * Uniform01(stream);
  return value > hi ? hi : value;  // rounding can overshoot by one ulp
}

int64_t UniformInt(RandomStream& stream, int64_t lo, int64_t hi) {
  assert(lo <= hi);
  const uint64_t range = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo) + 1;
  if (range == 0) return static_cast<int64_t>(stream.NextU64());  // the full 64-bit range
  Uint128 product = static_cast<Uint128>(stream.NextU64()) * range;
  uint64_t low = static_cast<uint64_t>(product);
  if (low < range) {
    const uint64_t threshold = (0 - range) % range;
    while (low < threshold) {
      product = static_cast<Uint128>(stream.NextU64()) * range;
      low = static_cast<uint64_t>(product);
    }
  }
  return static_cast<int64_t>(static_cast<uint64_t>(lo) + static_cast<uint64_t>(product >> 64));
}

double Normal(RandomStream& stream, double mean, double sd) {
  for (;;) {
    const double u = 2.0 * Uniform01(stream) - 1.0;
    const double v = 2.0 * Uniform01(stream) - 1.0;
    const double s = u * u + v * v;
    if (s >= 1.0 || s == 0.0) continue;
    return mean + sd * (u * std::sqrt(-2.0 * det::Log(s) / s));
  }
}

bool Bernoulli(RandomStream& stream, double p) {
  return Uniform01(stream) < p;
}

size_t WeightedIndex(RandomStream& stream, std::span<const double> weights) {
  double total = 0;
  for (double w : weights) total += w;
  assert(total > 0);
  const double target = Uniform01(stream) * total;
  double running = 0;
  size_t last_positive = 0;
  for (size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0) continue;
    running += weights[i];
    last_positive = i;
    if (target < running) return i;
  }
  return last_positive;  // target landed in the rounding gap at the top
}

}  // namespace forage
