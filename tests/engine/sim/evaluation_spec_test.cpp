#include "engine/sim/evaluation_spec.h"

#include <gtest/gtest.h>

#include <cmath>

namespace forage {
namespace {

TEST(FoodPlacement, PrimaryDirectionsCounterClockwiseFromFront) {
  EvaluationSpec spec;
  spec.directions = 4;
  spec.noise = 0;
  const Vec2 origin{0, 0};
  const Vec2 expected[] = {{10, 0}, {0, 10}, {-10, 0}, {0, -10}};  // front, left, back, right
  for (uint32_t i = 0; i < 4; ++i) {
    const Vec2 f = PlaceFood(spec, i, 0, origin);
    EXPECT_NEAR(f[0], expected[i][0], 1e-14) << i;
    EXPECT_NEAR(f[1], expected[i][1], 1e-14) << i;
  }
  spec.directions = 8;
  const Vec2 diagonal = PlaceFood(spec, 1, 0, origin);  // 45 degrees
  EXPECT_NEAR(diagonal[0], 10 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(diagonal[1], 10 / std::sqrt(2.0), 1e-14);
}

TEST(FoodPlacement, NextFoodIsPlacedFromWhereTheOrganismIs) {
  EvaluationSpec spec;
  spec.directions = 2;
  spec.noise = 0;
  const Vec2 f = PlaceFood(spec, 1, 2, {3, -1});  // back: pi
  EXPECT_NEAR(f[0], -7, 1e-14);
  EXPECT_NEAR(f[1], -1, 1e-14);
}

TEST(FoodPlacement, NoiseStaysWithinPTimesTheDistance) {
  EvaluationSpec spec;
  spec.directions = 1;
  spec.noise = 0.05;  // +-0.5 m per axis
  double largest = 0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    spec.food_seed = seed;
    const Vec2 f = PlaceFood(spec, 0, static_cast<uint32_t>(seed % 3), {0, 0});
    ASSERT_LE(std::fabs(f[0] - 10), 0.5);
    ASSERT_LE(std::fabs(f[1]), 0.5);
    largest = std::max(largest, std::fabs(f[1]));
  }
  EXPECT_GT(largest, 0.45);  // the whole band is used
}

TEST(FoodPlacement, RandomPlacementInTheSquareButNotTooClose) {
  EvaluationSpec spec;
  spec.placement = "random";
  double nearest = 1e9, farthest = 0;
  for (uint64_t seed = 0; seed < 3000; ++seed) {
    spec.food_seed = seed;
    const Vec2 f = PlaceFood(spec, 0, 0, {5, 5});
    const double x = f[0] - 5, y = f[1] - 5;
    ASSERT_LE(std::fabs(x), 10);
    ASSERT_LE(std::fabs(y), 10);
    const double r = std::sqrt(x * x + y * y);
    ASSERT_GE(r, 4);
    nearest = std::min(nearest, r);
    farthest = std::max(farthest, r);
  }
  EXPECT_LT(nearest, 4.2);
  EXPECT_GT(farthest, 13);  // corners of the square are reached
}

TEST(FoodPlacement, SameForEveryOrganismOfAGeneration) {
  EvaluationSpec spec;
  spec.noise = 0.5;
  spec.food_seed = 77;
  const Vec2 a = PlaceFood(spec, 2, 1, {1, 1}), b = PlaceFood(spec, 2, 1, {1, 1});
  EXPECT_EQ(a, b);
  spec.food_seed = 78;
  EXPECT_NE(PlaceFood(spec, 2, 1, {1, 1}), a);
}

TEST(EvaluationSpec, ValidationNamesTheValue) {
  struct Case {
    void (*edit)(EvaluationSpec&);
    const char* expected;
  };
  const Case cases[] = {
      {[](EvaluationSpec& s) { s.directions = 3; }, "directions 3 is not one of 1, 2, 4, 8"},
      {[](EvaluationSpec& s) { s.directions = 0; }, "directions 0 is not one of"},
      {[](EvaluationSpec& s) { s.noise = -0.1; }, "noise -0.1 is outside [0, 10]"},
      {[](EvaluationSpec& s) { s.timer = 0; }, "timer 0 must be > 0"},
      {[](EvaluationSpec& s) { s.timer = -5; }, "timer -5 must be > 0"},
      {[](EvaluationSpec& s) { s.foods_per_simulation = 0; }, "foods 0 is outside [1, 100]"},
      {[](EvaluationSpec& s) { s.food_distance = NAN; }, "food distance nan is outside"},
  };
  for (const Case& c : cases) {
    EvaluationSpec spec;
    c.edit(spec);
    const Status s = Validate(spec);
    ASSERT_FALSE(s.ok()) << c.expected;
    EXPECT_NE(s.message().find(c.expected), std::string::npos) << s.message();
  }
  EXPECT_TRUE(Validate(EvaluationSpec{}).ok());
}

}  // namespace
}  // namespace forage
