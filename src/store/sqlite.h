// A thin RAII layer over SQLite: a connection, prepared statements with bound parameters
// (values are never spliced into SQL), and BEGIN IMMEDIATE transactions that roll back
// unless committed. Every call reports failure as a Status naming the SQL that failed.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/evolve/organism_id.h"
#include "engine/util/status.h"

namespace forage::store {

class Statement;

class Database {
 public:
  // kReadOnly never writes anything, not even a -shm file where it cannot: it opens with
  // mode=ro, and as immutable when the folder is not writable and no WAL is pending.
  enum class Access { kReadOnly, kReadWrite, kReadWriteCreate };

  static Result<Database> Open(const std::string& path, Access access);
  Database(Database&& other) noexcept
      : db_(other.db_),
        path_(std::move(other.path_)),
        checkpoint_after_commit_(other.checkpoint_after_commit_),
        private_copy_(std::move(other.private_copy_)) {
    other.db_ = nullptr;
    other.private_copy_.clear();
  }
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  ~Database();

  // Runs SQL without results (may hold several statements).
  Status Execute(std::string_view sql);
  Result<Statement> Prepare(std::string_view sql);
  // The single integer a query returns (e.g. PRAGMA user_version).
  Result<int64_t> QueryInt(std::string_view sql);

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  Status Error(const std::string& what) const;

  // A writer's main file then holds every committed transaction even if its -wal is lost:
  // each commit is followed by a PASSIVE checkpoint.
  void CheckpointAfterCommit(bool on) { checkpoint_after_commit_ = on; }
  bool checkpoint_after_commit() const { return checkpoint_after_commit_; }

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_ = nullptr;
  std::string path_;
  bool checkpoint_after_commit_ = false;
  // A reader that cannot make the -shm a pending WAL needs reads a private copy of the store
  // and its WAL, in this folder, removed on close.
  std::string private_copy_;
  void RemovePrivateCopy();
};

// "file:" URI of a path, every byte outside [A-Za-z0-9/._~-] percent-encoded.
std::string FileUri(const std::string& path);

class Statement {
 public:
  Statement(Statement&& other) noexcept : stmt_(other.stmt_), db_(other.db_) {
    other.stmt_ = nullptr;
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  // Parameters are 1-based, as in SQLite.
  Statement& Bind(int index, int64_t value);
  Statement& Bind(int index, double value);
  Statement& Bind(int index, OrganismId id) { return Bind(index, id.stored()); }
  Statement& Bind(int index, std::string_view text);
  Statement& BindBlob(int index, const void* data, size_t size);
  Statement& BindNull(int index);
  Statement& BindOptional(int index, std::optional<int64_t> value);

  // Steps once: true with a row, false when done.
  Result<bool> Step();
  // Steps to completion (for INSERT), then resets for reuse with new bindings.
  Status Run();
  void Reset();

  int64_t Int(int column) const { return sqlite3_column_int64(stmt_, column); }
  double Real(int column) const { return sqlite3_column_double(stmt_, column); }
  std::string Text(int column) const;
  std::string Blob(int column) const;
  bool IsNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
  int ColumnCount() const { return sqlite3_column_count(stmt_); }
  std::string ColumnName(int column) const { return sqlite3_column_name(stmt_, column); }
  int ColumnType(int column) const { return sqlite3_column_type(stmt_, column); }
  sqlite3_stmt* handle() const { return stmt_; }

 private:
  friend class Database;
  Statement(sqlite3_stmt* stmt, sqlite3* db) : stmt_(stmt), db_(db) {}
  sqlite3_stmt* stmt_ = nullptr;
  sqlite3* db_ = nullptr;
  int bind_error_ = SQLITE_OK;
};

// BEGIN IMMEDIATE on construction (fails fast if another connection writes); ROLLBACK on
// destruction unless Commit succeeded. Begun inside an open transaction it is a savepoint of
// it, so that steps which each commit alone (a migration, a sealing) compose into one
// transaction that a kill leaves wholly undone.
class Transaction {
 public:
  static Result<Transaction> Begin(Database& db);
  Transaction(Transaction&& other) noexcept
      : db_(other.db_), open_(other.open_), nested_(other.nested_) {
    other.open_ = false;
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();
  Status Commit();

 private:
  Transaction(Database* db, bool nested) : db_(db), open_(true), nested_(nested) {}
  Database* db_;
  bool open_;
  bool nested_;
};

}  // namespace forage::store
