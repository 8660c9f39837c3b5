// The open world's ecology (docs/world.md): patchy food placed where its streams say and
// eaten down to a new patch, clearance from the living, the food-blind and sessile controls,
// and rival founders whose lines children keep. Worked out from the documented formulas,
// never from what the code happened to print.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "engine/genome/description.h"
#include "engine/genome/test_genomes.h"
#include "engine/rng/distributions.h"
#include "engine/sim/evaluation.h"
#include "engine/world/small_world.h"
#include "engine/world/world.h"

namespace forage {
namespace {

WorldSetup SmallWorld() {
  return test::SmallWorld(11);
}

WorldSeed Forager() {
  return {std::make_shared<const Genome>(test::DemoForager()), 0};
}

WorldState Found(const WorldSetup& setup, const WorldSeed& rival = {}) {
  WorldEvents events;
  Result<WorldState> state = FoundWorld(setup, Forager(), rival, 100, events);
  EXPECT_TRUE(state.ok()) << state.status().message();
  return state.ok() ? std::move(state).value() : WorldState{};
}

WorldState Steps(const WorldSetup& setup, const WorldState& state, uint64_t steps,
                 WorldEvents& events) {
  return test::StepWorld(setup, state, steps, events);
}

Vec2 Root(const WorldOrganism& o) {
  return {o.bodies[0], o.bodies[1]};  // block 0's position: the root
}

TEST(WorldPatches, ItemsLieInTheDiscTheirStreamsDraw) {
  WorldSetup setup = SmallWorld();
  setup.config.food_patches = 2;
  setup.config.patch_items = 3;
  setup.config.patch_radius = 1.5;
  WorldEvents events;
  WorldState after = Steps(setup, Found(setup), 1, events);
  ASSERT_EQ(events.appearances.size(), 6u);
  // Centres within size/2 - margin - radius = 10 - 1 - 1.5 m of the middle; items at radius
  // r * sqrt(u) and angle 2 pi v from their own item stream.
  const double half = 7.5;
  for (uint64_t p = 0; p < 2; ++p) {
    RandomStream centre(setup.config.seed, Purpose::kWorldPatch, p);
    const double cx = UniformReal(centre, -half, half), cy = UniformReal(centre, -half, half);
    for (uint64_t k = 0; k < 3; ++k) {
      const WorldItem& item = events.appearances[p * 3 + k];
      EXPECT_EQ(item.id, p * 3 + k);
      EXPECT_EQ(item.patch, p);
      EXPECT_EQ(item.appeared_step, 1u);
      RandomStream at(setup.config.seed, Purpose::kWorldFood, item.id);
      const double r = 1.5 * std::sqrt(UniformReal(at, 0, 1));
      const double a = UniformReal(at, 0, 2 * M_PI);
      EXPECT_NEAR(item.x, cx + r * std::cos(a), 1e-12);
      EXPECT_NEAR(item.y, cy + r * std::sin(a), 1e-12);
    }
  }
  EXPECT_EQ(after.patches_drawn, 2u);
  EXPECT_EQ(after.items_drawn, 6u);
  // Both patches lie: nothing new appears until one is eaten.
  WorldEvents later;
  Steps(setup, after, 50, later);
  EXPECT_TRUE(later.appearances.empty());
}

TEST(WorldPatches, APatchEatenToItsLastItemReappearsElsewhereAtOnce) {
  WorldSetup setup = SmallWorld();
  setup.config.food_patches = 2;
  setup.config.patch_items = 4;
  setup.config.food_energy = 10;
  WorldState start = Found(setup);
  const Vec2 root = Root(start.organisms[0]);
  // Patch 0: two items under the founder; patch 1: one item 6 m away.
  start.items = {{0, root[0], root[1], 0, 0},
                 {1, root[0] + 0.5, root[1], 0, 0},
                 {2, root[0] + 6, root[1], 0, 1}};
  start.items_drawn = 3;
  start.patches_drawn = 2;
  WorldEvents events;
  WorldState after = Steps(setup, start, 1, events);
  ASSERT_EQ(events.absorptions.size(), 2u);
  EXPECT_EQ(after.organisms[0].energy, 120.0);  // 100 + 2 x 10, nothing spent
  // Patch 0 is gone: patch 2 appears, its four items numbered from 3, in the same step.
  ASSERT_EQ(events.appearances.size(), 4u);
  for (uint64_t k = 0; k < 4; ++k) {
    EXPECT_EQ(events.appearances[k].id, 3 + k);
    EXPECT_EQ(events.appearances[k].patch, 2u);
    EXPECT_EQ(events.appearances[k].appeared_step, 1u);
  }
  EXPECT_EQ(after.patches_drawn, 3u);
  ASSERT_EQ(after.items.size(), 5u);
  EXPECT_EQ(after.items[0].id, 2u);  // patch 1's item still lies where it was
}

TEST(WorldPatches, NewPatchesKeepClearOfTheLiving) {
  WorldSetup setup = SmallWorld();
  setup.config.size = 30;
  setup.config.founders = 4;
  setup.config.food_patches = 6;
  setup.config.patch_items = 1;
  setup.config.patch_radius = 0.5;
  setup.config.food_clearance = 5;
  WorldState start = Found(setup);
  WorldEvents events;
  Steps(setup, start, 1, events);
  ASSERT_EQ(events.appearances.size(), 6u);
  // Centres at least 5 m from every root (as it stood at step 1, within a few millimetres of
  // its founding place): items at least 5 - 0.5 m, less what a root moved in one step.
  for (const WorldItem& item : events.appearances) {
    for (const WorldOrganism& o : start.organisms)
      EXPECT_GE(GroundDistance({item.x, item.y}, Root(o)), 4.49) << "item " << item.id;
  }
  // The same world without clearance puts some patch nearer: the test can fail.
  setup.config.food_clearance = 0;
  WorldEvents unclear;
  Steps(setup, start, 1, unclear);
  double nearest = INFINITY;
  for (const WorldItem& item : unclear.appearances) {
    for (const WorldOrganism& o : start.organisms)
      nearest = std::min(nearest, GroundDistance({item.x, item.y}, Root(o)));
  }
  EXPECT_LT(nearest, 4.49);
}

TEST(WorldControls, ASessileBodyWorksNoJoint) {
  WorldSetup setup = SmallWorld();
  setup.config.motor_cost = 0.001;
  setup.config.control = WorldControl::kSessile;
  WorldEvents events;
  WorldState sessile = Steps(setup, Found(setup), 500, events);
  setup.config.control = WorldControl::kNone;
  WorldState intact = Steps(setup, Found(setup), 500, events);
  ASSERT_EQ(sessile.organisms.size(), 1u);
  ASSERT_EQ(intact.organisms.size(), 1u);
  // The intact walker pays for its work over 9.5 s; the sessile body's motors only hold it
  // still.
  const double sessile_cost = 100 - sessile.organisms[0].energy;
  const double intact_cost = 100 - intact.organisms[0].energy;
  EXPECT_GT(intact_cost, 1.0);
  EXPECT_LT(sessile_cost, intact_cost / 4);
  // Its brain never switched on: its state is still the one it was built with.
  EXPECT_EQ(sessile.organisms[0].brain, Found(setup).organisms[0].brain);
}

TEST(WorldControls, FoodBlindnessChangesNothingButWhereFoodIsSeen) {
  WorldSetup setup = SmallWorld();
  WorldEvents events;
  // No food: the sensors read "food under the root" either way, so the twins move alike.
  WorldState intact = Steps(setup, Found(setup), 150, events);
  setup.config.control = WorldControl::kFoodBlind;
  WorldState blind = Steps(setup, Found(setup), 150, events);
  EXPECT_EQ(EncodeWorldState(intact), EncodeWorldState(blind));
  // With an item 5 m away, the blind twin sees it elsewhere and moves otherwise.
  WorldState start = Found(setup);
  start.items = {{0, Root(start.organisms[0])[0] + 5, Root(start.organisms[0])[1], 0, 0}};
  start.items_drawn = 1;
  WorldState blind_fed = Steps(setup, start, 150, events);
  setup.config.control = WorldControl::kNone;
  WorldState intact_fed = Steps(setup, start, 150, events);
  EXPECT_NE(FirstDifference(intact_fed, blind_fed), "");
}

TEST(WorldRivals, RivalsFoundAfterThePopulationAndChildrenKeepTheirLine) {
  WorldSetup setup = SmallWorld();
  setup.config.founders = 2;
  setup.config.rival_founders = 2;
  setup.config.rival_control = WorldControl::kFoodBlind;
  setup.config.cap = 12;
  setup.config.reproduce_at = 60;  // everyone gives birth at once
  setup.config.child_share = 0.5;
  WorldEvents founding;
  WorldSeed rival = Forager();
  rival.organism = 77;
  Result<WorldState> start = FoundWorld(setup, {Forager().genome, 5}, rival, 100, founding);
  ASSERT_TRUE(start.ok()) << start.status().message();
  ASSERT_EQ(founding.births.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(founding.births[i].lineage, i < 2 ? 0 : 1);
    EXPECT_EQ(founding.births[i].seeded_from, i < 2 ? 5u : 77u);
    EXPECT_EQ(start->organisms[i].lineage, i < 2 ? 0 : 1);
  }
  WorldEvents events;
  WorldState after = Steps(setup, *start, 3, events);
  std::map<uint64_t, uint8_t> line;
  for (const WorldOrganism& o : start->organisms) line[o.id] = o.lineage;
  ASSERT_GE(events.births.size(), 4u);
  for (const WorldBirth& b : events.births) {
    ASSERT_EQ(line.count(b.parent), 1u);
    EXPECT_EQ(b.lineage, line[b.parent]) << "organism " << b.organism;
    line[b.organism] = b.lineage;
  }
  for (const WorldOrganism& o : after.organisms) EXPECT_EQ(o.lineage, line[o.id]);
}

TEST(WorldRivals, StatesWithLinesAndPatchesRoundTripAndOthersKeepTheirFormat) {
  WorldSetup setup = SmallWorld();
  WorldState plain = Found(setup);
  EXPECT_EQ(EncodeWorldState(plain).substr(0, 4), "FWS1");
  setup.config.rival_founders = 1;
  setup.config.food_patches = 1;
  WorldEvents events;
  WorldState mixed = Steps(setup, Found(setup, Forager()), 5, events);
  ASSERT_EQ(mixed.organisms.size(), 2u);
  EXPECT_EQ(mixed.organisms[1].lineage, 1);
  const std::string bytes = EncodeWorldState(mixed);
  EXPECT_EQ(bytes.substr(0, 4), "FWS2");
  Result<WorldState> back = DecodeWorldState(bytes);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(FirstDifference(mixed, *back), "");
  EXPECT_EQ(back->items.size(), 5u);
  EXPECT_EQ(back->items[0].patch, 0u);
  EXPECT_EQ(back->patches_drawn, 1u);
  EXPECT_EQ(EncodeWorldState(*back), bytes);
}

TEST(WorldRivals, APatchyContestIsTheSameOnSeveralThreads) {
  WorldSetup setup = SmallWorld();
  setup.config.founders = 2;
  setup.config.rival_founders = 2;
  setup.config.rival_control = WorldControl::kFoodBlind;
  setup.config.food_patches = 2;
  setup.config.food_clearance = 3;
  setup.config.basal_cost = 1;
  setup.config.motor_cost = 0.001;
  setup.config.reproduce_at = 110;
  setup.config.food_energy = 20;
  const WorldState start = Found(setup, Forager());
  WorldEvents events;
  Result<WorldState> serial = RunEpoch(setup, start, events);
  ASSERT_TRUE(serial.ok());
  const std::string expected = EncodeWorldState(*serial);
  std::vector<std::string> got(2);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      WorldEvents e;
      Result<WorldState> r = RunEpoch(setup, start, e);
      if (r.ok()) got[t] = EncodeWorldState(*r);
    });
  }
  for (std::thread& t : threads) t.join();
  for (const std::string& g : got) EXPECT_EQ(g, expected);
}

