#include "store/sqlite.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "store/file_identity.h"

namespace forage::store {
namespace {

bool FolderWritable(const std::string& path) {
  return ::access(FolderOf(path).c_str(), W_OK) == 0;
}

bool NonEmptyFile(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && info.st_size > 0;
}

bool CopyFile(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  if (!in || !out) return false;
  out << in.rdbuf();
  out.flush();
  return static_cast<bool>(out);
}

// The store and its WAL copied into a fresh folder of this user's temporary folder.
Result<std::string> PrivateCopy(const std::string& path) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern =
      std::string(tmp != nullptr && *tmp != 0 ? tmp : "/tmp") + "/forage-read-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    return Status::IoError(path +
                           ": its WAL is pending and this user cannot write beside it, "
                           "and no private copy could be made: " +
                           std::strerror(errno));
  }
  if (!CopyFile(path, pattern + "/store") || !CopyFile(path + "-wal", pattern + "/store-wal")) {
    ::unlink((pattern + "/store").c_str());
    ::unlink((pattern + "/store-wal").c_str());
    ::rmdir(pattern.c_str());
    return Status::IoError(path +
                           ": its WAL is pending and this user cannot write beside it, "
                           "and copying it to a private folder failed");
  }
  return pattern;
}

}  // namespace

std::string FileUri(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string uri = "file:";
  for (unsigned char c : path) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '/' || c == '.' || c == '_' || c == '~' || c == '-';
    if (plain) {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += hex[c >> 4];
      uri += hex[c & 15];
    }
  }
  return uri;
}

Result<Database> Database::Open(const std::string& path, Access access) {
  if (path != ":memory:") {
    // SQLite opens a hot journal to read it: a FIFO there would block every command forever.
    for (const char* side : {"-journal", "-wal", "-shm"}) {
      struct stat info {};
      if (::stat((path + side).c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
        return Status::InvalidInput(path + side + ": " + KindOfFile(info.st_mode) +
                                    " where SQLite keeps the store's " + (side + 1) +
                                    " file; remove it (it is no part of the store)");
      }
    }
  }
  int flags = SQLITE_OPEN_NOMUTEX;
  std::string name = path;
  switch (access) {
    case Access::kReadOnly:
      flags |= SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
      if (path != ":memory:") {
        // A reader must work where it cannot write: a read-only folder cannot take the -shm
        // file WAL mode needs, so there the file is read as immutable, which is exact as long
        // as no WAL holds commits the main file lacks (writers checkpoint at every commit,
        // and a clean exit removes the WAL).
        const bool wal_pending = NonEmptyFile(path + "-wal");
        const bool immutable = !FolderWritable(path) && !wal_pending;
        name = FileUri(path) + (immutable ? "?mode=ro&immutable=1" : "?mode=ro");
        struct stat shm {};
        if (wal_pending && !FolderWritable(path) && ::stat((path + "-shm").c_str(), &shm) != 0) {
          // Another user's store, its WAL not yet folded in, in a folder this user cannot
          // write: SQLite would need to create the -shm there. Read a private copy instead.
          Result<std::string> copy = PrivateCopy(path);
          if (!copy.ok()) return copy.status();
          Result<Database> opened = Open(*copy + "/store", Access::kReadOnly);
          if (!opened.ok()) {
            ::unlink((*copy + "/store").c_str());
            ::unlink((*copy + "/store-wal").c_str());
            ::rmdir(copy->c_str());
            return opened.status();
          }
          opened->path_ = path;
          opened->private_copy_ = *copy;
          return opened;
        }
      }
      break;
    case Access::kReadWrite:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case Access::kReadWriteCreate:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
  }
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    return Status::IoError(path + ": cannot open: " + message);
  }
  sqlite3_extended_result_codes(db, 1);
  return Database(db, path);
}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    sqlite3_close(db_);
    RemovePrivateCopy();
    db_ = other.db_;
    path_ = std::move(other.path_);
    checkpoint_after_commit_ = other.checkpoint_after_commit_;
    private_copy_ = std::move(other.private_copy_);
    other.db_ = nullptr;
    other.private_copy_.clear();
  }
  return *this;
}

Database::~Database() {
  sqlite3_close(db_);
  RemovePrivateCopy();
}

void Database::RemovePrivateCopy() {
  if (private_copy_.empty()) return;
  for (const char* name : {"/store", "/store-wal", "/store-shm"}) {
    ::unlink((private_copy_ + name).c_str());
  }
  ::rmdir(private_copy_.c_str());
  private_copy_.clear();
}

