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

namespace forage {

enum class Operator : uint8_t { kRandom = 0, kClone, kCrossover, kGraft, kSeeded };
std::string_view Name(Operator op);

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

struct GenerationOutcome {
  uint32_t generation = 0;
  uint64_t food_seed = 0;
  // The distinct organisms of the generation, in population order, with their evaluation.
  std::vector<uint64_t> evaluated;
  std::vector<EvaluationResult> evaluations;
  // Empty after the last generation of a run.
  std::vector<Pick> survivors;  // slots 0.. of the next generation
  std::vector<Birth> births;    // the remaining slots of the next generation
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
// `seed_organism`). Organisms are numbered from `first_id` in slot order.
std::vector<Birth> InitialPopulation(const ExperimentConfig& config, const Description& d,
                                     const RunIdentity& id, uint64_t first_id,
                                     const Genome* seed_genome, uint64_t seed_organism);

// Evaluates generation `generation` and, unless it is the run's last, selects survivors and
// breeds the next generation, numbering newborns from `next_id`, on `evaluator`.
Result<GenerationOutcome> RunGeneration(const ExperimentConfig& config, const Description& d,
                                        const RunIdentity& id, uint32_t generation,
                                        const std::vector<Member>& population, uint64_t next_id,
                                        const Evaluator& evaluator);

}  // namespace forage
