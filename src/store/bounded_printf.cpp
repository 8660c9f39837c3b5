#include "store/bounded_printf.h"

#include <cstdlib>
#include <map>
#include <string>

namespace forage::store {
namespace {

struct Helper {
  sqlite3* db = nullptr;
  int max_bytes = 0;
  std::map<int, sqlite3_stmt*> statements;  // "SELECT printf(?1, ..., ?n)" by n
  ~Helper() {
    for (auto& [n, stmt] : statements) sqlite3_finalize(stmt);
    sqlite3_close(db);
  }
};

void DestroyHelper(void* p) {
  delete static_cast<Helper*>(p);
}

// Whether every width and precision the format asks for (as digits or through '*' from the
// arguments) stays within `max`.
bool WithinLimit(const char* format, int argc, sqlite3_value** argv, int max) {
  int next = 1;  // argument 0 is the format
  auto star = [&]() -> long long {
    return next < argc ? std::llabs(sqlite3_value_int64(argv[next++])) : 0;
  };
  for (const char* p = format; p != nullptr && *p != '\0'; ++p) {
    if (*p != '%') continue;
    ++p;
    if (*p == '%') continue;
    while (*p == '-' || *p == '+' || *p == ' ' || *p == '#' || *p == '0' || *p == '!' || *p == ',')
      ++p;
    long long width = 0;
    if (*p == '*') {
      width = star();
      ++p;
    } else {
      while (*p >= '0' && *p <= '9')
        width = std::min<long long>(width * 10 + (*p++ - '0'), 1LL << 40);
    }
    long long precision = 0;
    if (*p == '.') {
      ++p;
      if (*p == '*') {
        precision = star();
        ++p;
      } else {
        while (*p >= '0' && *p <= '9')
          precision = std::min<long long>(precision * 10 + (*p++ - '0'), 1LL << 40);
      }
    }
    if (width > max || precision > max) return false;
    while (*p == 'l') ++p;
    if (*p == '\0') break;
    ++next;  // the value the conversion prints
  }
  return true;
}

void BoundedPrintf(sqlite3_context* context, int argc, sqlite3_value** argv) {
  auto* helper = static_cast<Helper*>(sqlite3_user_data(context));
  if (argc < 1) return;
  const auto* format = reinterpret_cast<const char*>(sqlite3_value_text(argv[0]));
  if (format == nullptr) return;  // printf(NULL) is NULL
  if (!WithinLimit(format, argc, argv, helper->max_bytes)) {
    sqlite3_result_error_toobig(context);
    return;
  }
  sqlite3_stmt*& stmt = helper->statements[argc];
  if (stmt == nullptr) {
    std::string sql = "SELECT printf(";
    for (int i = 1; i <= argc; ++i) sql += (i > 1 ? ", ?" : "?") + std::to_string(i);
    sql += ")";
    if (sqlite3_prepare_v2(helper->db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      sqlite3_result_error(context, sqlite3_errmsg(helper->db), -1);
      return;
    }
  }
  for (int i = 0; i < argc; ++i) sqlite3_bind_value(stmt, i + 1, argv[i]);
  if (sqlite3_step(stmt) == SQLITE_ROW) {
    sqlite3_result_value(context, sqlite3_column_value(stmt, 0));
  } else {
    sqlite3_result_error(context, sqlite3_errmsg(helper->db), -1);
  }
  sqlite3_reset(stmt);
  sqlite3_clear_bindings(stmt);
}

}  // namespace

Status InstallBoundedPrintf(sqlite3* db, int max_bytes) {
  auto* helper = new Helper;
  helper->max_bytes = max_bytes;
  if (sqlite3_open_v2(":memory:", &helper->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_MEMORY,
                      nullptr) != SQLITE_OK) {
    delete helper;
    return Status::Internal("sql: cannot open the helper connection for printf()");
  }
  sqlite3_limit(helper->db, SQLITE_LIMIT_LENGTH, max_bytes);
  // One owner of the helper: the first registration; the second shares it.
  if (sqlite3_create_function_v2(db, "printf", -1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, helper,
                                 BoundedPrintf, nullptr, nullptr, DestroyHelper) != SQLITE_OK ||
      sqlite3_create_function_v2(db, "format", -1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, helper,
                                 BoundedPrintf, nullptr, nullptr, nullptr) != SQLITE_OK) {
    return Status::Internal(std::string("sql: cannot install printf(): ") + sqlite3_errmsg(db));
  }
  return Status::Ok();
}

}  // namespace forage::store
