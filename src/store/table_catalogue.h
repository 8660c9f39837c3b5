// The catalogue of stored tables: one entry per table of the lineage store, with its columns and
// types, key, scope, and how each part of forage treats it (sealed, append-only, merged,
// exported, verified). Seals, merge, the append-only and schema tests, `forage tables` and
// `forage export table` all read this list instead of keeping their own. The migrations stay
// frozen SQL; a test checks that a migrated store has exactly these tables and columns.
//
// Adding a stored table: its entry here, its migration, and its writer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/util/named_enum.h"

namespace forage::store {

// Whose rows a table holds: the store as a whole (executions, seals of records, genomes,
// scratch), one experiment (a stage), one run of evolution, one open world, or one measurement
// of an organism made after evolution (map, profile, ...).
#define FORAGE_TABLE_SCOPES(X) \
  X(kStore, "store")           \
  X(kExperiment, "experiment") X(kRun, "run") X(kWorld, "world") X(kAnalysis, "analysis")
FORAGE_NAMED_ENUM(Scope, uint8_t, FORAGE_TABLE_SCOPES)

// How a table's rows are sealed (docs/schema.md: seals and record seals): not at all (checked
// otherwise, or scratch), in the seal of the run's commit that wrote them, as a record sealed
// on its own in record_seals, with the record they belong to, or it holds seals.
#define FORAGE_SEALINGS(X)                                                    \
  X(kNone, "no")                                                              \
  X(kCommit, "commit") X(kRecord, "record") X(kRecordPart, "with its record") \
      X(kSeal, "holds seals")
FORAGE_NAMED_ENUM(Sealing, uint8_t, FORAGE_SEALINGS)

// Which of a run's rows a commit c holds (kCommit tables).
enum class CommitRows {
  kNone,
  kEvaluatedGeneration,  // generation c - 1's (commit c >= 1)
  kRunEnd,               // the run's end when it ended with c generations (c >= 1)
  kBirths,               // organisms born into generation c
  kBornMutations,        // the variation events of those organisms
  kGeneration,           // generation c's
  kWorldSteps,           // a world's events of steps ((c - 1) P, c P] (commit 0: step 0)
  kWorldEpoch,           // a world's epoch c
};

// How `forage merge` brings a table's rows from shards into one store: not at all (computed
// again in the merged store, or scratch), once with the sharded experiment, with each run,
// with the record it belongs to (a record's seal), with each run's organisms packed again
// against the output (genomes), or with new ids after the output's own rows (executions).
#define FORAGE_MERGES(X)                                                           \
  X(kNo, "no")                                                                     \
  X(kWithExperiment, "with the experiment") X(kWithRun, "with each run")           \
      X(kWithRecord, "with its record") X(kGenomes, "with each run, packed again") \
          X(kRenumbered, "renumbered")
FORAGE_NAMED_ENUM(Merge, uint8_t, FORAGE_MERGES)

// How a column counts in a seal's digest.
enum class ColumnSeal {
  kAlways,
  kNever,         // not digested: a row id the store assigns
  kWhenNotEmpty,  // added after seals existed: counts only when it holds something
};

struct CatalogueColumn {
  std::string_view name = {};
  std::string_view type = {};  // as SQLite reports it when read; "" for a view's computed text
  ColumnSeal seal = ColumnSeal::kAlways;
};

struct StoredTable {
  std::string_view name = {};  // what users and forage read
  std::string_view about = {};
  // The compact layout keeps some tables' rows denser in a table of their own, read through a
  // view of the table's name; rows_table is that table, with its own columns.
  std::string_view rows_table = {};
  std::string_view rows_columns = {};  // "name TYPE, ..." as pragma_table_info gives them
  // A table of the compact layout that holds part of another table's rows (read through that
  // table's view): that table's name, which its messages use.
  std::string_view part_of = {};
  std::vector<CatalogueColumn> columns = {};
  size_t key = 1;  // the leading columns that name a row
  Scope scope = Scope::kStore;
  Sealing sealing = Sealing::kNone;
  int commit_order = 0;  // kCommit: where its digest stands in a commit's seal
  CommitRows commit_rows = CommitRows::kNone;
  // Its digest counts only where it has rows (a table added after seals existed).
  bool sealed_when_present = false;
  std::string_view record_key = {};     // kRecord: the integer column that names one record
  std::string_view record_of = {};      // kRecordPart: the record table it belongs to
  std::string_view record_column = {};  // kRecordPart: its column holding the record's key
  std::string_view record_order = {};   // kRecordPart: the order its rows are digested in
  bool append_only = true;
  Merge merge = Merge::kNo;
  std::string_view merge_rows = {};   // kWithRun, kWithExperiment: which rows, one parameter
  bool exported = false;              // `forage export table NAME` writes it
  std::string_view verified_by = {};  // the `forage verify` check that covers its rows

  // The SQLite table that holds the rows: rows_table, or the table itself.
  std::string_view stored_in() const { return rows_table.empty() ? name : rows_table; }
  // The name a refused change names: the table as users read it.
  std::string_view read_as() const { return part_of.empty() ? name : part_of; }
  // The columns a seal digests, in order.
  std::vector<std::string> SealedColumns() const;
  // Every column, in order.
  std::vector<std::string> ColumnNames() const;
};

// Every stored table, parents before the tables that refer to them.
const std::vector<StoredTable>& Catalogue();
// The entry of `name` (as read; a rows_table's name finds its entry too), or nullptr.
const StoredTable* FindStoredTable(std::string_view name);
// The entry of `name`, which must exist (a name written in forage's own code).
const StoredTable& StoredTableOf(std::string_view name);

// The tables a commit's seal digests, in their order in the seal.
std::vector<const StoredTable*> CommitTables();

inline std::string_view Name(Scope scope) {
  return EnumName(scope);
}
inline std::string_view Name(Sealing sealing) {
  return EnumName(sealing);
}
inline std::string_view Name(Merge merge) {
  return EnumName(merge);
}

}  // namespace forage::store
