#include "engine/forage/foraging_map.h"

#include <gtest/gtest.h>

#include "engine/genome/test_genomes.h"

#include <bit>
#include <fstream>
#include <sstream>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/rng/philox_stream.h"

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

// A cell ends when its food is absorbed (engine version 4); its value must be exactly the one
// the full timer gives. Cells within reach of a wide radius are absorbed, the far ones are not.
// The reference walker is blind to food, so its map is read off one shared simulation; the
// demo forager is not, so each of its cells is simulated: both must give the same bits as the
// cells' own full simulations.
class MapCellsEqualTheirOwnSimulations : public ::testing::TestWithParam<bool> {};

TEST_P(MapCellsEqualTheirOwnSimulations, EndingWhenDecidedChangesNoValue) {
  const bool blind = GetParam();
  const Genome g = blind ? test::ReferenceWalker() : test::DemoForager();
  EvaluationSpec probe;
  probe.directions = 1;
  probe.placement = "fixed";
  probe.foods_per_simulation = 1;
  probe.fixed_foods = {{5, 0}};
  ASSERT_EQ(ReadsFoodSensors(g, probe, Growth()), std::optional<bool>(!blind));
  MapSettings s;
  s.resolution = 5;
  s.half_width = 6.0;
  s.min_distance = 0.0;
  s.timer = 3.0;
  s.settle_time = 0.5;
  s.absorption_radius = 4.5;
  Result<ForagingMap> map = ComputeMap(g, s, PhysicsConfig{}, Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(map.ok());
  size_t absorbed = 0, missed = 0;
  for (const MapCell& c : map->cells) {
    EvaluationSpec full;
    full.directions = 1;
    full.placement = "fixed";
    full.foods_per_simulation = 1;
    full.fixed_foods = {c.position};
    full.timer = s.timer;
    full.settle_time = s.settle_time;
    full.absorption_radius = s.absorption_radius;
    full.fitness = "c";
    Result<EvaluationResult> r = Evaluate(g, full, PhysicsConfig{}, Growth());
    ASSERT_TRUE(r.ok() && r->valid);
    const SimulationResult::FoodEpisode& e = r->simulations[0].episodes[0];
    const double speed = e.seconds > 0 ? (e.start_distance - e.end_distance) / e.seconds : 0.0;
    EXPECT_EQ(c.absorbed, e.absorbed);
    EXPECT_EQ(std::bit_cast<uint64_t>(c.seconds), std::bit_cast<uint64_t>(e.seconds));
    EXPECT_EQ(std::bit_cast<uint64_t>(c.speed), std::bit_cast<uint64_t>(speed));
    if (c.absorbed) {
      ++absorbed;
      EXPECT_LT(c.seconds, s.timer);
      EXPECT_NE(c.trajectory_hash, r->simulations[0].trajectory_hash);  // fewer steps
    } else {
      ++missed;
      EXPECT_EQ(c.trajectory_hash, r->simulations[0].trajectory_hash);  // the whole timer
    }
  }
  EXPECT_GT(absorbed, 0u);
  EXPECT_GT(missed, 0u);
}
INSTANTIATE_TEST_SUITE_P(BlindAndSighted, MapCellsEqualTheirOwnSimulations, ::testing::Bool());

// Profiles end a trial when its last food is absorbed; the counts are those of full trials.
TEST(Profile, EndingATrialWhenDecidedChangesNoCount) {
  ProfileSettings p;
  p.foods = 2;
  p.trials = 8;
  p.timer = 2.0;
  p.settle_time = 0.5;
  p.absorption_radius = 9.0;
  const Genome g = test::ReferenceWalker();
  Result<ForagingProfile> profile =
      ComputeProfile(g, p, PhysicsConfig{}, Growth(), LocalEvaluator(2), nullptr);
  ASSERT_TRUE(profile.ok());
  Result<ForagingProfile> again =
      ComputeProfile(g, p, PhysicsConfig{}, Growth(), LocalEvaluator(1), nullptr);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(profile->absorbed, again->absorbed);
  uint32_t total = 0;
  for (uint32_t trial = 0; trial < p.trials; ++trial) {
    EvaluationSpec full;
    full.directions = 1;
    full.placement = "random";
    full.foods_per_simulation = p.foods;
    full.timer = p.timer;
    full.settle_time = p.settle_time;
    full.absorption_radius = p.absorption_radius;
    full.fitness = "c";
    RandomStream stream(p.seed, Purpose::kValidation, 1, trial);
    full.food_seed = stream.NextU64() >> 1;
    Result<EvaluationResult> r = Evaluate(g, full, PhysicsConfig{}, Growth());
    ASSERT_TRUE(r.ok() && r->valid);
    EXPECT_EQ(profile->absorbed[trial], r->simulations[0].foods_absorbed) << trial;
    total += profile->absorbed[trial];
  }
  EXPECT_GT(total, 0u);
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
