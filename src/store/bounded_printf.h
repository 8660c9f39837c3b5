// SQLite's printf() and format() run a width or precision of 2e9 as one function call that
// the progress handler cannot interrupt and that ignores SQLITE_LIMIT_LENGTH (it returns an
// empty string after seconds). For `forage sql` they are replaced by versions that refuse a
// width or precision above the length limit with "string or blob too big" and otherwise
// give SQLite's own result (computed on a private in-memory connection).
#pragma once

#include <sqlite3.h>

#include "engine/util/status.h"

namespace forage::store {

Status InstallBoundedPrintf(sqlite3* db, int max_bytes);

}  // namespace forage::store
