// The questions users ask of a store, answered as tables: an organism's birth and
// evaluations, its line of descent, a run's fitness history, and read-only SQL.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "store/lineage_store.h"
#include "store/table.h"

namespace forage::store {

// Runs one prepared statement with integer parameters and collects its rows.
Result<Table> Collect(Database& db, const std::string& sql, const std::vector<int64_t>& params);

// Oldest first: id, stage, run, generation, operator, mutations, best fitness, foods absorbed.
Result<Table> LineageOf(LineageStore& store, OrganismId organism);
// Per generation: best, mean, median fitness, most foods absorbed, organisms evaluated.
// Whether run `run` has an end in the store at `path` now, read through a fresh connection
// (a reader's own snapshot may predate it); false when that cannot be read.
bool RunEndedSinceSnapshot(const std::string& path, int64_t run);
// Refuses a run that is an open world with a pointer to `instead` (a forage command line).
Status RefuseWorldRun(LineageStore& store, int64_t run, const std::string& instead);
Result<Table> HistoryOf(LineageStore& store, int64_t run);
// The organism's birth row, or NotFound.
Result<Table> BirthOf(LineageStore& store, OrganismId organism);
Result<Table> MutationsOf(LineageStore& store, OrganismId organism);
Result<Table> EvaluationsOf(LineageStore& store, OrganismId organism);
// The best valid evaluation of an experiment's last evaluated generation: organism_id, run_id,
// generation, fitness, foods_absorbed (no row when nothing was evaluated). Ties go to the
// lowest organism id.
Result<Table> BestOfExperiment(LineageStore& store, int64_t experiment);
// "The best organism" of a store, as every command means it (forage map best, watch best, a
// world's seed = "best", evolve's summary): the best of the last generation of the newest
// experiment that evaluated anything. The last generation, not the highest fitness ever: a
// fitness is one draw of food, and the all-time maximum is the luckiest draw, not the champion.
// Nothing when the store holds no valid evaluation.
Result<std::optional<int64_t>> BestOrganism(LineageStore& store);
// "stage 'stage1' (experiment 1)": what a title calls an experiment ("experiment 1" when its
// config is not a stage's, as a world's).
std::string StageLabel(LineageStore& store, int64_t experiment);
// An experiment's run ids, in order.
Result<std::vector<int64_t>> RunIdsOf(LineageStore& store, int64_t experiment);

// One read-only statement on a store opened read-only: refuses writes, ATTACH, PRAGMAs that
// set anything, extension loading and more than one statement, and interrupts a query running
// longer than `seconds`.
// How a blob column is returned: its size ("<12 bytes>"), or its bytes as hex digits.
enum class BlobForm { kSize, kHex };
// At most `max_rows` rows are read (the rest are never computed).
Result<Table> ReadOnlySql(const std::string& path, const std::string& sql, double seconds,
                          BlobForm blobs = BlobForm::kSize, size_t max_rows = SIZE_MAX);

}  // namespace forage::store
