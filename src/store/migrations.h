// Schema migrations, applied in order inside one transaction each; the version lives in
// PRAGMA user_version and forage's application_id marks the file as a lineage store.
#pragma once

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

// Brings an empty or older store to the current version.
Status Migrate(Database& db);

}  // namespace forage::store
