#include "store/seals.h"

#include "store/store_access.h"
#include "store/table_catalogue.h"

#include <cstdio>
#include <map>
#include <optional>

#include "engine/util/hex.h"

namespace forage::store {
namespace {

// Every row `sql` returns (for `key`, when given), as values.
Result<std::vector<Row>> RowsOf(Database& db, const std::string& sql,
                                std::optional<int64_t> key = std::nullopt) {
  Result<Statement> s = db.Prepare(sql);
  if (!s.ok()) return s.status();
  if (key) s->Bind(1, *key);
  std::vector<Row> rows;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    rows.push_back(RowValues(*s));
  }
  return rows;
}

}  // namespace

Status CheckSealChain(Database& db, int64_t run, int64_t commits,
                      std::vector<std::string>& problems) {
  Result<Statement> q = db.Prepare(
      "SELECT commit_index, tables, chain, digest FROM seals WHERE run_id = ? ORDER BY "
      "commit_index");
  if (!q.ok()) return q.status();
  q->Bind(1, run);
  struct Stored {
    std::string tables, chain, digest;
  };
  std::map<int64_t, Stored> stored;
  for (;;) {
    Result<bool> row = q->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    stored[q->Int(0)] = {q->Text(1), q->Text(2), q->Text(3)};
  }
  const std::string name = "run " + std::to_string(run);
  Result<int64_t> world = WorldEpochSteps(db, run);
  if (!world.ok()) return world.status();
  std::string chain;
  for (int64_t c = 0; c < commits; ++c) {
    Result<Seal> seal = ComputeSeal(db, run, c, chain);
    if (!seal.ok()) return seal.status();
    const std::string commit = name + ", commit " + std::to_string(c) + " (" +
                               (*world > 0 ? "epoch " + std::to_string(c)
                                : c == 0   ? std::string("creation of generation 0")
                                           : "evaluation of generation " + std::to_string(c - 1) +
                                               ", births of generation " + std::to_string(c)) +
                               ")";
    auto found = stored.find(c);
    if (found == stored.end()) {
      problems.push_back(commit + ": no seal (a commit was lost or never sealed)");
      chain = seal->chain;
      continue;
    }
    const std::string& stored_tables = found->second.tables;
    if (stored_tables != seal->tables) {
      std::string which;
      size_t a = 0, b = 0;
      while (a < stored_tables.size() && b < seal->tables.size()) {
        const size_t ea = stored_tables.find(';', a), eb = seal->tables.find(';', b);
        const std::string sa = stored_tables.substr(a, ea - a), sb = seal->tables.substr(b, eb - b);
        if (sa != sb) which += (which.empty() ? "" : ", ") + sb.substr(0, sb.find('='));
        if (ea == std::string::npos || eb == std::string::npos) break;
        a = ea + 1;
        b = eb + 1;
      }
      problems.push_back(commit + ": the stored rows of " + (which.empty() ? "a table" : which) +
                         " differ from what was sealed");
    } else if (found->second.digest != seal->digest) {
      // Every stored column of a seal is checked: the digest is what the chain was made from.
      problems.push_back(commit + ": the seal's digest was altered (the rows still give " +
                         seal->digest + ")");
    } else if (found->second.chain != seal->chain) {
      problems.push_back(commit +
                         ": the seal chain breaks here (an earlier commit was altered or lost)");
    }
    chain = found->second.chain;
  }
  for (const auto& [c, seal] : stored) {
    if (c >= commits) {
      problems.push_back(name + ", commit " + std::to_string(c) +
                         ": sealed, but the run holds only " + std::to_string(commits) +
                         " commit(s) (a generation or the run's end was deleted)");
    }
  }
  return Status::Ok();
}

const std::vector<RecordKind>& RecordKinds() {
  static const std::vector<RecordKind> kinds = [] {
    std::vector<RecordKind> out;
    for (const StoredTable& t : Catalogue()) {
      if (t.sealing != Sealing::kRecord) continue;
      RecordKind kind{std::string(t.name), std::string(t.record_key), {}};
      for (const StoredTable& part : Catalogue()) {
        if (part.sealing == Sealing::kRecordPart && part.record_of == t.name) {
          kind.parts.push_back({std::string(part.name), std::string(part.record_column),
                                std::string(part.record_order), part.sealed_when_present});
        }
      }
      out.push_back(std::move(kind));
    }
    return out;
  }();
  return kinds;
}

const RecordKind* FindRecordKind(const std::string& table) {
  for (const RecordKind& k : RecordKinds()) {
    if (k.table == table) return &k;
  }
  return nullptr;
}

