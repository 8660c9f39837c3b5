// An open world (docs/world.md): one ODE world on a walled square of ground, many organisms
// in it at once, food that appears from a keyed stream, and an energy budget by which
// organisms feed, give birth to mutated clones and die. A world advances epoch by epoch:
// RunEpoch builds it from a WorldState, steps it, and captures the state it ends in, so an
// epoch is a pure function of its start state and a run resumed from a stored epoch is the
// same run, bit for bit, as one that never stopped.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/brain/controller.h"
#include "engine/genome/description.h"
#include "engine/genome/growth.h"
#include "engine/genome/mutation_event.h"
#include "engine/rng/philox_stream.h"
#include "engine/world/world_config.h"
#include "engine/world/world_state.h"

namespace forage {

// What a world needs besides its state: its config (physics resolved) and the description
// the genomes mutate under.
struct WorldSetup {
  WorldConfig config;
  Description description;
  GrowthOptions growth;
  // Threads that step the islands (world.islands): any number gives the same world.
  unsigned threads = 1;
};

// Events, in the order they happened (by step, then organism id).
struct WorldBirth {
  uint64_t organism = 0, parent = 0;  // parent 0: a founder
  uint64_t seeded_from = 0;           // a founder's: the stored organism it clones, or 0
  uint8_t lineage = 0;                // its founding group (WorldOrganism::lineage)
  uint64_t step = 0;
  Placement place;
  double energy = 0;
  StreamKey key;  // the stream its mutations drew from (founders: the placement stream)
  std::vector<MutationEvent> mutations;
  std::shared_ptr<const Genome> genome;
};
struct WorldDeath {
  uint64_t organism = 0, step = 0;
  std::string cause;  // starved, old age, stillborn: <why>, diverged, implausible: <why>
  double energy = 0;
  uint64_t age_steps = 0;
};
struct WorldAbsorption {
  uint64_t item = 0, organism = 0, step = 0;
  double energy_after = 0;
};
struct WorldCensus {
  uint64_t step = 0;
  uint64_t population = 0;
  double energy = 0;  // the population's total
  CensusCounters counts;
  uint64_t items = 0;  // on the ground
};
struct WorldEvents {
  std::vector<WorldBirth> births;
  std::vector<WorldDeath> deaths;
  std::vector<WorldItem> appearances;
  std::vector<WorldAbsorption> absorptions;
  std::vector<WorldCensus> censuses;
};

// Ok when the config's sensor set (world.sensors) is registered; else a message naming it.
Status SensorSetKnown(const WorldConfig& config);

// Whether a genome can live in the world: "" or why not (one block, no path from a sensor
// to an effector, blocks that interpenetrate at birth).
std::string WhyUnfit(const Genome& genome, const WorldSetup& setup);

// Whom a founding group clones: the genome, and the stored organism it came from (0: none).
struct WorldSeed {
  std::shared_ptr<const Genome> genome;
  uint64_t organism = 0;
};

// The world at step 0: `config.founders` clones of `seed` and `config.rival_founders` of
// `rival` (lineage 1), numbered from `first_id`, placed at random (the founder stream) facing
// random ways, with their initial energy. Fails when a founding genome cannot live.
Result<WorldState> FoundWorld(const WorldSetup& setup, const WorldSeed& seed,
                              const WorldSeed& rival, uint64_t first_id, WorldEvents& events);

class WorldRuntime;  // world.cpp

// A world built from a state. Not copyable; one thread at a time; `setup` must outlive it.
class World {
 public:
  static Result<std::unique_ptr<World>> Build(const WorldSetup& setup, const WorldState& state);
  ~World();

  // One physics step with everything that follows it: energy, absorption, deaths, births,
  // food, the census. On the thread that built the world (ODE's data is per thread).
  Status Step(WorldEvents& events);
  WorldState Capture() const;
  uint64_t step() const;
  size_t population() const;

  // For viewers: every organism's id and its blocks' poses and sizes, and the food.
  struct BlockView {
    std::array<double, 7> pose;
    std::array<double, 3> size;
  };
  struct OrganismView {
    uint64_t id = 0;
    double energy = 0;
    std::vector<BlockView> blocks;
  };
  std::vector<OrganismView> View() const;
  std::vector<WorldItem> Items() const;

 private:
  explicit World(std::unique_ptr<WorldRuntime> runtime);
  std::unique_ptr<WorldRuntime> runtime_;
};

// Builds the world from `start`, steps it to the next epoch boundary (or `stop_at`, when
// earlier: a viewer's stretch) and captures the state there. `observer` sees the world
// after every step.
Result<WorldState> RunEpoch(const WorldSetup& setup, const WorldState& start, WorldEvents& events,
                            const std::function<void(const World&)>* observer = nullptr,
                            uint64_t stop_at = UINT64_MAX);

}  // namespace forage
