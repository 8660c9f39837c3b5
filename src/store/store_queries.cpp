#include "store/store_queries.h"

#include "store/world_store.h"

#include "store/store_access.h"

#include "engine/util/hex.h"
#include "store/bounded_printf.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace forage::store {

namespace {

// Every row of a prepared statement, values typed as SQLite stored them; a blob as its size
// ("<12 bytes>") for people, or as hex digits for files other tools read.
Result<Table> ReadRows(Statement& s, BlobForm blobs = BlobForm::kSize, size_t max_rows = SIZE_MAX) {
  Table t;
  for (int c = 0; c < s.ColumnCount(); ++c) t.columns.push_back(s.ColumnName(c));
  while (t.rows.size() < max_rows) {
    Result<bool> row = s.Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    std::vector<Value> values;
    for (int c = 0; c < s.ColumnCount(); ++c) {
      switch (s.ColumnType(c)) {
        case SQLITE_INTEGER:
          values.emplace_back(s.Int(c));
          break;
        case SQLITE_FLOAT:
          values.emplace_back(s.Real(c));
          break;
        case SQLITE_NULL:
          values.emplace_back(std::monostate{});
          break;
        case SQLITE_BLOB:
          values.emplace_back(blobs == BlobForm::kHex
                                  ? HexBytes(s.Blob(c))
                                  : "<" + std::to_string(s.Blob(c).size()) + " bytes>");
          break;
        default:
          values.emplace_back(s.Text(c));
          break;
      }
    }
    t.rows.push_back(std::move(values));
  }
  return t;
}

}  // namespace

Result<Table> Collect(Database& db, const std::string& sql, const std::vector<int64_t>& params) {
  Result<Statement> s = db.Prepare(sql);
  if (!s.ok()) return s.status();
  for (size_t i = 0; i < params.size(); ++i) s->Bind(static_cast<int>(i + 1), params[i]);
  return ReadRows(*s);
}
Result<Table> LineageOf(LineageStore& store, OrganismId organism) {
  Result<Table> birth = BirthOf(store, organism);
  if (!birth.ok()) return birth.status();
  return Collect(
      StoreAccess::Db(store),
      "WITH RECURSIVE descent (id, depth) AS ("
      "  SELECT ?, 0"
      "  UNION ALL"
      "  SELECT o.parent1, d.depth + 1 FROM descent d JOIN organisms o ON o.id = d.id"
      "  WHERE o.parent1 IS NOT NULL)"
      " SELECT o.id, (SELECT x.name FROM runs r JOIN experiments x ON x.id = r.experiment_id"
      "    WHERE r.id = o.run_id) AS stage, o.run_id AS run, o.birth_generation AS generation, "
      "o.operator,"
      "  (SELECT COUNT(*) FROM mutations m WHERE m.organism_id = o.id AND m.phase = 'mutation') AS "
      "mutations,"
      "  (SELECT MAX(e.fitness) FROM evaluations e WHERE e.organism_id = o.id) AS best_fitness,"
      "  (SELECT MAX(e.foods_absorbed) FROM evaluations e WHERE e.organism_id = o.id) AS "
      "foods_absorbed"
      " FROM descent d JOIN organisms o ON o.id = d.id ORDER BY d.depth DESC",
      {organism.stored()});
}

bool RunEndedSinceSnapshot(const std::string& path, int64_t run) {
  Result<Database> now = Database::Open(path, Database::Access::kReadOnly);
  if (!now.ok()) return false;
  Result<Statement> s = now->Prepare("SELECT 1 FROM run_ends WHERE run_id = ?");
  if (!s.ok()) return false;
  s->Bind(1, run);
  Result<bool> row = s->Step();
  return row.ok() && *row;
}

Status RefuseWorldRun(LineageStore& store, int64_t run, const std::string& instead) {
  if (!store.has_worlds()) return Status::Ok();
  Result<std::vector<WorldRecord>> worlds = Worlds(store);
  if (!worlds.ok()) return worlds.status();
  for (const WorldRecord& w : *worlds) {
    if (w.run_id == run) {
      return Status::InvalidInput("run " + std::to_string(run) + " of " + store.path() +
                                  " is an open world, not an evolution (no generations); use " +
                                  "forage " + instead);
    }
  }
  return Status::Ok();
}