Result<std::string> RecordDigest(Database& db, const RecordKind& kind, int64_t key) {
  std::string digests;
  TableRows main{kind.table, {}, 1, {}};
  Result<std::vector<Row>> rows =
      RowsOf(db, "SELECT * FROM " + kind.table + " WHERE " + kind.key + " = ?", key);
  if (!rows.ok()) return rows.status();
  main.rows = std::move(rows).value();
  digests += DigestOf(main);
  for (const RecordKind::Part& part : kind.parts) {
    TableRows t{part.table, {}, 1, {}};
    Result<std::vector<Row>> r = RowsOf(
        db, "SELECT * FROM " + part.table + " WHERE " + part.column + " = ? ORDER BY " + part.order,
        key);
    if (!r.ok()) return r.status();
    t.rows = std::move(r).value();
    if (part.when_present && t.rows.empty()) continue;
    digests += DigestOf(t);
  }
  return Xxh128Hex(digests);
}

Status SealRecord(Database& db, const std::string& table, int64_t key) {
  const RecordKind* kind = FindRecordKind(table);
  if (kind == nullptr) return Status::Internal("no record kind '" + table + "'");
  Result<std::string> digest = RecordDigest(db, *kind, key);
  if (!digest.ok()) return digest.status();
  Result<Statement> s =
      db.Prepare("INSERT INTO record_seals (table_name, row_key, digest) VALUES (?, ?, ?)");
  if (!s.ok()) return s.status();
  s->Bind(1, table).Bind(2, key).Bind(3, *digest);
  return s->Run();
}