// Islands: every organism in an ODE world of its own, stepped by any number of threads. Enough
// organisms (20) that the step is shared between threads; births add islands mid-epoch.
TEST(WorldIslands, AnyNumberOfThreadsStepsTheSameWorld) {
  WorldSetup setup = SmallWorld();
  setup.config.islands = true;
  setup.config.collisions = false;
  setup.config.size = 30;
  setup.config.founders = 20;
  setup.config.cap = 40;
  setup.config.food_patches = 4;
  setup.config.food_energy = 30;
  setup.config.basal_cost = 2;
  setup.config.motor_cost = 0.001;
  setup.config.reproduce_at = 100;  // the founders give birth at once: islands are added
  const WorldState start = Found(setup);
  std::vector<std::string> got;
  for (unsigned threads : {1u, 2u, 3u}) {
    setup.threads = threads;
    WorldEvents events;
    Result<WorldState> end = RunEpoch(setup, start, events);
    ASSERT_TRUE(end.ok()) << end.status().message();
    EXPECT_GT(events.births.size(), 0u);
    got.push_back(EncodeWorldState(*end));
    for (const WorldOrganism& o : end->organisms) EXPECT_NE(o.shuffle, 0u) << o.id;
  }
  EXPECT_EQ(got[1], got[0]);
  EXPECT_EQ(got[2], got[0]);
  // Each island shuffles with its own stream: the state stores it, and a resumed epoch
  // continues it (two epochs straight against one, decoded, then the next).
  setup.threads = 2;
  WorldEvents events;
  Result<WorldState> e1 = RunEpoch(setup, start, events);
  ASSERT_TRUE(e1.ok());
  Result<WorldState> e2 = RunEpoch(setup, *e1, events);
  ASSERT_TRUE(e2.ok());
  Result<WorldState> stored = DecodeWorldState(EncodeWorldState(*e1));
  ASSERT_TRUE(stored.ok());
  for (WorldOrganism& o : stored->organisms) {
    for (const WorldOrganism& f : e1->organisms)
      if (f.id == o.id) o.genome = f.genome;
  }
  setup.threads = 1;
  Result<WorldState> again = RunEpoch(setup, *stored, events);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(FirstDifference(*e2, *again), "");
}

