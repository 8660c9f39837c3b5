// Per-commit seals: a digest of every row a generation's transaction wrote, table by table,
// chained run by run (chain_c = H(chain_{c-1} + digest_c)), so that a lost, duplicated or
// altered generation breaks the chain at the commit where it happened. Commit 0 is a run's
// creation (generation 0's births and population); commit c >= 1 holds generation c-1's
// evaluations and selections and generation c's births and population.
#pragma once

#include <string>
#include <vector>

#include "store/sqlite.h"
#include "store/store_rows.h"

namespace forage::store {

class LineageStore;

struct Seal {
  std::string tables;  // "evaluations=<hex>;simulations=<hex>;..."
  std::string digest;
  std::string chain;
};

// A world run's steps per epoch (its commits' length), or 0 for a run of evolution.
Result<int64_t> WorldEpochSteps(Database& db, int64_t run);

// The rows commit `commit` of run `run` holds, as stored now. A world's commit c holds the
// events of steps ((c-1) P, c P] and epoch c's state (commit 0: the founders, step 0).
Result<std::vector<TableRows>> StoredCommit(Database& db, int64_t run, int64_t commit);

// Digest of one table's rows: XXH3-128 of their exact values, as 32 hex digits.
std::string DigestOf(const TableRows& rows);

// The seal of the commit's stored rows, chained to `previous_chain` ("" for commit 0).
Result<Seal> ComputeSeal(Database& db, int64_t run, int64_t commit,
                         const std::string& previous_chain);

// Computes and appends the seal of a commit (inside the commit's own transaction).
Status WriteSeal(Database& db, int64_t run, int64_t commit);

// Ok when the commit that holds organism `organism`'s birth (its run's commit of its birth
// generation, or of its birth step in a world) still holds what was sealed; otherwise why
// not. What a reader checks before it trusts one organism's rows: a genome_id repointed
// behind forage's back would otherwise be read without a word.
Status CheckBirthSealed(Database& db, int64_t organism);

// Recomputes the seal chain of a run over its `commits` commits and appends a problem,
// naming the commit, for each seal that is missing, differs or breaks the chain, and for
// seals of commits the run no longer holds.
Status CheckSealChain(Database& db, int64_t run, int64_t commits,
                      std::vector<std::string>& problems);
Status CheckSealChain(LineageStore& store, int64_t run, int64_t commits,
                      std::vector<std::string>& problems);

// The content hash of a store's evolution, as 32 hex digits: XXH3-128 over each experiment's
// config, description and engine version and each run's identity and last seal chain, in id
// order. The chains digest every row of every commit (births, genomes, evaluations,
// populations), so two stores with the same hash hold the same evolution row for row, whatever
// build, machine, thread, rank or shard count made them; the build string, executions and
// analyses computed later (maps, profiles, assays) are left out. "" when the store holds no run.
Result<std::string> EvolutionContentHash(Database& db);
Result<std::string> EvolutionContentHash(LineageStore& store);

// Rows written outside a run's commits (an experiment, a run, a key organism, a map, a
// profile) are each sealed on their own, in the transaction that writes them: a digest of
// the row and of the rows that belong to it (a map's cells), kept in record_seals.
struct RecordKind {
  std::string table;
  std::string key;  // the integer column that names one record
  struct Part {
    std::string table, column, order;  // rows of `table` whose `column` is the key
    // A part added after records of its kind were first sealed: with no rows it adds
    // nothing to the digest, so those older seals still hold.
    bool when_present = false;
  };
  std::vector<Part> parts;
};
const std::vector<RecordKind>& RecordKinds();
const RecordKind* FindRecordKind(const std::string& table);

// The digest of one record as stored now.
Result<std::string> RecordDigest(Database& db, const RecordKind& kind, int64_t key);
Status SealRecord(Database& db, const std::string& table, int64_t key);
// Seals every record that has no seal yet (stores made before record seals existed).
Status SealUnsealedRecords(Database& db);
// Whether the store has `table` (a store of an older schema lacks the later ones).
Result<bool> TableExists(Database& db, const std::string& table);

}  // namespace forage::store