Result<Table> HistoryOf(LineageStore& store, int64_t run) {
  Result<Table> exists = Collect(StoreAccess::Db(store), "SELECT id FROM runs WHERE id = ?", {run});
  if (!exists.ok()) return exists.status();
  if (exists->rows.empty())
    return Status::NotFound("no run " + std::to_string(run) + " in " + store.path());
  if (Status world = RefuseWorldRun(store, run, "history --world --run " + std::to_string(run));
      !world.ok())
    return world;
  // What the fitness_history view computes, in one pass over the run's evaluations in key
  // order: no sort of the whole run, which the view's window functions need.
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT generation, fitness, foods_absorbed FROM evaluations WHERE run_id = ? ORDER BY "
      "generation");
  if (!s.ok()) return s.status();
  s->Bind(1, run);
  Table t;
  t.columns = {"generation", "best", "mean", "median", "max_foods_absorbed", "organisms"};
  std::vector<double> fitness;
  int64_t generation = -1, max_foods = 0;
  auto flush = [&] {
    if (fitness.empty()) return;
    double sum = 0, best = fitness[0];
    for (double f : fitness) {
      sum += f;
      best = std::max(best, f);
    }
    std::sort(fitness.begin(), fitness.end());
    const size_t n = fitness.size();
    const double median = n % 2 == 1 ? fitness[n / 2] : (fitness[n / 2 - 1] + fitness[n / 2]) / 2;
    t.rows.push_back({generation, best, sum / static_cast<double>(n), median, max_foods,
                      static_cast<int64_t>(n)});
    fitness.clear();
    max_foods = 0;
  };
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    if (s->Int(0) != generation) {
      flush();
      generation = s->Int(0);
    }
    fitness.push_back(s->Real(1));
    max_foods = std::max(max_foods, s->Int(2));
  }
  flush();
  return t;
}

Result<Table> BirthOf(LineageStore& store, OrganismId organism) {
  Result<Table> t = Collect(
      StoreAccess::Db(store),
      "SELECT id, run_id AS run, birth_generation AS generation, birth_slot AS slot, operator, "
      "parent1, parent2, genome_hash, rng_seed, rng_purpose, rng_run, rng_generation, rng_slot "
      "FROM organisms WHERE id = ?",
      {organism.stored()});
  if (!t.ok()) return t.status();
  if (t->rows.empty())
    return Status::NotFound("no organism " + organism.text() + " in " + store.path());
  return t;
}

Result<Table> MutationsOf(LineageStore& store, OrganismId organism) {
  return Collect(StoreAccess::Db(store),
                 "SELECT ordinal, phase, kind, site, old_value, new_value FROM mutations WHERE "
                 "organism_id = ? "
                 "ORDER BY ordinal",
                 {organism.stored()});
}

Result<Table> EvaluationsOf(LineageStore& store, OrganismId organism) {
  return Collect(StoreAccess::Db(store),
                 "SELECT generation, valid, invalid_reason, fitness, foods_absorbed, "
                 "trajectory_hash, food_seed "
                 "FROM evaluations WHERE organism_id = ? ORDER BY generation",
                 {organism.stored()});
}

namespace {

struct Guard {
  std::chrono::steady_clock::time_point deadline;
  bool timed_out = false;
};

int Authorize(void*, int action, const char* a, const char*, const char*, const char*) {
  switch (action) {
    case SQLITE_SELECT:
    case SQLITE_READ:
    case SQLITE_RECURSIVE:
      return SQLITE_OK;
    case SQLITE_FUNCTION:
      return a != nullptr && std::strcmp(a, "load_extension") == 0 ? SQLITE_DENY : SQLITE_OK;
    case SQLITE_PRAGMA: {
      // Reading pragmas that describe the schema are fine; anything that sets a value is not.
      static const char* const kAllowed[] = {"table_info",    "table_xinfo",      "index_list",
                                             "index_info",    "foreign_key_list", "user_version",
                                             "application_id"};
      for (const char* allowed : kAllowed) {
        if (a != nullptr && std::strcmp(a, allowed) == 0) return SQLITE_OK;
      }
      return SQLITE_DENY;
    }
    default:
      return SQLITE_DENY;  // writes, ATTACH, DETACH, schema changes, transactions
  }
}

int Progress(void* data) {
  auto* guard = static_cast<Guard*>(data);
  if (std::chrono::steady_clock::now() > guard->deadline) {
    guard->timed_out = true;
    return 1;
  }
  return 0;
}

}  // namespace

constexpr int kMaxSqlValueBytes = 64 << 20;
constexpr int64_t kMaxSqlHeapBytes = int64_t{1} << 30;

