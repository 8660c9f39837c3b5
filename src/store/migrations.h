// Schema migrations, applied in order inside one transaction; the version lives in
// PRAGMA user_version and forage's application_id marks the file as a lineage store.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "store/sqlite.h"

namespace forage::store {

inline constexpr int32_t kApplicationId = 0x46524745;  // "FRGE"

struct Migration {
  int version;
  std::string_view name;
  std::string_view sql;
};

// Every migration this build knows, in order (migrations/NNNN_name.sql, compiled in).
const std::vector<Migration>& Migrations();
inline int CurrentSchemaVersion() {
  return static_cast<int>(Migrations().size());
}

// The last version of the layout before the compact one (10): its stores can still be read,
// and are written again once 'forage migrate' converted them.
inline constexpr int kPreviousLayoutVersion = 9;
inline constexpr int kCompactLayoutVersion = 10;
// Open worlds' tables (migration 11); older stores are read without them.
inline constexpr int kOpenWorldVersion = 11;

// Brings an empty or older store to version `up_to` (the current one unless older is asked
// for, as verify does to check a store of the previous layout against its own schema), in one
// transaction with `finish` (e.g. sealing what the new schema seals): a kill at any moment
// leaves the store as it was or wholly converted, never at a version in between.
Status Migrate(Database& db, int up_to = CurrentSchemaVersion(),
               const std::function<Status(Database&)>& finish = nullptr);

}  // namespace forage::store
