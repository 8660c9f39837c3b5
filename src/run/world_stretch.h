// A stretch of a stored world, simulated again from the epoch before it and checked against
// every stored epoch it passes: what `forage watch --world` shows, and the proof that what it
// shows is what the store holds.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "engine/world/world.h"
#include "store/lineage_store.h"
#include "store/world_store.h"

namespace forage::run {

struct WorldStretch {
  // The events of steps first..last, in the order the world made them.
  std::vector<WorldBirth> births;
  std::vector<WorldDeath> deaths;
  std::vector<WorldAbsorption> absorptions;
  // Every organism born up to the stretch's end: generations from its founder (founders 0).
  std::map<uint64_t, uint64_t> depth;
  bool stopped = false;  // `stop` said to end before `last`
};

// Re-simulates steps first..last of `world` (its setup `setup`) from the stored epoch at or
// before `first`; `observer` sees the world after every step (and at `first` itself when an
// epoch starts there). Each whole epoch re-simulated must equal the stored one, or this fails
// naming the first difference. `stop`, asked after every epoch, may end it early.
Result<WorldStretch> ResimulateStretch(store::LineageStore& store, const store::WorldRecord& world,
                                       const WorldSetup& setup, uint64_t first, uint64_t last,
                                       const std::function<void(const World&)>& observer,
                                       const std::function<bool()>& stop);

}  // namespace forage::run
