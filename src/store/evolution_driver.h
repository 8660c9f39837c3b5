// Runs experiments into a lineage store: creates the experiment and its runs, evolves each
// run generation by generation (one transaction each), and resumes whatever was left
// unfinished. The stored result is the same for any thread count and any number of
// interruptions.
#pragma once

#include <functional>
#include <string>

#include "engine/evolve/experiment_config.h"
#include "store/lineage_store.h"

namespace forage::store {

struct Progress {
  int64_t run_id = 0;
  uint32_t repeat = 0;
  uint32_t generation = 0;
  uint32_t generations = 0;
  double best = 0;
  double mean = 0;
  double evaluations_per_second = 0;
  double seconds_left = 0;
};
using ProgressSink = std::function<void(const Progress&)>;

// Records the experiment (its canonical config and description text) and evolves every
// repeat. Returns the experiment id.
Result<int64_t> Evolve(LineageStore& store, const ExperimentConfig& config,
                       const std::string& description_text, unsigned threads,
                       const ProgressSink& progress);

// Continues every unfinished run of every experiment, and creates repeats not yet begun.
// Returns how many runs it touched.
Result<int> Resume(LineageStore& store, unsigned threads, const ProgressSink& progress);

}  // namespace forage::store
