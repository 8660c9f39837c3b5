// Evaluating many genomes on a pool of threads. Results land in input order whatever the
// thread count, and each is the same bits as a serial evaluation (docs/design.md).
#pragma once

#include <vector>

#include "engine/sim/evaluation.h"

namespace forage {

struct EvaluationJob {
  const Genome* genome = nullptr;
  EvaluationSpec spec;
  const Knockout* knockout = nullptr;
};

// threads = 0 means every core. Fails before evaluating anything if parallel evaluation
// would not be deterministic (OdeSelfCheck) or a spec is invalid.
Result<std::vector<EvaluationResult>> EvaluateAll(const std::vector<EvaluationJob>& jobs,
                                                  const PhysicsConfig& physics,
                                                  const GrowthOptions& growth, unsigned threads);

}  // namespace forage
