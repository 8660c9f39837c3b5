// What the world tests share: a small world whose every number a test can work out by hand,
// and a way to step it.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "engine/genome/description.h"
#include "engine/world/world.h"

namespace forage::test {

// One founder of a genome file (the tests give genomes directly), no food, nothing that costs
// energy except what a test sets; 4 s in epochs of 2 s and censuses of 1 s.
inline WorldSetup SmallWorld(uint64_t seed) {
  WorldSetup s;
  s.description = DefaultDescription();
  s.growth = GrowthOptions::FromDescription(s.description);
  WorldConfig& c = s.config;
  c.seed = seed;
  c.seconds = 4;
  c.epoch = 2;
  c.census = 1;
  c.size = 20;
  c.founders = 1;
  c.cap = 10;
  c.food_max = 0;
  c.food_rate = 1;
  c.basal_cost = 0;
  c.motor_cost = 0;
  c.initial_energy = 100;
  c.reproduce_at = 1e9;
  c.max_age = 1000;
  c.settle = 0.5;
  c.seed_organism = "";
  c.genome = "x.genome";
  return s;
}

// A world built from `state`, stepped `steps` times: the state it reaches.
inline WorldState StepWorld(const WorldSetup& setup, const WorldState& state, uint64_t steps,
                            WorldEvents& events) {
  Result<std::unique_ptr<World>> world = World::Build(setup, state);
  EXPECT_TRUE(world.ok()) << world.status().message();
  if (!world.ok()) return {};
  for (uint64_t i = 0; i < steps; ++i) {
    Status s = (*world)->Step(events);
    EXPECT_TRUE(s.ok()) << s.message();
  }
  return (*world)->Capture();
}

}  // namespace forage::test
