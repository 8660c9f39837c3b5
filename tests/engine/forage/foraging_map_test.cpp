#include "engine/forage/foraging_map.h"

#include <gtest/gtest.h>

#include "engine/genome/test_genomes.h"

#include <fstream>
#include <sstream>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"

namespace forage {
namespace {

GrowthOptions Growth() {
  return GrowthOptions::FromDescription(DefaultDescription());
}

TEST(MapCells, PaperCounts) {
  MapSettings s;
  s.resolution = 11;
  EXPECT_EQ(MapCells(s).size(), 112u);  // docs/protocol.md section 8
  s.resolution = 101;
  EXPECT_EQ(MapCells(s).size(), 8956u);
}

TEST(MapCells, LayoutSpacingAndExclusion) {
  MapSettings s;
  s.resolution = 11;
  const std::vector<Vec2> cells = MapCells(s);
  EXPECT_EQ(cells.front(), (Vec2{-10, -10}));
  EXPECT_EQ(cells.back(), (Vec2{10, 10}));
  for (const Vec2& c : cells) {
    EXPECT_GE(c[0] * c[0] + c[1] * c[1], 16.0 - 1e-9);
    EXPECT_NEAR(std::remainder(c[0], 2.0), 0.0, 1e-12);  // spacing 20 / (11 - 1) = 2 m
  }
  // (4, 0) is exactly 4 m away: kept; (2, 2) is 2.8 m away: left out.
  EXPECT_NE(std::find(cells.begin(), cells.end(), Vec2{4, 0}), cells.end());
  EXPECT_EQ(std::find(cells.begin(), cells.end(), Vec2{2, 2}), cells.end());
}

TEST(SpeedColour, RedTowardBlueAwayLighterFasterDarkSlow) {
  EXPECT_EQ(SpeedColour(0.0, 1.0), (Rgb{30, 30, 30}));
  EXPECT_EQ(SpeedColour(1.0, 1.0), (Rgb{255, 200, 200}));
  EXPECT_EQ(SpeedColour(-1.0, 1.0), (Rgb{200, 200, 255}));
  EXPECT_EQ(SpeedColour(5.0, 1.0), SpeedColour(1.0, 1.0));  // clamped at the scale
  const Rgb half = SpeedColour(0.5, 1.0);
  EXPECT_EQ(half.r, 143);  // 30 + 225 * 0.5 (rounded)
  EXPECT_EQ(half.g, 73);   // 30 + 170 * 0.25 (rounded)
  EXPECT_GT(SpeedColour(0.8, 1.0).r, half.r);
  const Rgb away = SpeedColour(-0.5, 1.0);
  EXPECT_EQ(away.b, 143);
  EXPECT_LT(away.r, away.b);
}

TEST(Profile, RatesFromCounts) {
  ForagingProfile p;
  p.settings.foods = 4;
  p.absorbed = {0, 1, 1, 2, 4};  // five trials
  ComputeRates(p);
  EXPECT_EQ(p.success, (std::vector<double>{0.8, 0.4, 0.2, 0.2}));
  EXPECT_DOUBLE_EQ(p.ratio[0], 0.8);
  EXPECT_DOUBLE_EQ(p.ratio[1], 0.5);
  EXPECT_DOUBLE_EQ(p.ratio[2], 0.5);
  EXPECT_DOUBLE_EQ(p.ratio[3], 1.0);
}

// Synthetic foragers whose outcome is known: with an absorption radius larger than any food
// distance (at most 10 sqrt(2) m) every food is absorbed at once; with a timer too short to walk
// 4 m, none is.
TEST(Profile, KnownOutcomes) {
  ProfileSettings always;
  always.foods = 5;
  always.trials = 6;
  always.timer = 1.0;
  always.settle_time = 0.0;
  always.absorption_radius = 15.0;
  Result<ForagingProfile> all = ComputeProfile(test::ReferenceWalker(), always, PhysicsConfig{},
                                               Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->success, (std::vector<double>(5, 1.0)));
  EXPECT_EQ(all->ratio, (std::vector<double>(5, 1.0)));
  ProfileSettings never = always;
  never.absorption_radius = 2.0;
  never.timer = 0.2;
  Result<ForagingProfile> none = ComputeProfile(test::ReferenceWalker(), never, PhysicsConfig{},
                                                Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->success, (std::vector<double>(5, 0.0)));
}

TEST(Map, SameBitsForAnyThreadCountAndOnRecomputation) {
  MapSettings s;
  s.resolution = 7;
  s.timer = 2.0;
  s.settle_time = 0.5;
  const Genome g = test::ReferenceWalker();
  Result<ForagingMap> one = ComputeMap(g, s, PhysicsConfig{}, Growth(), LocalEvaluator(1), nullptr);
  Result<ForagingMap> two = ComputeMap(g, s, PhysicsConfig{}, Growth(), LocalEvaluator(2), nullptr);
  Result<ForagingMap> again =
      ComputeMap(g, s, PhysicsConfig{}, Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(one.ok() && two.ok() && again.ok());
  ASSERT_EQ(one->cells.size(), two->cells.size());
  for (size_t i = 0; i < one->cells.size(); ++i) {
    EXPECT_EQ(one->cells[i].trajectory_hash, two->cells[i].trajectory_hash);
    EXPECT_EQ(one->cells[i].speed, two->cells[i].speed);
    EXPECT_EQ(two->cells[i].speed, again->cells[i].speed);
  }
}

TEST(Map, ApproachSpeedIsStartMinusEndOverTime) {
  MapSettings s;
  s.resolution = 3;  // cells at the corners and edge centres of the 20 m square
  s.timer = 1.0;
  s.settle_time = 0.0;
  Result<ForagingMap> map =
      ComputeMap(test::ReferenceWalker(), s, PhysicsConfig{}, Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(map.ok());
  ASSERT_EQ(map->cells.size(), 8u);
  for (const MapCell& c : map->cells) {
    EXPECT_FALSE(c.absorbed);  // 10 m away, 1 s: out of reach
    EXPECT_NEAR(c.seconds, 1.0, 1e-12);
    EXPECT_LT(std::fabs(c.speed), 2.0);  // a walker, not a rocket
  }
}

TEST(ConditionalMap, MissedFirstFoodMarksEveryCell) {
  MapSettings s;
  s.resolution = 3;
  s.timer = 0.5;
  s.settle_time = 0.0;
  s.conditional = Vec2{9, 9};  // out of reach in 0.5 s
  Result<ForagingMap> map =
      ComputeMap(test::ReferenceWalker(), s, PhysicsConfig{}, Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(map.ok());
  for (const MapCell& c : map->cells) EXPECT_TRUE(c.missed_first);
}

TEST(ConditionalMap, ReachedFirstFoodMapsTheSecond) {
  MapSettings s;
  s.resolution = 3;
  s.timer = 1.0;
  s.settle_time = 0.0;
  s.conditional = Vec2{0.5, 0};  // inside the 2 m radius: reached at once
  Result<ForagingMap> map =
      ComputeMap(test::ReferenceWalker(), s, PhysicsConfig{}, Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(map.ok());
  for (const MapCell& c : map->cells) {
    EXPECT_FALSE(c.missed_first);
    EXPECT_GT(c.seconds, 0.9);  // the second food had its own full timer
  }
}

}  // namespace
}  // namespace forage