TEST(WorldIslands, AnIslandIsItsOrganismsOwnWorld) {
  // One organism alone: on an island it meets the same ground and walls, but its solver
  // shuffles from its own stream, so its bits are its own; the same island twice is the same.
  WorldSetup setup = SmallWorld();
  setup.config.collisions = false;
  WorldEvents events;
  const WorldState shared = Steps(setup, Found(setup), 100, events);
  setup.config.islands = true;
  const WorldState island = Steps(setup, Found(setup), 100, events);
  EXPECT_EQ(EncodeWorldState(island), EncodeWorldState(Steps(setup, Found(setup), 100, events)));
  ASSERT_EQ(island.organisms.size(), 1u);
  EXPECT_NE(island.organisms[0].shuffle, 0u);
  EXPECT_EQ(shared.organisms[0].shuffle, 0u);
  // The walker stands on the same ground: it ends near where the shared world's did.
  EXPECT_LT(GroundDistance(Root(island.organisms[0]), Root(shared.organisms[0])), 0.5);
}

TEST(WorldConfigFile, EcologyKeysParseAndOldConfigsKeepTheirCanonicalText) {
  Result<WorldConfig> c = ParseWorldConfig(
      "[food]\npatches = 3\npatch_items = 4\npatch_radius = 1.5\nclearance = 6\n"
      "[population]\ncontrol = \"sessile\"\n[rival]\nfounders = 4\ncontrol = \"food-blind\"\n",
      "w.toml");
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->food_patches, 3u);
  EXPECT_EQ(c->patch_items, 4u);
  EXPECT_EQ(c->food_clearance, 6.0);
  EXPECT_EQ(c->control, WorldControl::kSessile);
  EXPECT_EQ(c->rival_control, WorldControl::kFoodBlind);
  EXPECT_EQ(c->all_founders(), 14u);
  Result<WorldConfig> again = ParseWorldConfig(CanonicalWorldText(*c), "canonical");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(CanonicalWorldText(*again), CanonicalWorldText(*c));
  // A config without the new keys writes none of them: stored worlds keep their hashes.
  const std::string plain = CanonicalWorldText(WorldConfig{});
  for (const char* key : {"patch", "clearance", "control", "[rival]", "islands"})
    EXPECT_EQ(plain.find(key), std::string::npos) << key;

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[rival]\ncontrol = \"sessile\"\n", "rival.founders is 0"},
      {"[rival]\nfounders = 2\nseed = \"best\"\ngenome = \"a.genome\"\n", "rival.genome"},
      {"[rival]\nfounders = 95\n", "exceeds population.cap"},
      {"[population]\ncontrol = \"blind\"\n", "w.toml:2: key 'population.control': unknown"},
      {"[food]\npatches = 1\npatch_radius = 14\n", "food.patch_radius"},
      {"[food]\npatch_items = 0\n", "key 'food.patch_items'"},
      {"[food]\nclearance = -1\n", "key 'food.clearance'"},
      {"[world]\nislands = true\n",
       "world.islands: organisms on islands of their own never collide"},
  };
  for (const auto& [text, expected] : bad) {
    Result<WorldConfig> r = ParseWorldConfig(text, "w.toml");
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.status().message().find(expected), std::string::npos)
        << text << "\n -> " << r.status().message();
  }
}

}  // namespace
}  // namespace forage
