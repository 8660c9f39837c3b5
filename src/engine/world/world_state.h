// An open world's whole state between two steps, as plain data: what an epoch stores and
// what the world is rebuilt from (docs/world.md, "Epochs"). Every body's position, rotation
// and velocities, every brain's state, every energy and age, the food on the ground and the
// counters of every stream, so that a world rebuilt from it continues as the stored one did.
// Genomes are not part of it: the lineage store holds them by organism id.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/genome/genome.h"
#include "engine/sim/creature.h"
#include "engine/util/status.h"

namespace forage {

struct WorldOrganism {
  uint64_t id = 0;
  uint64_t parent = 0;     // 0: a founder
  Placement birth;         // where its body was built: rebuilding it there rebuilds its joints
  uint64_t born_step = 0;  // the world step it was born after
  uint64_t age_steps = 0;  // steps lived
  double energy = 0;
  uint8_t lineage = 0;                   // its founding group: 0 the population's, 1 the rival's
  uint32_t shuffle = 0;                  // its island's shuffle state (world.islands), else 0
  std::vector<double> bodies;            // Creature::AppendState's layout
  std::vector<double> brain;             // ControllerModel::SaveState's layout
  std::shared_ptr<const Genome> genome;  // not encoded: the store's, by id

  bool operator==(const WorldOrganism& o) const;
};

struct WorldItem {
  uint64_t id = 0;  // the food stream's number for it
  double x = 0, y = 0;
  uint64_t appeared_step = 0;
  uint64_t patch = 0;  // the patch it belongs to (patchy food), else 0
  bool operator==(const WorldItem&) const = default;
};

// What happened since the last census, for the next one.
struct CensusCounters {
  uint64_t births = 0, deaths = 0, absorptions = 0;
  bool operator==(const CensusCounters&) const = default;
};

struct WorldState {
  uint64_t step = 0;           // steps simulated
  uint32_t shuffle_state = 0;  // ODE's constraint-shuffle generator
  uint64_t items_drawn = 0;    // food items drawn (the food stream's next number)
  uint64_t births_drawn = 0;   // births so far (the birth stream's next number)
  uint64_t next_organism = 0;  // the id the next birth gets
  uint64_t patches_drawn = 0;  // food patches so far (the patch stream's next number)
  CensusCounters since_census;
  std::vector<WorldOrganism> organisms;  // by id
  std::vector<WorldItem> items;          // by id

  bool operator==(const WorldState&) const;
};

// The state as bytes (little-endian, versioned), every double bit for bit, and back. A state
// with neither patches nor a rival's organisms is written as version 1 (FWS1), as worlds
// stored before them were, so their bytes and hashes stay the same; others as version 2.
// Decoding names the first thing that does not fit; genomes are left empty.
std::string EncodeWorldState(const WorldState& state);
Result<WorldState> DecodeWorldState(std::string_view bytes);

// The first difference between two states, as a sentence ("organism 812: body value 27
// (block 2's linear velocity x) 0.31 vs 0.29"), or "" when they are the same bit for bit.
std::string FirstDifference(const WorldState& expected, const WorldState& actual);

}  // namespace forage
