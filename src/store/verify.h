// forage verify: what can be checked of a store without trusting it. SQLite's integrity
// check; every reference resolves; the append-only invariants (contiguous generations, full
// populations, every organism born exactly once into its birth slot, genome bytes matching
// their hashes); the seal chain of every run; and, optionally, re-simulation of K organisms
// per generation chosen by a seed.
#pragma once

#include <string>
#include <vector>

#include "store/lineage_store.h"

namespace forage::store {

struct VerifyReport {
  std::vector<std::string> checked;   // what was verified
  std::vector<std::string> problems;  // each with the row it was found in
  bool ok() const { return problems.empty(); }
};

Result<VerifyReport> Verify(LineageStore& store, uint32_t replay_per_generation, uint64_t seed,
                            unsigned threads);

}  // namespace forage::store
