// Whole tables for other tools (forage export): the ALife data standard's phylogeny, and the
// organisms, evaluations and fitness histories of a run, a stage or the whole store. Rows in
// a fixed order, so that the same store always exports the same bytes.
#pragma once

#include <cstdint>

#include "store/lineage_store.h"
#include "store/table.h"

namespace forage::store {

// Which organisms: all, one run's, or one stage's (experiment id); 0 means no filter.
struct ExportScope {
  int64_t run = 0;
  int64_t experiment = 0;
};

// One row per organism, oldest first: id, ancestor_list ("[none]" for a random organism,
// "[3]" for a clone, graft parent or a stage's seeded clone of a key organism, "[3, 7]" for
// a recombinant), origin_time (birth generation), run, stage (experiment id), operator, and
// the fitness and foods absorbed of its evaluation in the generation it was born into (empty
// when it was never evaluated).
Result<Table> PhylogenyRows(LineageStore& store, const ExportScope& scope);
Result<Table> OrganismRows(LineageStore& store, const ExportScope& scope);
Result<Table> EvaluationExportRows(LineageStore& store, const ExportScope& scope);
// Per run and generation: best, mean, median fitness, the most foods absorbed, organisms.
Result<Table> HistoryRows(LineageStore& store, const ExportScope& scope);

}  // namespace forage::store
