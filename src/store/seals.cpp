#include "store/seals.h"

#include <cstdio>

#include "engine/util/hex.h"

namespace forage::store {
namespace {}  // namespace

std::string DigestOf(const TableRows& rows) {
  std::string text = rows.table + "\n";
  for (const Row& row : rows.rows) {
    for (const Value& v : row) {
      text += Show(v);
      text += '\x1f';
    }
    text += '\n';
  }
  return Xxh128Hex(text);
}

Result<std::vector<TableRows>> StoredCommit(Database& db, int64_t run, int64_t commit) {
  const GenerationOutcome none;
  std::vector<TableRows> tables;
  auto add = [&](const TableRows& shape, const std::string& where,
                 std::vector<int64_t> params) -> Status {
    Result<TableRows> rows = StoredRows(db, shape.table, shape.columns, where, params);
    if (!rows.ok()) return rows.status();
    tables.push_back(std::move(rows).value());
    return Status::Ok();
  };
  const std::string born =
      "organism_id IN (SELECT id FROM organisms WHERE run_id = ? AND birth_generation = ?)";
  if (commit >= 1) {
    const int64_t g = commit - 1;
    for (const TableRows& shape :
         {EvaluationRows(0, none), SimulationRows(0, none), SelectionRows(0, none)}) {
      if (Status s = add(shape, "run_id = ? AND generation = ?", {run, g}); !s.ok()) return s;
    }
    TableRows ends{"run_ends", {"run_id", "generations"}, 1, {}};
    if (Status s = add(ends, "run_id = ? AND generations = ?", {run, commit}); !s.ok()) return s;
  }
  if (Status s = add(OrganismRows(0, 0, {}), "run_id = ? AND birth_generation = ?", {run, commit});
      !s.ok())
    return s;
  if (Status s = add(MutationRows({}), born, {run, commit}); !s.ok()) return s;
  if (Status s = add(PopulationRows(0, 0, {}), "run_id = ? AND generation = ?", {run, commit});
      !s.ok())
    return s;
  TableRows generations{
      "generations", {"run_id", "generation", "food_seed", "food_offsets"}, 2, {}};
  if (Status s = add(generations, "run_id = ? AND generation = ?", {run, commit}); !s.ok())
    return s;
  return tables;
}

Result<Seal> ComputeSeal(Database& db, int64_t run, int64_t commit,
                         const std::string& previous_chain) {
  Result<std::vector<TableRows>> tables = StoredCommit(db, run, commit);
  if (!tables.ok()) return tables.status();
  Seal seal;
  for (const TableRows& t : *tables) seal.tables += t.table + "=" + DigestOf(t) + ";";
  seal.digest = Xxh128Hex(seal.tables);
  seal.chain = Xxh128Hex(previous_chain + seal.digest);
  return seal;
}

Status WriteSeal(Database& db, int64_t run, int64_t commit) {
  std::string previous;
  if (commit > 0) {
    Result<Statement> p =
        db.Prepare("SELECT chain FROM seals WHERE run_id = ? AND commit_index = ?");
    if (!p.ok()) return p.status();
    p->Bind(1, run).Bind(2, commit - 1);
    Result<bool> row = p->Step();
    if (!row.ok()) return row.status();
    if (*row) previous = p->Text(0);
  }
  Result<Seal> seal = ComputeSeal(db, run, commit, previous);
  if (!seal.ok()) return seal.status();
  Result<Statement> s = db.Prepare(
      "INSERT INTO seals (run_id, commit_index, tables, digest, chain) VALUES (?, ?, ?, ?, ?)");
  if (!s.ok()) return s.status();
  s->Bind(1, run).Bind(2, commit).Bind(3, seal->tables).Bind(4, seal->digest).Bind(5, seal->chain);
  return s->Run();
}

}  // namespace forage::store
