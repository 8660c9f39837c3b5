// The open world on small worlds whose energy, absorption, births and deaths can be worked
// out by hand, and the determinism contract: an epoch is a pure function of its start state.
#include "engine/world/world.h"

#include <gtest/gtest.h>

#include <thread>

#include "engine/genome/description.h"
#include "engine/genome/test_genomes.h"
#include "engine/rng/distributions.h"
#include "engine/sim/evaluation.h"
#include "engine/world/small_world.h"

namespace forage {
namespace {

WorldSetup SmallWorld() {
  return test::SmallWorld(7);
}

std::shared_ptr<const Genome> Forager() {
  return std::make_shared<const Genome>(test::DemoForager());
}

struct Started {
  WorldState state;
  WorldEvents events;
};

Started Found(const WorldSetup& setup, uint64_t first_id = 100) {
  Started s;
  Result<WorldState> state = FoundWorld(setup, {Forager()}, {}, first_id, s.events);
  EXPECT_TRUE(state.ok()) << state.status().message();
  s.state = std::move(state).value();
  return s;
}

WorldState Steps(const WorldSetup& setup, const WorldState& state, uint64_t steps,
                 WorldEvents& events) {
  return test::StepWorld(setup, state, steps, events);
}

// Genomes are the store's: a decoded state gets them back by id.
void GiveGenomes(WorldState& decoded, const WorldState& from) {
  for (WorldOrganism& o : decoded.organisms) {
    for (const WorldOrganism& f : from.organisms)
      if (f.id == o.id) o.genome = f.genome;
  }
}

TEST(World, FoundersAreClonesAtStreamPlaces) {
  WorldSetup setup = SmallWorld();
  setup.config.founders = 3;
  Started s = Found(setup);
  ASSERT_EQ(s.state.organisms.size(), 3u);
  ASSERT_EQ(s.events.births.size(), 3u);
  EXPECT_EQ(s.state.next_organism, 103u);
  const double half = setup.config.size / 2 - setup.config.food_margin;
  for (uint32_t i = 0; i < 3; ++i) {
    const WorldOrganism& o = s.state.organisms[i];
    EXPECT_EQ(o.id, 100u + i);
    EXPECT_EQ(o.parent, 0u);
    EXPECT_EQ(o.energy, 100.0);
    EXPECT_LE(std::fabs(o.birth.x), half);
    EXPECT_LE(std::fabs(o.birth.y), half);
    EXPECT_FALSE(o.bodies.empty());
  }
  // The first founder takes the first place its stream draws (nothing is taken yet).
  RandomStream place(setup.config.seed, Purpose::kWorldFounder, 0);
  EXPECT_EQ(s.state.organisms[0].birth.x, UniformReal(place, -half, half));
  EXPECT_EQ(s.state.organisms[0].birth.y, UniformReal(place, -half, half));
}

TEST(World, BasalCostStarvesOnTheStepEnergyReachesZero) {
  WorldSetup setup = SmallWorld();
  setup.config.basal_cost = 50;  // 50 * 0.02 s = exactly 1 per step
  setup.config.initial_energy = 10;
  Started s = Found(setup);
  WorldEvents events;
  WorldState after = Steps(setup, s.state, 9, events);
  ASSERT_EQ(after.organisms.size(), 1u);
  EXPECT_EQ(after.organisms[0].energy, 1.0);
  EXPECT_TRUE(events.deaths.empty());
  after = Steps(setup, after, 1, events);
  EXPECT_TRUE(after.organisms.empty());
  ASSERT_EQ(events.deaths.size(), 1u);
  EXPECT_EQ(events.deaths[0].organism, 100u);
  EXPECT_EQ(events.deaths[0].cause, "starved");
  EXPECT_EQ(events.deaths[0].step, 10u);
  EXPECT_EQ(events.deaths[0].age_steps, 10u);
}

TEST(World, MaximumAgeEndsALife) {
  WorldSetup setup = SmallWorld();
  setup.config.max_age = 1;  // 50 steps
  Started s = Found(setup);
  WorldEvents events;
  WorldState after = Steps(setup, s.state, 49, events);
  EXPECT_EQ(after.organisms.size(), 1u);
  after = Steps(setup, after, 1, events);
  ASSERT_EQ(events.deaths.size(), 1u);
  EXPECT_EQ(events.deaths[0].cause, "old age");
  EXPECT_EQ(events.deaths[0].step, 50u);
}

// An item under the root is absorbed after the first step: energy 100 - 1 + 40 = 139. Above
// the threshold of 120 the organism gives birth at once: the child takes half, 69.5.
TEST(World, AbsorptionThenBirthShareTheEnergy) {
  WorldSetup setup = SmallWorld();
  setup.config.basal_cost = 50;
  setup.config.food_energy = 40;
  setup.config.reproduce_at = 120;
  setup.config.child_share = 0.5;
  Started s = Found(setup);
  const WorldOrganism& founder = s.state.organisms[0];
  s.state.items.push_back({0, founder.bodies[0], founder.bodies[1], 0});
  s.state.items.push_back({1, founder.bodies[0] + 5, founder.bodies[1], 0});  // too far
  s.state.items_drawn = 2;
  WorldEvents events;
  WorldState after = Steps(setup, s.state, 1, events);
  ASSERT_EQ(events.absorptions.size(), 1u);
  EXPECT_EQ(events.absorptions[0].item, 0u);
  EXPECT_EQ(events.absorptions[0].organism, 100u);
  EXPECT_EQ(events.absorptions[0].energy_after, 139.0);
  ASSERT_EQ(after.items.size(), 1u);
  EXPECT_EQ(after.items[0].id, 1u);
  ASSERT_EQ(events.births.size(), 1u);
  const WorldBirth& b = events.births[0];
  EXPECT_EQ(b.organism, 101u);
  EXPECT_EQ(b.parent, 100u);
  EXPECT_EQ(b.energy, 69.5);
  EXPECT_EQ(b.key.purpose, Purpose::kWorldBirth);
  EXPECT_EQ(b.key.id0, 0u);
  // The child stands birth_distance (2 m) from the parent's root, the way its stream drew.
  RandomStream place(setup.config.seed, Purpose::kWorldBirth, 0, 0);
  const double angle = UniformReal(place, 0, 2 * M_PI);
  // (kept `food_margin` inside the walls: 9 m from the centre here).
  auto inside = [](double v) { return std::clamp(v, -9.0, 9.0); };
  EXPECT_NEAR(b.place.x, inside(after.organisms[0].bodies[0] + 2 * std::cos(angle)), 1e-12);
  EXPECT_NEAR(b.place.y, inside(after.organisms[0].bodies[1] + 2 * std::sin(angle)), 1e-12);
  ASSERT_EQ(after.organisms.size(), events.deaths.empty() ? 2u : 1u);
  EXPECT_EQ(after.organisms[0].energy, 69.5);
  EXPECT_EQ(after.births_drawn, 1u);
  EXPECT_EQ(after.next_organism, 102u);
  EXPECT_EQ(after.since_census.births, 1u);
  EXPECT_EQ(after.since_census.absorptions, 1u);
}

TEST(World, FullPopulationDelaysBirths) {
  WorldSetup setup = SmallWorld();
  setup.config.cap = 1;
  setup.config.reproduce_at = 50;  // the founder starts above it
  Started s = Found(setup);
  WorldEvents events;
  WorldState after = Steps(setup, s.state, 5, events);
  EXPECT_TRUE(events.births.empty());
  EXPECT_EQ(after.organisms.size(), 1u);
  EXPECT_EQ(after.organisms[0].energy, 100.0);
  EXPECT_EQ(after.births_drawn, 0u);
}

TEST(World, FoodAppearsAtTheRateFromItsStream) {
  WorldSetup setup = SmallWorld();
  setup.config.food_rate = 1;  // one item every 50 steps
  setup.config.food_max = 2;
  Started s = Found(setup);
  WorldEvents events;
  WorldState after = Steps(setup, s.state, 150, events);
  ASSERT_EQ(events.appearances.size(), 2u);  // the third waits: two lie about
  const double half = setup.config.size / 2 - setup.config.food_margin;
  for (uint64_t k = 0; k < 2; ++k) {
    RandomStream place(setup.config.seed, Purpose::kWorldFood, k);
    EXPECT_EQ(events.appearances[k].id, k);
    EXPECT_EQ(events.appearances[k].appeared_step, 50 * (k + 1));
    EXPECT_EQ(events.appearances[k].x, UniformReal(place, -half, half));
    EXPECT_EQ(events.appearances[k].y, UniformReal(place, -half, half));
  }
  EXPECT_EQ(after.items_drawn, 2u);
}

TEST(World, CensusEverySecondCountsWhatHappened) {
  WorldSetup setup = SmallWorld();
  setup.config.basal_cost = 50;
  setup.config.initial_energy = 60;  // starves at step 60, within the second census
  Started s = Found(setup);
  WorldEvents events;
  Steps(setup, s.state, 100, events);
  ASSERT_EQ(events.censuses.size(), 2u);
  EXPECT_EQ(events.censuses[0].step, 50u);
  EXPECT_EQ(events.censuses[0].population, 1u);
  EXPECT_EQ(events.censuses[0].energy, 10.0);
  EXPECT_EQ(events.censuses[0].counts.deaths, 0u);
  EXPECT_EQ(events.censuses[1].population, 0u);
  EXPECT_EQ(events.censuses[1].counts.deaths, 1u);
}

// Two clones built in the same place: with collisions off they pass through each other and
// move exactly alike (at 8 solver iterations ODE does not shuffle rows, so two identical
// islands are solved alike); with collisions on their contacts push them apart.
TEST(World, CollisionsBetweenOrganismsCanBeSwitchedOff) {
  for (bool collisions : {false, true}) {
    WorldSetup setup = SmallWorld();
    setup.config.physics.solver_iterations = 8;
    setup.config.founders = 2;
    setup.config.collisions = collisions;
    Started s = Found(setup);
    s.state.organisms[1].birth = s.state.organisms[0].birth;
    s.state.organisms[1].bodies = s.state.organisms[0].bodies;
    WorldEvents events;
    WorldState after = Steps(setup, s.state, 20, events);
    ASSERT_EQ(after.organisms.size(), 2u);
    const double dx = after.organisms[0].bodies[0] - after.organisms[1].bodies[0];
    const double dy = after.organisms[0].bodies[1] - after.organisms[1].bodies[1];
    const double apart = std::sqrt(dx * dx + dy * dy);
    if (collisions) {
      EXPECT_GT(apart, 0.01) << "overlapping clones were not pushed apart";
    } else {
      EXPECT_EQ(apart, 0.0) << "clones that do not collide moved differently";
    }
  }
}

TEST(WorldState, EncodingRoundTripsEveryBit) {
  WorldSetup setup = SmallWorld();
  setup.config.founders = 2;
  Started s = Found(setup);
  WorldEvents events;
  WorldState state = Steps(setup, s.state, 60, events);
  state.items.push_back({4, -0.0, 1e-300, 3});
  state.organisms[0].energy = -0.0;
  const std::string bytes = EncodeWorldState(state);
  Result<WorldState> back = DecodeWorldState(bytes);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(*back == state);
  EXPECT_EQ(FirstDifference(state, *back), "");
  EXPECT_EQ(EncodeWorldState(*back), bytes);
}

TEST(WorldState, DamagedBytesAreNamed) {
  WorldSetup setup = SmallWorld();
  Started s = Found(setup);
  const std::string bytes = EncodeWorldState(s.state);
  EXPECT_FALSE(DecodeWorldState("").ok());
  EXPECT_FALSE(DecodeWorldState("FWS3" + bytes.substr(4)).ok());
  Result<WorldState> cut = DecodeWorldState(bytes.substr(0, bytes.size() - 3));
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.status().message().find("at byte"), std::string::npos);
  EXPECT_FALSE(DecodeWorldState(bytes + "x").ok());
}

TEST(WorldState, FirstDifferenceNamesTheValue) {
  WorldSetup setup = SmallWorld();
  Started s = Found(setup);
  WorldState other = s.state;
  other.organisms[0].bodies[7 + 13] += 1e-12;  // block 1's linear velocity x
  EXPECT_EQ(FirstDifference(s.state, other).rfind("organism 100: block 1's linear velocity x", 0),
            0u);
}

// Epochs: a world rebuilt from a stored (encoded, decoded) state continues as the one that
// produced it, because both continue from the rebuilt state.
TEST(WorldEpoch, ResumingFromADecodedStateIsTheSameRun) {
  WorldSetup setup = SmallWorld();
  setup.config.founders = 3;
  setup.config.food_max = 5;
  setup.config.food_energy = 40;
  setup.config.basal_cost = 2;
  setup.config.motor_cost = 0.001;
  setup.config.reproduce_at = 130;
  Started s = Found(setup);
  WorldEvents straight_events;
  Result<WorldState> e1 = RunEpoch(setup, s.state, straight_events);
  ASSERT_TRUE(e1.ok()) << e1.status().message();
  Result<WorldState> e2 = RunEpoch(setup, *e1, straight_events);
  ASSERT_TRUE(e2.ok());
  EXPECT_EQ(e1->step, 100u);
  EXPECT_EQ(e2->step, 200u);

  Result<WorldState> stored = DecodeWorldState(EncodeWorldState(*e1));
  ASSERT_TRUE(stored.ok());
  GiveGenomes(*stored, *e1);
  WorldEvents resumed_events;
  Result<WorldState> again = RunEpoch(setup, *stored, resumed_events);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(FirstDifference(*e2, *again), "");
  EXPECT_EQ(EncodeWorldState(*e2), EncodeWorldState(*again));
}

TEST(WorldEpoch, SameBitsOnSeveralThreads) {
  WorldSetup setup = SmallWorld();
  setup.config.founders = 4;
  setup.config.food_max = 5;
  setup.config.motor_cost = 0.01;
  setup.config.basal_cost = 1;
  Started s = Found(setup);
  WorldEvents events;
  Result<WorldState> serial = RunEpoch(setup, s.state, events);
  ASSERT_TRUE(serial.ok());
  const std::string expected = EncodeWorldState(*serial);
  std::vector<std::string> got(3);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      WorldEvents e;
      Result<WorldState> r = RunEpoch(setup, s.state, e);
      if (r.ok()) got[t] = EncodeWorldState(*r);
    });
  }
  for (std::thread& t : threads) t.join();
  for (const std::string& g : got) EXPECT_EQ(g, expected);
}

