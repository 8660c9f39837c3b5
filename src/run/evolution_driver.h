// Runs experiments into a lineage store: creates the experiment and its runs, evolves each
// run generation by generation (one transaction each), and resumes whatever was left
// unfinished. The stored result is the same for any thread count and any number of
// interruptions.
#pragma once

#include <functional>
#include <string>

#include "engine/evolve/experiment_config.h"
#include "engine/sim/evaluator.h"
#include "store/lineage_store.h"

namespace forage::run {

struct Progress {
  int64_t run_id = 0;
  uint32_t repeat = 0;
  uint32_t repeats = 0;
  size_t in_flight = 0;   // runs being evolved at once
  std::string evaluator;  // "2 threads", "3 ranks x 2 threads"
  uint32_t generation = 0;
  uint32_t generations = 0;
  double best = 0;
  double mean = 0;
  double evaluations_per_second = 0;
  double seconds_left = 0;  // the whole experiment's (this invocation's share of it)
};

// The repeats a process evolves: those r with r mod count == index (a job-array shard).
struct Shard {
  uint32_t index = 0;
  uint32_t count = 1;
  bool given = false;  // asked for by name (even 0/1), so that the store is marked a shard
};
using ProgressSink = std::function<void(const Progress&)>;

// Records the experiment (its canonical config and description text) and evolves every
// repeat. Returns the experiment id.
Result<int64_t> Evolve(store::LineageStore& store, const ExperimentConfig& config,
                       const std::string& description_text, const Evaluator& evaluator,
                       const ProgressSink& progress, const Shard& shard = {});

// A config whose population is seeded with a stage's key organism (population.seed_organism
// names the stage): that organism's id put in its place, or why it cannot be (no such stage,
// or no key organism recorded yet).
Status ResolveSeedKey(store::LineageStore& store, ExperimentConfig& config);

// A staged experiment: stage after stage, each seeded with clones of the previous stage's key
// organism (ranked on the validation set, unless one was recorded by hand). Stages already in
// the store (same name, same resolved config) are continued, not repeated, so running it
// again after an interruption finishes it. Returns each stage's experiment id.
struct StageSpec {
  ExperimentConfig config;  // its name is the stage's name
  std::string description_text;
};
Result<std::vector<int64_t>> RunStages(store::LineageStore& store,
                                       const std::vector<StageSpec>& stages,
                                       uint64_t validation_seed, const Evaluator& evaluator,
                                       const ProgressSink& progress,
                                       const std::function<void(const std::string&)>& say);

// Continues every unfinished run of every experiment, and creates repeats not yet begun (of
// a job-array shard, only its own). Returns how many runs it touched.
Result<int> Resume(store::LineageStore& store, const Evaluator& evaluator,
                   const ProgressSink& progress);

}  // namespace forage::run
