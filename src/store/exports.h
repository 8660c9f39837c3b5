// Whole tables for other tools (forage export): the ALife data standard's phylogeny, and the
// organisms, evaluations and fitness histories of a run, a stage or the whole store. Rows in
// a fixed order, so that the same store always exports the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "store/lineage_store.h"
#include "store/table.h"

namespace forage::store {

// Which organisms: all, one run's, or one stage's (experiment id); 0 means no filter.
struct ExportScope {
  int64_t run = 0;
  int64_t experiment = 0;
};

// The ALife data standard's phylogeny (the revision that writes a root's ancestor_list as "[]",
// "[none]" being deprecated): one row per organism, oldest first: id, ancestor_list ("[]" for
// a random organism, "[3]" for a clone, graft parent or a stage's seeded clone of a key
// organism, "[3, 7]" for a recombinant), origin_time (birth generation), destruction_time (the
// first generation it is no longer in the population; empty while it is in the run's last
// stored generation), run, stage (experiment id), operator, the fitness and foods absorbed of
// its evaluation in its birth generation (empty when never evaluated), and in_slice: 1 for
// the organisms the scope chose, 0 for the ancestors outside it that they name, carried so
// that a slice is a whole tree.
Result<Table> PhylogenyRows(LineageStore& store, const ExportScope& scope);
// The same organisms as Newick, one tree per root and line: each organism under its first
// parent, labelled by id, branch lengths in generations.
Result<std::string> PhylogenyNewick(LineageStore& store, const ExportScope& scope);
Result<Table> OrganismRows(LineageStore& store, const ExportScope& scope);
Result<Table> EvaluationExportRows(LineageStore& store, const ExportScope& scope);
// Every row of a table the catalogue calls exported, in key order (docs/schema.md lists them):
// every column as it is read, blobs as hex. A run or stage scope applies to a table with a
// run_id or experiment_id column, and is refused for any other.
Result<Table> StoredTableRows(LineageStore& store, std::string_view table,
                              const ExportScope& scope);
// Per run and generation: best, mean, median fitness, the most foods absorbed, organisms.
Result<Table> HistoryRows(LineageStore& store, const ExportScope& scope);

}  // namespace forage::store
