#include "store/migrations.h"

#include "store/layout_functions.h"

namespace forage {
std::string_view migration_0001_text();
std::string_view migration_0002_text();
std::string_view migration_0003_text();
std::string_view migration_0004_text();
std::string_view migration_0005_text();
std::string_view migration_0006_text();
std::string_view migration_0007_text();
std::string_view migration_0008_text();
std::string_view migration_0009_text();
std::string_view migration_0010_text();
std::string_view migration_0011_text();
std::string_view migration_0012_text();
std::string_view migration_0013_text();
std::string_view migration_0014_text();
}  // namespace forage

namespace forage::store {

const std::vector<Migration>& Migrations() {
  static const std::vector<Migration> migrations = {
      {1, "0001_initial", migration_0001_text()},
      {2, "0002_checkpoints_and_seals", migration_0002_text()},
      {3, "0003_key_organisms", migration_0003_text()},
      {4, "0004_maps_and_profiles", migration_0004_text()},
      {5, "0005_record_seals_and_map_contexts", migration_0005_text()},
      {6, "0006_implausible_outcome", migration_0006_text()},
      {7, "0007_knockouts", migration_0007_text()},
      {8, "0008_experiment_plugins", migration_0008_text()},
      {9, "0009_executions", migration_0009_text()},
      {10, "0010_compact_layout", migration_0010_text()},
      {11, "0011_open_world", migration_0011_text()},
      {12, "0012_rejected_draws_and_assays", migration_0012_text()},
      {13, "0013_unfinished_jobs", migration_0013_text()},
      {14, "0014_short_checkpoints", migration_0014_text()},
  };
  return migrations;
}

namespace {

// Every violated foreign key, as one message (empty: none).
Result<std::string> ForeignKeyViolations(Database& db) {
  Result<Statement> s = db.Prepare("PRAGMA foreign_key_check");
  if (!s.ok()) return s.status();
  std::string found;
  int shown = 0;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    if (++shown <= 5) {
      found +=
          (found.empty() ? "" : "; ") + s->Text(0) + " row " + s->Text(1) + " -> " + s->Text(2);
    }
  }
  return found;
}

Status ApplyMigrations(Database& db, int up_to) {
  Result<int64_t> version = db.QueryInt("PRAGMA user_version");
  if (!version.ok()) return version.status();
  for (const Migration& m : Migrations()) {
    if (m.version <= *version || m.version > up_to) continue;
    Result<Transaction> txn = Transaction::Begin(db);
    if (!txn.ok()) return txn.status();
    if (Status s = db.Execute(m.sql); !s.ok())
      return s.WithContext("migration " + std::string(m.name));
    if (m.sql.find("writable_schema") != std::string_view::npos) {
      // A definition edited in sqlite_master takes effect once the schema cookie moves.
      Result<int64_t> cookie = db.QueryInt("PRAGMA schema_version");
      if (!cookie.ok()) return cookie.status();
      if (Status s = db.Execute("PRAGMA schema_version = " + std::to_string(*cookie + 1)); !s.ok())
        return s.WithContext("migration " + std::string(m.name));
    }
    // Tables are rebuilt with foreign keys off (SQLite's procedure); none may dangle after.
    Result<std::string> dangling = ForeignKeyViolations(db);
    if (!dangling.ok()) return dangling.status();
    if (!dangling->empty()) {
      return Status::InvalidInput("migration " + std::string(m.name) +
                                  ": references that lead nowhere: " + *dangling);
    }
    if (Status s = db.Execute("PRAGMA application_id = " + std::to_string(kApplicationId)); !s.ok())
      return s;
    if (Status s = db.Execute("PRAGMA user_version = " + std::to_string(m.version)); !s.ok())
      return s;
    if (Status s = txn->Commit(); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

Status Migrate(Database& db, int up_to, const std::function<Status(Database&)>& finish) {
  Result<int64_t> enforced = db.QueryInt("PRAGMA foreign_keys");
  if (!enforced.ok()) return enforced.status();
  if (Status s = RegisterLayoutFunctions(db); !s.ok()) return s;
  if (Status s = RegisterMigrationFunctions(db); !s.ok()) return s;
  // Off before the transaction begins: inside one the pragma is a no-op.
  if (Status s = db.Execute("PRAGMA foreign_keys = OFF"); !s.ok()) return s;
  Status applied = [&]() -> Status {
    Result<Transaction> whole = Transaction::Begin(db);
    if (!whole.ok()) return whole.status();
    if (Status s = ApplyMigrations(db, up_to); !s.ok()) return s;
    if (finish) {
      if (Status s = finish(db); !s.ok()) return s;
    }
    return whole->Commit();
  }();
  UnregisterMigrationFunctions(db);
  if (Status s = db.Execute(*enforced ? "PRAGMA foreign_keys = ON" : "PRAGMA foreign_keys = OFF");
      !s.ok() && applied.ok())
    return s;
  return applied;
}

}  // namespace forage::store
