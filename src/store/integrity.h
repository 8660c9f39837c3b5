// What can be checked of a store without trusting it, as named checks: SQLite's integrity
// check; the schema is forage's own (no trigger dropped, no table altered); every reference
// resolves; genome bytes match their hashes; experiments' config and description texts match
// their hashes; every record (experiment, run, key organism, map, profile) matches its seal;
// per run, the append-only invariants and the seal chain. A check whose own query fails
// reports that as a problem, never as a pass. run/verify.h adds re-simulation.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "store/lineage_store.h"

namespace forage::store {

struct StoreCheck {
  std::string name;
  std::vector<std::string> problems;  // each names the row it was found in
};

// Runs one named check; a check that cannot run (or meets a value of the wrong type) is a
// problem of that check.
StoreCheck RunCheck(const std::string& name,
                    const std::function<Status(std::vector<std::string>&)>& check);

// The schema against the one this forage's migrations make at the store's own version, object
// by object and word for word (verify).
Status SchemaCheck(Database& db, std::vector<std::string>& problems);
// The tables and their columns, in order, against those of the store's own version; migrate
// runs it before converting, so that a damaged layout is refused rather than rewritten.
Status TableLayoutCheck(Database& db, std::vector<std::string>& problems);

// The checks of the whole store, in the order above.
std::vector<StoreCheck> CheckStore(LineageStore& store);
// The checks of one run: its invariants and its seal chain.
std::vector<StoreCheck> CheckRun(LineageStore& store, const RunInfo& run);
struct WorldRecord;  // world_store.h
// A world's epochs (contiguous, decodable, matching their hashes) and its seal chain.
std::vector<StoreCheck> CheckWorld(LineageStore& store, const WorldRecord& world);

}  // namespace forage::store