TEST(WorldEpoch, MotorWorkCostsEnergy) {
  WorldSetup setup = SmallWorld();
  setup.config.motor_cost = 1;
  Started s = Found(setup);
  WorldEvents events;
  WorldState after = Steps(setup, s.state, 100, events);
  ASSERT_EQ(after.organisms.size(), 1u);
  // The brain switches on after 25 settle steps; a walker then works its joints.
  EXPECT_LT(after.organisms[0].energy, 100.0);
}

TEST(WorldConfigFile, DefaultParsesAndCanonicalTextRoundTrips) {
  Result<WorldConfig> c = ParseWorldConfig(DefaultWorldText(), "default.toml");
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->seed_organism, "best");
  const std::string canonical = CanonicalWorldText(*c);
  Result<WorldConfig> again = ParseWorldConfig(canonical, "canonical");
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(CanonicalWorldText(*again), canonical);
}

TEST(WorldConfigFile, PhysicsKeysOverrideTheSeedsPhysics) {
  Result<WorldConfig> c = ParseWorldConfig("[physics]\nfriction = 0.5\n", "w.toml");
  ASSERT_TRUE(c.ok()) << c.status().message();
  PhysicsConfig base;
  base.friction = 2;
  base.density = 700;
  ResolveWorldPhysics(*c, base);
  EXPECT_EQ(c->physics.friction, 0.5);
  EXPECT_EQ(c->physics.density, 700);
}

