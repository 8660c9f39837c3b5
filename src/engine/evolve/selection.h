// Survivor selection (docs/protocol.md section 6): elite, roulette and tournament, used in the
// configured order, each filling its number of slots. An organism picked by one method cannot
// be picked by a later one; roulette and tournament may pick the same organism again.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/evolve/experiment_config.h"
#include "engine/rng/philox_stream.h"

namespace forage {

struct Candidate {
  uint64_t organism = 0;
  double fitness = 0;
};

struct Pick {
  uint64_t organism = 0;
  SelectionMethod method = SelectionMethod::kElite;
};

// `candidates` are the distinct organisms of a generation in population order. Returns the
// survivors in slot order. Ties in fitness go to the earlier candidate.
std::vector<Pick> SelectSurvivors(const std::vector<Candidate>& candidates,
                                  const std::vector<SelectionStep>& steps, uint32_t tournament_size,
                                  RandomStream& stream);

}  // namespace forage
