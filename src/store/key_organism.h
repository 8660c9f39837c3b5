// Key organisms (docs/protocol.md section 7): a stage's candidates are the final best organisms of
// its runs; each is measured on a fixed, seeded validation set that no run evolved on (foods
// absorbed, first-food success rate, mean approach speed to the first food) and ranked; the
// best, or one chosen by hand, is recorded as the stage's key organism and seeds the next.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "store/lineage_store.h"

namespace forage::store {

inline constexpr uint64_t kDefaultValidationSeed = 2012;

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

// The validation protocol of a stage: its own protocol, 8 simulations (8 directions under
// directional placement), food drawn from the validation seed.
EvaluationSpec ValidationSpec(const ExperimentConfig& stage, uint64_t validation_seed);

// Ranks the stage's candidates (all its runs must be finished).
Result<KeyChoice> RankCandidates(LineageStore& store, int64_t experiment, uint64_t validation_seed,
                                 unsigned threads);

// Ranks, then records the candidates and the key organism (the best, or `by_hand`, which must
// be an organism of the stage) in one transaction. Refuses if the stage has a key already.
Result<KeyChoice> ChooseKey(LineageStore& store, int64_t experiment, uint64_t validation_seed,
                            std::optional<int64_t> by_hand, unsigned threads);

// The recorded key organism of a stage, if any.
Result<std::optional<int64_t>> RecordedKey(LineageStore& store, int64_t experiment);

}  // namespace forage::store