Status Database::Error(const std::string& what) const {
  return Status::IoError(path_ + ": " + what + ": " + sqlite3_errmsg(db_));
}

Status Database::Execute(std::string_view sql) {
  char* message = nullptr;
  const std::string text(sql);
  if (sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string m = message != nullptr ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    return Status::IoError(path_ + ": " + m + " (in: " + text.substr(0, 80) + ")");
  }
  return Status::Ok();
}

Result<Statement> Database::Prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &stmt, nullptr) !=
      SQLITE_OK) {
    return Error("cannot prepare '" + std::string(sql.substr(0, 80)) + "'");
  }
  if (stmt == nullptr) {  // only blanks, ';' or comments: SQLite prepares nothing
    return Status::InvalidInput(path_ +
                                ": an empty SQL statement (nothing but blanks or comments)");
  }
  return Statement(stmt, db_);
}

Result<int64_t> Database::QueryInt(std::string_view sql) {
  Result<Statement> s = Prepare(sql);
  if (!s.ok()) return s.status();
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound(path_ + ": no row from '" + std::string(sql) + "'");
  return s->Int(0);
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement& Statement::Bind(int index, int64_t value) {
  if (bind_error_ == SQLITE_OK) bind_error_ = sqlite3_bind_int64(stmt_, index, value);
  return *this;
}
Statement& Statement::Bind(int index, double value) {
  if (bind_error_ == SQLITE_OK) bind_error_ = sqlite3_bind_double(stmt_, index, value);
  return *this;
}
Statement& Statement::Bind(int index, std::string_view text) {
  if (bind_error_ == SQLITE_OK) {
    bind_error_ = sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()),
                                    SQLITE_TRANSIENT);
  }
  return *this;
}
Statement& Statement::BindBlob(int index, const void* data, size_t size) {
  if (bind_error_ == SQLITE_OK) {
    bind_error_ = sqlite3_bind_blob(stmt_, index, data, static_cast<int>(size), SQLITE_TRANSIENT);
  }
  return *this;
}
Statement& Statement::BindNull(int index) {
  if (bind_error_ == SQLITE_OK) bind_error_ = sqlite3_bind_null(stmt_, index);
  return *this;
}
Statement& Statement::BindOptional(int index, std::optional<int64_t> value) {
  return value ? Bind(index, *value) : BindNull(index);
}

Result<bool> Statement::Step() {
  if (bind_error_ != SQLITE_OK) {
    return Status::Internal(std::string("cannot bind a parameter: ") + sqlite3_errstr(bind_error_));
  }
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return Status::IoError(std::string(sqlite3_errmsg(db_)) +
                         " (in: " + std::string(sqlite3_sql(stmt_)).substr(0, 80) + ")");
}

Status Statement::Run() {
  Result<bool> r = Step();
  while (r.ok() && *r) r = Step();
  Reset();
  return r.ok() ? Status::Ok() : r.status();
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
  bind_error_ = SQLITE_OK;
}

std::string Statement::Text(int column) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  return p != nullptr ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, column)))
                      : std::string();
}

std::string Statement::Blob(int column) const {
  const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt_, column));
  return p != nullptr ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, column)))
                      : std::string();
}

Result<Transaction> Transaction::Begin(Database& db) {
  const bool nested = sqlite3_get_autocommit(db.handle()) == 0;
  if (Status s = db.Execute(nested ? "SAVEPOINT nested_step" : "BEGIN IMMEDIATE"); !s.ok())
    return s;
  return Transaction(&db, nested);
}

Transaction::~Transaction() {
  if (!open_) return;
  (void)db_->Execute(nested_ ? "ROLLBACK TO nested_step; RELEASE nested_step" : "ROLLBACK");
}

Status Transaction::Commit() {
  Status s = db_->Execute(nested_ ? "RELEASE nested_step" : "COMMIT");
  if (!s.ok()) return s;
  open_ = false;
  if (nested_) return Status::Ok();
  if (db_->checkpoint_after_commit()) {
    // PASSIVE never waits for readers; a checkpoint that cannot finish leaves the commit
    // safe in the WAL, so its failure is not the commit's.
    (void)sqlite3_wal_checkpoint_v2(db_->handle(), nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr,
                                    nullptr);
  }
  return s;
}

}  // namespace forage::store
