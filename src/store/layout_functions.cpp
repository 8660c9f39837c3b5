#include "store/layout_functions.h"

#include <string>
#include <unordered_map>

#include "engine/util/hex.h"
#include "store/genome_rows.h"

namespace forage::store {
namespace {

void Unhex(sqlite3_context* context, int, sqlite3_value** argv) {
  if (sqlite3_value_type(argv[0]) == SQLITE_NULL) {
    sqlite3_result_null(context);
    return;
  }
  const auto* text = reinterpret_cast<const char*>(sqlite3_value_text(argv[0]));
  const std::string_view hex(text, static_cast<size_t>(sqlite3_value_bytes(argv[0])));
  const std::optional<std::string> bytes =
      sqlite3_value_type(argv[0]) == SQLITE_TEXT ? BytesOfHex(hex) : std::nullopt;
  if (!bytes) {
    const std::string message = "forage_unhex: '" + std::string(hex.substr(0, 80)) +
                                "' is not lowercase hex digits (a hash was expected)";
    sqlite3_result_error(context, message.c_str(), -1);
    return;
  }
  sqlite3_result_blob(context, bytes->data(), static_cast<int>(bytes->size()), SQLITE_TRANSIENT);
}

Status PackGenomes(Database& db) {
  GenomeRows rows(db);
  Result<Statement> s = db.Prepare(
      "SELECT o.id, o.parent1, o.parent2, o.genome_hash, g.bytes, o.run_id, o.birth_generation "
      "FROM organisms o LEFT JOIN genomes g ON g.hash = o.genome_hash ORDER BY o.id");
  if (!s.ok()) return s.status();
  // Every parent comes before its children here; organism_rows does not exist yet.
  BirthGenomeBatcher genomes(rows, false);
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    const std::string hash = s->Text(3);
    if (s->IsNull(4)) {
      return Status::InvalidInput("organism " + std::to_string(s->Int(0)) + ": its genome " + hash +
                                  " is not in the genomes table");
    }
    const std::string bytes = s->Blob(4);
    if (Xxh128Hex(bytes) != hash) {
      return Status::InvalidInput("genome " + hash + ": its bytes hash to " + Xxh128Hex(bytes) +
                                  " (the store is damaged; 'forage verify' shows more)");
    }
    if (Status st = genomes.Add(s->Int(5), s->Int(6), s->Int(0), s->IsNull(1) ? 0 : s->Int(1),
                                s->IsNull(2) ? 0 : s->Int(2), bytes);
        !st.ok())
      return st;
  }
  if (Status st = genomes.Finish(); !st.ok()) return st;
  // Genomes no organism carries are kept too, numbered -1, -2, ... so that no organism's id is
  // taken from it.
  Result<Statement> rest = db.Prepare(
      "SELECT hash, bytes FROM genomes WHERE hash NOT IN (SELECT genome_hash FROM organisms) "
      "ORDER BY hash");
  if (!rest.ok()) return rest.status();
  for (;;) {
    Result<bool> row = rest->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    const std::string bytes = rest->Blob(1);
    if (Xxh128Hex(bytes) != rest->Text(0)) {
      return Status::InvalidInput("genome " + rest->Text(0) + ": its bytes hash to " +
                                  Xxh128Hex(bytes));
    }
    Result<int64_t> least = db.QueryInt("SELECT MIN(0, COALESCE(MIN(id), 0)) - 1 FROM genome_rows");
    if (!least.ok()) return least.status();
    Result<int64_t> id = rows.Add(bytes, *least, 0, 0);
    if (!id.ok()) return id.status();
  }
  return Status::Ok();
}

void PackGenomesFunction(sqlite3_context* context, int, sqlite3_value**) {
  auto* db = static_cast<Database*>(sqlite3_user_data(context));
  if (Status s = PackGenomes(*db); !s.ok()) {
    const std::string message = "forage_pack_genomes: " + s.message();
    sqlite3_result_error(context, message.c_str(), -1);
    return;
  }
  sqlite3_result_null(context);
}

Status Register(Database& db, const char* name, int args, int flags, void* data,
                void (*function)(sqlite3_context*, int, sqlite3_value**)) {
  if (sqlite3_create_function_v2(db.handle(), name, args, SQLITE_UTF8 | flags, data, function,
                                 nullptr, nullptr, nullptr) != SQLITE_OK) {
    return db.Error(std::string("registering ") + name);
  }
  return Status::Ok();
}

}  // namespace

Status RegisterLayoutFunctions(Database& db) {
  return Register(db, "forage_unhex", 1, SQLITE_DETERMINISTIC | SQLITE_INNOCUOUS, nullptr, Unhex);
}

Status RegisterMigrationFunctions(Database& db) {
  // Direct-only, so that no view or trigger can run it; it holds `db`, so it is removed again.
  return Register(db, "forage_pack_genomes", 0, SQLITE_DIRECTONLY, &db, PackGenomesFunction);
}

void UnregisterMigrationFunctions(Database& db) {
  sqlite3_create_function_v2(db.handle(), "forage_pack_genomes", 0, SQLITE_UTF8, nullptr, nullptr,
                             nullptr, nullptr, nullptr);
}

}  // namespace forage::store
