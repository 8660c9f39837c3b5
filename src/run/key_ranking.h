// Key organisms (docs/protocol.md section 7): a stage's candidates are the final best organisms of
// its runs; each is measured on a fixed, seeded validation set that no run evolved on (foods
// absorbed, first-food success rate, mean approach speed to the first food) and ranked; the
// best, or one chosen by hand, is recorded as the stage's key organism and seeds the next.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/sim/evaluator.h"
#include "store/key_store.h"
#include "store/lineage_store.h"

namespace forage::run {

inline constexpr uint64_t kDefaultValidationSeed = 2012;

// The validation protocol of a stage: its own protocol, 8 simulations (8 directions under
// directional placement), food drawn from the validation seed.
EvaluationSpec ValidationSpec(const ExperimentConfig& stage, uint64_t validation_seed);

// Ranks the stage's candidates (all its runs must be finished).
Result<store::KeyChoice> RankCandidates(store::LineageStore& store, int64_t experiment,
                                        uint64_t validation_seed, const Evaluator& evaluator);

// Ranks, then records the candidates and the key organism (the best, or `by_hand`, which must
// be an organism of the stage) in one transaction. Refuses if the stage has a key already.
Result<store::KeyChoice> ChooseKey(store::LineageStore& store, int64_t experiment,
                                   uint64_t validation_seed, std::optional<OrganismId> by_hand,
                                   const Evaluator& evaluator);

}  // namespace forage::run
