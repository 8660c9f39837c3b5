#include "engine/math/det_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "engine/rng/distributions.h"

namespace forage {
namespace {

uint64_t Bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

TEST(DetLog, SpecialValues) {
  EXPECT_EQ(det::Log(1.0), 0.0);
  EXPECT_TRUE(std::isinf(det::Log(0.0)) && det::Log(0.0) < 0);
  EXPECT_TRUE(std::isnan(det::Log(-1.0)));
  EXPECT_TRUE(std::isnan(det::Log(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isinf(det::Log(std::numeric_limits<double>::infinity())));
  EXPECT_NEAR(det::Log(std::exp(1.0)), 1.0, 1e-15);
  EXPECT_NEAR(det::Log(std::numeric_limits<double>::denorm_min()), -744.44007192138126, 1e-12);
}

TEST(DetLog, AgreesWithLibmToAFewUlps) {
  RandomStream stream(1, Purpose::kTest);
  for (int i = 0; i < 100000; ++i) {
    const double x = std::exp(UniformReal(stream, -700, 700));
    const double expected = std::log(x);
    EXPECT_NEAR(det::Log(x), expected, 4e-16 * std::max(1.0, std::fabs(expected))) << x;
  }
}

TEST(DetLog, PinnedBits) {
  EXPECT_EQ(Bits(det::Log(0.5)), 0xbfe62e42fefa39efULL);
  EXPECT_EQ(Bits(det::Log(10.0)), 0x40026bb1bbb55516ULL);
  EXPECT_EQ(Bits(det::Log(1e-300)), 0xc085963447f87fb5ULL);
  EXPECT_EQ(Bits(det::Log(123456.789)), 0x40277281cad8a844ULL);
}

TEST(DetSinCos, HandValues) {
  const double pi = 3.14159265358979323846;
  EXPECT_EQ(det::Sin(0.0), 0.0);
  EXPECT_EQ(det::Cos(0.0), 1.0);
  EXPECT_NEAR(det::Sin(pi / 2), 1.0, 1e-16);
  EXPECT_NEAR(det::Cos(pi), -1.0, 1e-16);
  EXPECT_NEAR(det::Sin(pi / 6), 0.5, 1e-16);
  EXPECT_NEAR(det::Cos(pi / 3), 0.5, 2e-16);
  EXPECT_NEAR(det::Sin(-pi / 4), -std::sqrt(0.5), 2e-16);
  EXPECT_TRUE(std::isnan(det::Sin(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(det::Cos(std::numeric_limits<double>::quiet_NaN())));
}

TEST(DetSinCos, AgreeWithLibmToAFewUlps) {
  RandomStream stream(2, Purpose::kTest);
  for (int i = 0; i < 100000; ++i) {
    const double x = UniformReal(stream, -1000, 1000);
    EXPECT_NEAR(det::Sin(x), std::sin(x), 4e-16) << x;
    EXPECT_NEAR(det::Cos(x), std::cos(x), 4e-16) << x;
  }
}

TEST(DetSinCos, PythagoreanIdentity) {
  RandomStream stream(3, Purpose::kTest);
  for (int i = 0; i < 10000; ++i) {
    const double x = UniformReal(stream, -50, 50);
    const double s = det::Sin(x), c = det::Cos(x);
    EXPECT_NEAR(s * s + c * c, 1.0, 4e-16);
  }
}

}  // namespace
}  // namespace forage