TEST(WorldConfigFile, BadConfigsNameTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[world]\nsedd = 3\n", "w.toml:2: key 'world.sedd': unknown key"},
      {"[world]\nseed = \"x\"\n", "w.toml:2: key 'world.seed': expected an integer"},
      {"[food]\nrate = -1\n", "w.toml:2: key 'food.rate'"},
      {"[food]\nrate = nan\n", "w.toml:2: key 'food.rate'"},
      {"[energy]\nchild_share = 1.5\n", "key 'energy.child_share'"},
      {"[world]\nseconds = 31\nepoch = 30\n",
       "world.seconds: 31 s is not a whole number of epochs"},
      {"[world]\ncensus = 7\n", "world.census"},
      {"[population]\nfounders = 200\ncap = 100\n", "population.founders"},
      {"[population]\ngenome = \"a.genome\"\n", "population.genome"},
      {"[physics]\nfrition = 1\n", "w.toml:2: key 'physics.frition'"},
      {"[physics]\n\ndt = -1\n", "w.toml:3: key 'physics.dt'"},
      {"[weather]\nrain = 1\n", "key 'weather': unknown section"},
      {"world = 3\n", "key 'world': expected a [section] table"},
      {"[world\n", "w.toml:1"},
      {std::string("[world]\nname = \"a\0b\"\n", 20), "NUL"},
  };
  for (const auto& [text, expected] : cases) {
    Result<WorldConfig> c = ParseWorldConfig(text, "w.toml");
    ASSERT_FALSE(c.ok()) << text;
    EXPECT_NE(c.status().message().find(expected), std::string::npos)
        << text << "\n -> " << c.status().message();
  }
}

}  // namespace
}  // namespace forage
