// A store of the current schema in memory, with forage's own SQL functions and foreign keys
// off: what the schema-level tests put rows into directly.
#pragma once

#include "store/layout_functions.h"
#include "store/migrations.h"
#include "store/sqlite.h"

namespace forage::test {

inline Result<store::Database> MigratedMemoryStore() {
  Result<store::Database> db =
      store::Database::Open(":memory:", store::Database::Access::kReadWriteCreate);
  if (!db.ok()) return db.status();
  if (Status s = store::RegisterLayoutFunctions(*db); !s.ok()) return s;
  if (Status s = store::Migrate(*db); !s.ok()) return s;
  return db;
}

}  // namespace forage::test