Result<Table> ReadOnlySql(const std::string& path, const std::string& sql, double seconds,
                          BlobForm blobs, size_t max_rows) {
  Result<std::unique_ptr<LineageStore>> store = LineageStore::Open(path, LineageStore::Mode::kRead);
  if (!store.ok()) return store.status();
  Database& db = StoreAccess::Db(**store);
  // One statement only: whatever follows the first must be blank.
  sqlite3_stmt* probe = nullptr;
  const char* tail = nullptr;
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), static_cast<int>(sql.size()), &probe, &tail) !=
      SQLITE_OK) {
    std::string message = sqlite3_errmsg(db.handle());
    sqlite3_finalize(probe);
    return Status::InvalidInput("sql: " + message);
  }
  if (probe == nullptr) {
    return Status::InvalidInput(
        "sql: an empty statement (only blanks, ';' or comments); give one SELECT or WITH query");
  }
  sqlite3_finalize(probe);
  for (const char* p = tail; p != nullptr && *p != '\0'; ++p) {
    if (*p != ' ' && *p != '\n' && *p != '\t' && *p != '\r' && *p != ';') {
      return Status::InvalidInput("sql: one statement only; found more after the first: '" +
                                  std::string(p).substr(0, 40) + "'");
    }
  }
  sqlite3_set_authorizer(db.handle(), Authorize, nullptr);
  // The time limit is checked between virtual-machine steps, and one SQL function call
  // (printf('%.*c', 2000000000, 'x'), zeroblob(1e9)) is a single step: so bound what one
  // value and the whole query may allocate, and exceeding either is an error.
  sqlite3_limit(db.handle(), SQLITE_LIMIT_LENGTH, kMaxSqlValueBytes);
  sqlite3_hard_heap_limit64(kMaxSqlHeapBytes);
  if (Status st = InstallBoundedPrintf(db.handle(), kMaxSqlValueBytes); !st.ok()) return st;
  Guard guard{std::chrono::steady_clock::now() +
              std::chrono::microseconds(static_cast<int64_t>(seconds * 1e6))};
  sqlite3_progress_handler(db.handle(), 10000, Progress, &guard);
  Result<Statement> s = db.Prepare(sql);
  if (!s.ok()) {
    return Status::InvalidInput(
        "sql: refused: " + std::string(sqlite3_errmsg(db.handle())) +
        " (forage sql is read-only: no writes, ATTACH, PRAGMA settings or extensions)");
  }
  if (!sqlite3_stmt_readonly(s->handle()))
    return Status::InvalidInput("sql: refused: the statement would write");
  Result<Table> t = ReadRows(*s, blobs, max_rows);
  if (!t.ok()) {
    if (guard.timed_out) {
      return Status::LimitExceeded("sql: interrupted after the time limit of " +
                                   std::to_string(seconds) + " s");
    }
    if (t.status().message().find("not authorized") != std::string::npos) {
      return Status::InvalidInput(
          "sql: refused: " + t.status().message() +
          " (forage sql is read-only: no writes, ATTACH, PRAGMA settings or extensions)");
    }
    const std::string& m = t.status().message();
    if (m.find("too big") != std::string::npos || m.find("out of memory") != std::string::npos) {
      return Status::LimitExceeded("sql: " + m + " (one value may hold at most " +
                                   std::to_string(kMaxSqlValueBytes >> 20) +
                                   " MiB and a query may use at most " +
                                   std::to_string(kMaxSqlHeapBytes >> 20) + " MiB of memory)");
    }
    return Status::InvalidInput("sql: " + m);
  }
  return t;
}

Result<Table> BestOfExperiment(LineageStore& store, int64_t experiment) {
  return Collect(StoreAccess::Db(store),
                 "SELECT e.organism_id, e.run_id, e.generation, e.fitness, e.foods_absorbed "
                 "FROM evaluations e JOIN runs r ON r.id = e.run_id WHERE r.experiment_id = ? "
                 "AND e.valid = 1 ORDER BY e.generation DESC, e.fitness DESC, e.organism_id "
                 "LIMIT 1",
                 {experiment});
}

Result<std::optional<int64_t>> BestOrganism(LineageStore& store) {
  Result<Table> newest = Collect(StoreAccess::Db(store),
                                 "SELECT MAX(r.experiment_id) FROM evaluations e JOIN runs r ON "
                                 "r.id = e.run_id WHERE e.valid = 1",
                                 {});
  if (!newest.ok()) return newest.status();
  if (newest->rows.empty() || !std::holds_alternative<int64_t>(newest->rows[0][0]))
    return std::optional<int64_t>();
  Result<Table> best = BestOfExperiment(store, std::get<int64_t>(newest->rows[0][0]));
  if (!best.ok()) return best.status();
  if (best->rows.empty()) return std::optional<int64_t>();
  return std::optional<int64_t>(std::get<int64_t>(best->rows[0][0]));
}

std::string StageLabel(LineageStore& store, int64_t experiment) {
  Result<ExperimentConfig> config = store.StoredExperimentConfig(experiment);
  const std::string id = "experiment " + std::to_string(experiment);
  return config.ok() ? "stage '" + config->name + "' (" + id + ")" : id;
}

Result<std::vector<int64_t>> RunIdsOf(LineageStore& store, int64_t experiment) {
  Result<Table> t =
      Collect(StoreAccess::Db(store), "SELECT id FROM runs WHERE experiment_id = ? ORDER BY id",
              {experiment});
  if (!t.ok()) return t.status();
  std::vector<int64_t> ids;
  for (const Row& row : t->rows) ids.push_back(std::get<int64_t>(row[0]));
  return ids;
}

}  // namespace forage::store