Result<bool> TableExists(Database& db, const std::string& table) {
  Result<Statement> s =
      db.Prepare("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, table);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  return *row && s->Int(0) > 0;
}

Status SealUnsealedRecords(Database& db) {
  for (const RecordKind& kind : RecordKinds()) {
    Result<bool> exists = TableExists(db, kind.table);
    if (!exists.ok()) return exists.status();
    if (!*exists) continue;
    Result<Statement> s =
        db.Prepare("SELECT " + kind.key + " FROM " + kind.table + " WHERE " + kind.key +
                   " NOT IN (SELECT row_key FROM record_seals WHERE table_name "
                   "= ?) ORDER BY 1");
    if (!s.ok()) return s.status();
    s->Bind(1, kind.table);
    std::vector<int64_t> keys;
    for (;;) {
      Result<bool> row = s->Step();
      if (!row.ok()) return row.status();
      if (!*row) break;
      keys.push_back(s->Int(0));
    }
    for (int64_t key : keys) {
      if (Status st = SealRecord(db, kind.table, key); !st.ok()) return st;
    }
  }
  return Status::Ok();
}

std::string DigestOf(const TableRows& rows) {
  // Columns added after seals existed count only when they hold something, so that every seal
  // made before them still verifies (the catalogue marks them).
  std::vector<bool> when_set(rows.columns.size(), false);
  if (const StoredTable* table = FindStoredTable(rows.table)) {
    for (const CatalogueColumn& column : table->columns) {
      for (size_t c = 0; c < rows.columns.size(); ++c) {
        if (rows.columns[c] == column.name && column.seal == ColumnSeal::kWhenNotEmpty)
          when_set[c] = true;
      }
    }
  }
  const Value empty = std::string();
  std::string text = rows.table + "\n";
  for (const Row& row : rows.rows) {
    for (size_t c = 0; c < row.size(); ++c) {
      if (c < when_set.size() && when_set[c] && row[c] == empty) continue;
      text += Show(row[c]);
      text += '\x1f';
    }
    text += '\n';
  }
  return Xxh128Hex(text);
}

Result<int64_t> WorldEpochSteps(Database& db, int64_t run) {
  Result<bool> has = TableExists(db, "worlds");
  if (!has.ok()) return has.status();
  if (!*has) return int64_t{0};
  Result<Statement> q = db.Prepare("SELECT epoch_steps FROM worlds WHERE run_id = ?");
  if (!q.ok()) return q.status();
  q->Bind(1, run);
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  return *row ? q->Int(0) : int64_t{0};
}

Result<std::vector<TableRows>> StoredCommit(Database& db, int64_t run, int64_t commit) {
  Result<int64_t> epoch_steps = WorldEpochSteps(db, run);
  if (!epoch_steps.ok()) return epoch_steps.status();
  const int64_t last_step = commit * *epoch_steps;
  const int64_t first_step = commit == 0 ? 0 : last_step - *epoch_steps + 1;
  std::vector<TableRows> tables;
  for (const StoredTable* table : CommitTables()) {
    std::string where;
    std::vector<int64_t> params;
    switch (table->commit_rows) {
      case CommitRows::kEvaluatedGeneration:
        if (commit < 1) continue;
        where = "run_id = ? AND generation = ?";
        params = {run, commit - 1};
        break;
      case CommitRows::kRunEnd:
        if (commit < 1) continue;
        where = "run_id = ? AND generations = ?";
        params = {run, commit};
        break;
      case CommitRows::kBirths:
        where = "run_id = ? AND birth_generation = ?";
        params = {run, commit};
        break;
      case CommitRows::kBornMutations:
        where =
            "organism_id IN (SELECT id FROM organisms WHERE run_id = ? AND birth_generation = ?)";
        params = {run, commit};
        break;
      case CommitRows::kGeneration:
        where = "run_id = ? AND generation = ?";
        params = {run, commit};
        break;
      case CommitRows::kWorldSteps:
        // A world's commit also holds its events of the epoch's steps and the epoch's state.
        if (*epoch_steps == 0) continue;
        where = "run_id = ? AND step BETWEEN ? AND ?";
        params = {run, first_step, last_step};
        break;
      case CommitRows::kWorldEpoch:
        if (*epoch_steps == 0) continue;
        where = "run_id = ? AND epoch = ?";
        params = {run, commit};
        break;
      case CommitRows::kNone:
        continue;
    }
    // A table added after seals existed counts only where it has rows, so that every seal
    // made before it, and every commit without one, verifies as it did.
    if (table->sealed_when_present) {
      Result<bool> exists = TableExists(db, std::string(table->stored_in()));
      if (!exists.ok()) return exists.status();
      if (!*exists) continue;
    }
    Result<TableRows> rows =
        StoredRows(db, std::string(table->name), table->SealedColumns(), where, params);
    if (!rows.ok()) return rows.status();
    if (table->sealed_when_present && rows->rows.empty()) continue;
    tables.push_back(std::move(rows).value());
  }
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

Status CheckBirthSealed(Database& db, int64_t organism) {
  Result<Statement> o = db.Prepare("SELECT run_id, birth_generation FROM organisms WHERE id = ?");
  if (!o.ok()) return o.status();
  o->Bind(1, organism);
  Result<bool> found = o->Step();
  if (!found.ok()) return found.status();
  if (!*found) return Status::NotFound("no organism " + std::to_string(organism));
  const int64_t run = o->Int(0);
  int64_t commit = o->Int(1);
  Result<int64_t> epoch_steps = WorldEpochSteps(db, run);
  if (!epoch_steps.ok()) return epoch_steps.status();
  if (*epoch_steps > 0) {
    Result<Statement> b = db.Prepare("SELECT step FROM world_births WHERE organism_id = ?");
    if (!b.ok()) return b.status();
    b->Bind(1, organism);
    Result<bool> born = b->Step();
    if (!born.ok()) return born.status();
    if (!*born)
      return Status::InvalidInput("organism " + std::to_string(organism) + " of world " +
                                  std::to_string(run) +
                                  " has no birth row ('forage verify' says more)");
    commit = (b->Int(0) + *epoch_steps - 1) / *epoch_steps;
  }
  Result<Statement> q =
      db.Prepare("SELECT tables, digest FROM seals WHERE run_id = ? AND commit_index = ?");
  if (!q.ok()) return q.status();
  q->Bind(1, run).Bind(2, commit);
  Result<bool> sealed = q->Step();
  if (!sealed.ok()) return sealed.status();
  const std::string where = "organism " + std::to_string(organism) + ": run " +
                            std::to_string(run) + ", commit " + std::to_string(commit) +
                            " (where it was born)";
  if (!*sealed) return Status::InvalidInput(where + " has no seal ('forage verify' says more)");
  Result<Seal> now = ComputeSeal(db, run, commit, "");
  if (!now.ok()) return now.status();
  if (q->Text(0) != now->tables || q->Text(1) != now->digest) {
    return Status::InvalidInput(where +
                                " holds other rows than were sealed: the store was altered "
                                "after it was written ('forage verify' names the rows)");
  }
  return Status::Ok();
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

Result<std::string> EvolutionContentHash(Database& db) {
  Result<std::vector<Row>> experiments = RowsOf(
      db, "SELECT id, config_hash, description_hash, engine_version FROM experiments ORDER BY id");
  if (!experiments.ok()) return experiments.status();
  Result<std::vector<Row>> runs = RowsOf(
      db,
      "SELECT r.id, r.experiment_id, r.repeat, r.seed, s.commit_index, s.chain FROM runs r JOIN "
      "seals s ON s.run_id = r.id WHERE s.commit_index = (SELECT MAX(commit_index) FROM seals "
      "WHERE run_id = r.id) ORDER BY r.id");
  if (!runs.ok()) return runs.status();
  if (runs->empty()) return std::string();
  TableRows content{"evolution", {}, 1, {}};
  content.rows = std::move(experiments).value();
  std::string text = DigestOf(content);
  content.rows = std::move(runs).value();
  return Xxh128Hex(text + DigestOf(content));
}

Result<std::string> EvolutionContentHash(LineageStore& store) {
  return EvolutionContentHash(StoreAccess::Db(store));
}

Status CheckSealChain(LineageStore& store, int64_t run, int64_t commits,
                      std::vector<std::string>& problems) {
  return CheckSealChain(StoreAccess::Db(store), run, commits, problems);
}

}  // namespace forage::store
