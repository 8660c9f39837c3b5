// One stored evaluation of an organism, ready to simulate again: its genome, the experiment's
// evaluation spec with that generation's food seed, physics and growth, and what the store
// recorded of it (forage watch re-simulates it and says whether the trajectory matches).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/genome/genome.h"
#include "engine/genome/growth.h"
#include "engine/sim/evaluation_spec.h"
#include "engine/sim/physics_config.h"
#include "store/lineage_store.h"

namespace forage::run {

struct StoredEvaluation {
  Genome genome;
  EvaluationSpec spec;
  PhysicsConfig physics;
  GrowthOptions growth;
  int64_t run = 0, generation = 0;
  std::string trajectory_hash;  // the evaluation's (16 hex digits), over its simulations'
  double fitness = 0;
};

// The organism's stored evaluations (only `generation`'s when given), at least one: an organism
// that is not in the store, or has no such evaluation, is NotFound with a message saying which.
Result<std::vector<store::LineageStore::EvaluationKey>> StoredEvaluationKeys(
    store::LineageStore& store, OrganismId organism, std::optional<int64_t> generation);

// The organism's evaluation in `generation`, or its latest when none is given.
Result<StoredEvaluation> LoadStoredEvaluation(store::LineageStore& store, OrganismId organism,
                                              std::optional<int64_t> generation);

}  // namespace forage::run
