// The steady-state genetic algorithm of docs/protocol.md section 6 as pure functions: a
// generation's outcome (evaluations, survivors, the births of the next generation) is a function of
// its population, the config, the run and the seed alone. The store layer persists outcomes; the
// engine never touches it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/evolve/experiment_config.h"
#include "engine/evolve/selection.h"
#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/genome/mutation_event.h"
#include "engine/rng/philox_stream.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/evaluator.h"
#include "engine/util/named_enum.h"

namespace forage {

#define FORAGE_OPERATORS(X) \
  X(kRandom, "random")      \
  X(kClone, "clone") X(kCrossover, "crossover") X(kGraft, "graft") X(kSeeded, "seeded")
FORAGE_NAMED_ENUM(Operator, uint8_t, FORAGE_OPERATORS)
inline std::string_view Name(Operator op) {
  return EnumName(op);
}

struct Member {
  uint64_t organism = 0;
  std::shared_ptr<const Genome> genome;
};

struct Birth {
  uint64_t organism = 0;
  uint32_t slot = 0;  // its slot in the generation it is born into
  Operator op = Operator::kRandom;
  uint64_t parent1 = 0;  // 0: none
  uint64_t parent2 = 0;
  StreamKey key;  // the stream its variation drew from (purpose: reproduction or random genome)
  std::vector<MutationEvent> splice_events;    // from crossover or grafting
  std::vector<MutationEvent> mutation_events;  // from the mutation pass
  std::shared_ptr<const Genome> genome;
};

// A birth that failed the validity test and was drawn again (InvalidPolicy::kRedraw): never a
// population member, kept so that how many were rejected, and why, can be asked.
struct RejectedDraw {
  uint32_t generation = 0;  // the generation it would have been born into
  uint32_t slot = 0;
  uint32_t attempt = 0;  // 0 for the slot's first draw
  Operator op = Operator::kRandom;
  uint64_t parent1 = 0;  // 0: none
  uint64_t parent2 = 0;
  std::string reason;
};

// The stream id of a slot's draw `attempt`: the slot in the low 32 bits, so that a first draw
// keeps the key it always had.
uint64_t DrawId(uint32_t slot, uint32_t attempt);

struct GenerationOutcome {
  uint32_t generation = 0;
  uint64_t food_seed = 0;
  // The distinct organisms of the generation, in population order, with their evaluation.
  std::vector<uint64_t> evaluated;
  std::vector<EvaluationResult> evaluations;
  // Empty after the last generation of a run.
  std::vector<Pick> survivors;         // slots 0.. of the next generation
  std::vector<Birth> births;           // the remaining slots of the next generation
  std::vector<RejectedDraw> rejected;  // draws for those slots that failed the validity test
  std::vector<Member> next_population;
};

// Everything that names a run's randomness.
struct RunIdentity {
  uint64_t seed = 0;
  uint32_t run = 0;  // the repeat index: runs differ only in it
};

// The food seed of a generation: all its organisms meet the same food.
uint64_t FoodSeed(const RunIdentity& id, uint32_t generation);

// Generation 0: random genomes, or clones of `seed_genome` (operator seeded, parent
// `seed_organism`). Organisms are numbered from `first_id` in slot order. Under
// InvalidPolicy::kRedraw every slot holds a valid organism: random draws that fail are drawn
// again and appended to `rejected`; an invalid seed genome is an error.
Result<std::vector<Birth>> InitialPopulation(const ExperimentConfig& config, const Description& d,
                                             const RunIdentity& id, uint64_t first_id,
                                             const Genome* seed_genome, uint64_t seed_organism,
                                             std::vector<RejectedDraw>* rejected);

// Organism ids: a run's organisms are one contiguous block, generation 0's population in slot
// order, then each later generation's births in slot order; run r's block follows run r-1's.
// So an id depends only on (experiment, repeat, generation, slot), never on which run's
// generation was evaluated or committed first (docs/scale-out.md).
uint32_t BirthsPerGeneration(const ExperimentConfig& config);
uint64_t OrganismsPerRun(const ExperimentConfig& config);
// The first id born into `generation` of the run whose block starts at `run_first`.
uint64_t FirstIdBornInto(const ExperimentConfig& config, uint64_t run_first, uint32_t generation);

// A generation's evaluations, before they run: each distinct organism once, in population
// order, on the generation's food seed.
struct GenerationJobs {
  uint32_t generation = 0;
  uint64_t food_seed = 0;
  std::vector<uint64_t> evaluated;
  std::vector<EvaluationJob> jobs;  // point into the population's genomes
};
GenerationJobs PrepareGeneration(const ExperimentConfig& config, const RunIdentity& id,
                                 uint32_t generation, const std::vector<Member>& population);
// The rest of a generation once its jobs are evaluated: unless it is the run's last,
// survivors and the next generation's births, numbered from `next_id`.
Result<GenerationOutcome> FinishGeneration(const ExperimentConfig& config, const Description& d,
                                           const RunIdentity& id,
                                           const std::vector<Member>& population,
                                           GenerationJobs jobs,
                                           std::vector<EvaluationResult> results, uint64_t next_id);

// Evaluates generation `generation` and, unless it is the run's last, selects survivors and
// breeds the next generation, numbering newborns from `next_id`, on `evaluator`.
Result<GenerationOutcome> RunGeneration(const ExperimentConfig& config, const Description& d,
                                        const RunIdentity& id, uint32_t generation,
                                        const std::vector<Member>& population, uint64_t next_id,
                                        const Evaluator& evaluator);

}  // namespace forage
