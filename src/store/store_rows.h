// The rows a generation's outcome becomes, table by table, in the tables' column order. The
// writer inserts exactly these; replay rebuilds them and compares them with the stored rows.
#pragma once

#include "engine/evolve/evolution.h"
#include "store/sqlite.h"
#include "store/table.h"

namespace forage::store {

struct TableRows {
  std::string table;
  std::vector<std::string> columns;
  size_t key = 1;  // the leading columns that form the table's primary key
  std::vector<Row> rows;

  // Rows in key order, as StoredRows returns them.
  void SortByKey();
};

// No rows of the catalogue's table `name`, in its columns (those the store assigns left out).
TableRows ShapeOf(std::string_view name);

// How many bytes of each 64-bit checkpoint a simulations row holds: a store keeps the first 2
// (schema 14 on; rows stored earlier keep 8), and replay rebuilds all 8, to compare them with
// rows of either width.
enum class CheckpointWidth { kStored = 2, kFull = 8 };

// Evaluations and their simulations of the generation the outcome evaluated.
TableRows EvaluationRows(int64_t run, const GenerationOutcome& outcome);
TableRows SimulationRows(int64_t run, const GenerationOutcome& outcome,
                         CheckpointWidth width = CheckpointWidth::kStored);
// A simulation's checkpoints as the simulations view shows them: a JSON array of the first
// `width` bytes of each, as lowercase hex.
std::string CheckpointsText(const std::vector<uint64_t>& checkpoints, CheckpointWidth width);
// Whether `replayed`, a checkpoints text of full width, holds the checkpoints `stored` holds,
// at whatever width each of those was stored.
bool CheckpointsAgree(const std::string& replayed, const std::string& stored);
TableRows SelectionRows(int64_t run, const GenerationOutcome& outcome);
// Draws that failed the validity test and were drawn again (docs/schema.md: rejected_draws).
TableRows RejectedDrawRows(int64_t run, const std::vector<RejectedDraw>& rejected);
// Organisms born into `generation`, and their variation events.
TableRows OrganismRows(int64_t run, uint32_t generation, const std::vector<Birth>& births);
TableRows MutationRows(const std::vector<Birth>& births);
TableRows PopulationRows(int64_t run, uint32_t generation, const std::vector<Member>& population);
TableRows GenerationRows(int64_t run, uint32_t generation, uint64_t food_seed,
                         const EvaluationSpec& spec);

Status InsertRows(Database& db, const TableRows& rows);
// The current row of a statement as values (a blob as x'<hex>', so that digests see it).
Row RowValues(const Statement& s);

// The stored rows of `table` that `where` selects (with integer parameters), in key order,
// in the same column order as the builders above.
Result<TableRows> StoredRows(Database& db, const std::string& table,
                             const std::vector<std::string>& columns, const std::string& where,
                             const std::vector<int64_t>& params);
class LineageStore;
// The same rows, with the columns and key of `shape` (what replay compares with).
Result<TableRows> StoredRows(LineageStore& store, const TableRows& shape, const std::string& where,
                             const std::vector<int64_t>& params);

}  // namespace forage::store
