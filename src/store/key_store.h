// Persistence of key organisms (docs/protocol.md section 7): finding a stage, its runs' final
// bests, and recording a ranking and its chosen key in one sealed transaction. The ranking
// itself (which simulates) is run/key_ranking.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "store/lineage_store.h"

namespace forage::store {

struct KeyCandidate {
  int64_t organism = 0;
  int64_t run = 0;
  int64_t foods_absorbed = 0;
  double first_food_success = 0;  // share of validation simulations that reached the first food
  double approach_speed = 0;      // mean m/s toward the first food
  int rank = 0;                   // 1 = best
};

struct KeyChoice {
  int64_t experiment = 0;
  int64_t organism = 0;
  std::string chosen_by;  // "ranking" or "hand"
  uint64_t validation_seed = 0;
  std::vector<KeyCandidate> candidates;  // in rank order
};

// An experiment by id ("12") or by name (the latest of that name).
Result<int64_t> FindStage(LineageStore& store, const std::string& stage);

// The organism with the highest fitness of a run's generation (ties: the lowest id).
Result<std::optional<int64_t>> BestOfGeneration(LineageStore& store, int64_t run,
                                                int64_t generation);

// Whether `organism` was born in a run of `experiment`.
Result<bool> IsOrganismOf(LineageStore& store, OrganismId organism, int64_t experiment);

// The recorded key organism of a stage, if any.
Result<std::optional<int64_t>> RecordedKey(LineageStore& store, int64_t experiment);

// The candidates and the key, in one transaction, with the key's record seal.
Status SaveKeyChoice(LineageStore& store, const KeyChoice& choice);

}  // namespace forage::store
