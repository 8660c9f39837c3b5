#include "engine/rng/distributions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace forage {
namespace {

uint64_t Bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

TEST(Uniform01, IsTheTop53BitsScaled) {
  RandomStream reference(3, Purpose::kTest);
  RandomStream stream(3, Purpose::kTest);
  for (int i = 0; i < 100; ++i) {
    const uint64_t word = reference.NextU64();
    const double expected = static_cast<double>(word >> 11) / 9007199254740992.0;
    EXPECT_EQ(Bits(Uniform01(stream)), Bits(expected));
  }
}

TEST(Uniform01, StaysInHalfOpenUnitInterval) {
  RandomStream stream(4, Purpose::kTest);
  for (int i = 0; i < 100000; ++i) {
    const double u = Uniform01(stream);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(UniformReal, StaysInClosedRange) {
  RandomStream stream(5, Purpose::kTest);
  for (int i = 0; i < 100000; ++i) {
    const double x = UniformReal(stream, -0.3, 0.7);
    ASSERT_GE(x, -0.3);
    ASSERT_LE(x, 0.7);
  }
  EXPECT_EQ(UniformReal(stream, 2.5, 2.5), 2.5);
}

TEST(UniformInt, HandComputedFromLemireMultiplyShift) {
  // With range r the value is lo + floor(word * r / 2^64) unless the low half falls under
  // (2^64 mod r), which for r = 6 happens with probability 2^-62: never in 1000 draws here.
  RandomStream reference(6, Purpose::kTest);
  RandomStream stream(6, Purpose::kTest);
  for (int i = 0; i < 1000; ++i) {
    const uint64_t word = reference.NextU64();
    __extension__ const unsigned __int128 product = static_cast<unsigned __int128>(word) * 6u;
    EXPECT_EQ(UniformInt(stream, 1, 6), 1 + static_cast<int64_t>(product >> 64));
  }
}

TEST(UniformInt, CoversRangeWithoutBias) {
  RandomStream stream(7, Purpose::kTest);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const int64_t v = UniformInt(stream, -3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    ++counts[static_cast<size_t>(v + 3)];
  }
  // Chi-square with 6 degrees of freedom; 22.46 is the 0.999 quantile.
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
  EXPECT_LT(chi2, 22.46);
}

TEST(UniformInt, EdgeRanges) {
  RandomStream stream(8, Purpose::kTest);
  EXPECT_EQ(UniformInt(stream, 5, 5), 5);
  const int64_t lo = INT64_MIN, hi = INT64_MAX;
  for (int i = 0; i < 100; ++i) (void)UniformInt(stream, lo, hi);  // full range: no hang
  for (int i = 0; i < 100; ++i) {
    const int64_t v = UniformInt(stream, INT64_MAX - 1, INT64_MAX);
    EXPECT_TRUE(v == INT64_MAX - 1 || v == INT64_MAX);
  }
}

TEST(Normal, MomentsMatch) {
  RandomStream stream(9, Purpose::kTest);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = Normal(stream, 2.0, 0.5);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 2.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.005);
}

TEST(Normal, IsThePolarMethodOnTheStream) {
  // Hand-run Marsaglia's method on the same words and compare bits.
  RandomStream reference(10, Purpose::kTest);
  RandomStream stream(10, Purpose::kTest);
  for (int i = 0; i < 200; ++i) {
    double expected = 0;
    for (;;) {
      const double u = 2.0 * Uniform01(reference) - 1.0;
      const double v = 2.0 * Uniform01(reference) - 1.0;
      const double s = u * u + v * v;
      if (s >= 1.0 || s == 0.0) continue;
      expected = u * std::sqrt(-2.0 * std::log(s) / s);
      break;
    }
    const double actual = Normal(stream, 0.0, 1.0);
    // Our log may differ from libm's in the last bits; the draw structure must not.
    EXPECT_NEAR(actual, expected, 1e-12 * (1 + std::fabs(expected)));
  }
  EXPECT_EQ(stream.words_drawn(), reference.words_drawn());
}

TEST(Bernoulli, Frequency) {
  RandomStream stream(11, Purpose::kTest);
  int hits = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) hits += Bernoulli(stream, 0.01) ? 1 : 0;
  EXPECT_NEAR(hits, 1000, 5 * std::sqrt(n * 0.01 * 0.99));
  EXPECT_FALSE(Bernoulli(stream, 0.0));
  EXPECT_TRUE(Bernoulli(stream, 1.0));
}

TEST(WeightedIndex, FollowsWeightsAndSkipsZeros) {
  RandomStream stream(12, Purpose::kTest);
  const std::vector<double> weights{1, 0, 3};
  std::vector<int> counts(3, 0);
  const int n = 40000;
  for (int i = 0; i < n; ++i) ++counts[WeightedIndex(stream, weights)];
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[0], n / 4, 5 * std::sqrt(n * 0.25 * 0.75));
  EXPECT_NEAR(counts[2], 3 * n / 4, 5 * std::sqrt(n * 0.25 * 0.75));
}

// Exact values: a change here changes every stored genome and replay; it needs a reason in
// its commit. (Computed once by this implementation; the tests above check the semantics.)
TEST(Distributions, PinnedOutputs) {
  RandomStream stream(2026, Purpose::kTest, 1, 2, 3);
  EXPECT_EQ(UniformInt(stream, 0, 99), 7);
  EXPECT_EQ(UniformInt(stream, 0, 99), 98);
  EXPECT_EQ(UniformInt(stream, 0, 99), 55);
  EXPECT_EQ(Bits(Normal(stream, 0, 1)), 0xbfd6f5a0f14aa945ULL);
  EXPECT_EQ(Bits(Normal(stream, 0, 1)), 0xbfe177174057f906ULL);
  EXPECT_EQ(Bits(Normal(stream, 0, 1)), 0x3ff6e23811f2d432ULL);
  EXPECT_EQ(Bits(UniformReal(stream, -1, 1)), 0xbfd5d9c4bcec6724ULL);
  EXPECT_EQ(Bits(UniformReal(stream, -1, 1)), 0x3fe2c70870e1470aULL);
}

}  // namespace
}  // namespace forage
