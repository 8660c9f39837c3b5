// The SQL functions of the compact layout (migrations/0010_compact_layout.sql). They are
// forage's own, registered on every connection that writes: the views read with plain SQL in
// any SQLite, and only storing a row or converting a store needs forage.
#pragma once

#include "store/sqlite.h"

namespace forage::store {

// forage_unhex(TEXT): the bytes of lowercase hex digits (NULL stays NULL); anything else is
// an error naming the value, so a malformed hash can never be stored as other bytes.
Status RegisterLayoutFunctions(Database& db);

// forage_pack_genomes(): fills genome_rows from the previous layout's genomes table, in the
// order organisms first carry them, each packed against its parents' genomes (genome_rows.h).
// Registered only while migrating (it holds the Database, which may move afterwards).
Status RegisterMigrationFunctions(Database& db);
void UnregisterMigrationFunctions(Database& db);

}  // namespace forage::store
