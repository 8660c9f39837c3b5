// forage verify: what can be checked of a store without trusting it, as a table of named
// checks. A check whose own query fails reports that as a problem, never as a pass. The
// checks: SQLite's integrity check; the schema is forage's own (no trigger dropped, no table
// altered); every reference resolves; genome bytes match their hashes; experiments' config
// and description texts match their hashes; every record (experiment, run, key organism,
// map, profile) matches its seal; per run, the append-only invariants and the seal chain;
// and, optionally, re-simulation of K valid evaluations per generation chosen by a seed.
#pragma once

#include <string>
#include <vector>

#include "store/lineage_store.h"

namespace forage::store {

struct VerifyCheck {
  std::string name;
  std::vector<std::string> problems;  // each names the row it was found in
};

struct VerifyReport {
  std::vector<VerifyCheck> checks;
  std::string fingerprint_note;  // set when the store was written by another build
  size_t problem_count() const;
  bool ok() const { return problem_count() == 0; }
};

Result<VerifyReport> Verify(LineageStore& store, uint32_t replay_per_generation, uint64_t seed,
                            unsigned threads);

}  // namespace forage::store
