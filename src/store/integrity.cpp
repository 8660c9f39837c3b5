#include "store/integrity.h"

#include "engine/world/world_config.h"
#include "store/world_store.h"

#include <exception>
#include <functional>
#include <map>

#include "engine/genome/genome_codec.h"
#include "engine/util/hex.h"
#include "store/genome_rows.h"
#include "store/migrations.h"
#include "store/seals.h"
#include "store/store_access.h"
#include "store/store_queries.h"

namespace forage::store {
namespace {

using Problems = std::vector<std::string>;

Status IntegrityCheck(Database& db, Problems& problems) {
  Result<Table> integrity = Collect(db, "PRAGMA integrity_check", {});
  if (!integrity.ok()) return integrity.status();
  for (const Row& row : integrity->rows) {
    const std::string line = Show(row[0]);
    if (line != "'ok'")
      problems.push_back("SQLite integrity check: " + std::get<std::string>(row[0]));
  }
  return Status::Ok();
}

// Objects as (type name) -> sql, without SQLite's own.
Result<std::map<std::string, std::string>> SchemaOf(Database& db) {
  Result<Table> t = Collect(db,
                            "SELECT type || ' ' || name, COALESCE(sql, '') FROM sqlite_master "
                            "WHERE name NOT LIKE 'sqlite_%' ORDER BY 1",
                            {});
  if (!t.ok()) return t.status();
  std::map<std::string, std::string> objects;
  for (const Row& row : t->rows) {
    objects[std::get<std::string>(row[0])] = std::get<std::string>(row[1]);
  }
  return objects;
}

// Every foreign key of every table, with the offending row named by its primary key.
Status ReferenceCheck(Database& db, Problems& problems) {
  Result<Table> tables = Collect(
      db,
      "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY 1",
      {});
  if (!tables.ok()) return tables.status();
  for (const Row& t : tables->rows) {
    const std::string table = std::get<std::string>(t[0]);
    Result<Table> info = Collect(db, "SELECT name, pk FROM pragma_table_info('" + table + "')", {});
    if (!info.ok()) return info.status();
    std::map<int64_t, std::string> key_columns;
    for (const Row& c : info->rows) {
      if (std::get<int64_t>(c[1]) > 0)
        key_columns[std::get<int64_t>(c[1])] = std::get<std::string>(c[0]);
    }
    std::string keyed;
    for (const auto& [n, column] : key_columns) {
      keyed += (keyed.empty() ? "" : " || ', ' || ") +
               ("'" + column + " ' || quote(c.\"" + column + "\")");
    }
    if (keyed.empty()) keyed = "'rowid ' || c.rowid";
    Result<Table> fks =
        Collect(db,
                "SELECT id, \"table\", \"from\", \"to\" FROM pragma_foreign_key_list('" + table +
                    "') ORDER BY id, seq",
                {});
    if (!fks.ok()) return fks.status();
    std::map<int64_t, std::vector<Row>> by_id;
    for (const Row& fk : fks->rows) by_id[std::get<int64_t>(fk[0])].push_back(fk);
    for (const auto& [id, parts] : by_id) {
      const std::string parent = std::get<std::string>(parts[0][1]);
      std::string present, match, shown;
      for (const Row& part : parts) {
        const std::string from = std::get<std::string>(part[2]);
        const std::string to =
            std::holds_alternative<std::string>(part[3]) ? std::get<std::string>(part[3]) : from;
        present += (present.empty() ? "" : " AND ") + ("c.\"" + from + "\" IS NOT NULL");
        match += (match.empty() ? "" : " AND ") + ("p.\"" + to + "\" = c.\"" + from + "\"");
        shown += (shown.empty() ? "" : " || ', ' || ") +
                 ("'" + from + " ' || quote(c.\"" + from + "\")");
      }
      Result<Table> orphans = Collect(
          db,
          "SELECT " + keyed + ", " + shown + " FROM \"" + table + "\" c WHERE " + present +
              " AND NOT EXISTS (SELECT 1 FROM \"" + parent + "\" p WHERE " + match + ") LIMIT 100",
          {});
      if (!orphans.ok()) return orphans.status();
      for (const Row& o : orphans->rows) {
        problems.push_back(table + " row (" + std::get<std::string>(o[0]) +
                           "): " + std::get<std::string>(o[1]) + " refers to no row of " + parent);
      }
    }
  }
  return Status::Ok();
}

Status GenomeCheck(Database& db, Problems& problems, size_t& count) {
  // Genomes may name a plugin's controller: checking that they decode needs no plugin.
  UnknownControllersAllowed reading;
  Result<int64_t> version = db.QueryInt("PRAGMA user_version");
  if (!version.ok()) return version.status();
  if (*version >= kCompactLayoutVersion) {
    // Every frame unpacked against its references, every result checked against its hash.
    GenomeRows rows(db);
    Result<Statement> ids = db.Prepare("SELECT id, lower(hex(hash)) FROM genome_rows ORDER BY id");
    if (!ids.ok()) return ids.status();
    for (;;) {
      Result<bool> row = ids->Step();
      if (!row.ok()) return row.status();
      if (!*row) break;
      ++count;
      const std::string name =
          "genome " + std::to_string(ids->Int(0)) + " (hash " + ids->Text(1) + ")";
      Result<std::string> bytes = rows.Bytes(ids->Int(0));
      if (!bytes.ok()) {
        problems.push_back(name + ": " + bytes.status().message());
        continue;
      }
      Result<Genome> g = DecodeBinary(*bytes, name);
      if (!g.ok()) problems.push_back(name + ": the bytes do not decode: " + g.status().message());
    }
    return Status::Ok();
  }
  Result<Statement> genomes = db.Prepare("SELECT hash, bytes FROM genomes ORDER BY hash");
  if (!genomes.ok()) return genomes.status();
  for (;;) {
    Result<bool> row = genomes->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    ++count;
    const std::string hash = genomes->Text(0);
    Result<Genome> g = DecodeBinary(genomes->Blob(1), "genome " + hash);
    if (!g.ok()) {
      problems.push_back("genomes row hash " + hash +
                         ": the bytes do not decode: " + g.status().message());
    } else if (ContentHash(*g) != hash) {
      problems.push_back("genomes row hash " + hash + ": the bytes hash to " + ContentHash(*g));
    }
  }
  return Status::Ok();
}

Status ExperimentTextCheck(Database& db, Problems& problems) {
  Result<Statement> s = db.Prepare(
      "SELECT id, config_text, config_hash, description_text, description_hash FROM experiments "
      "ORDER BY id");
  if (!s.ok()) return s.status();
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    const std::string where = "experiments row id " + std::to_string(s->Int(0));
    if (Xxh128Hex(s->Text(1)) != s->Text(2))
      problems.push_back(where + ": config_text does not match its config_hash " + s->Text(2));
    if (Xxh128Hex(s->Text(3)) != s->Text(4))
      problems.push_back(where + ": description_text does not match its description_hash " +
                         s->Text(4));
    // A world's experiment holds a world config (its first section is [world]).
    const std::string text = s->Text(1);
    const bool world = text.rfind("[world]", 0) == 0;
    const Status parsed = world ? ParseWorldConfig(text, where + " config_text").status()
                                : ParseExperimentConfig(text, where + " config_text").status();
    if (!parsed.ok())
      problems.push_back(where + ": its config does not parse: " + parsed.message());
  }
  return Status::Ok();
}

Status RecordSealCheck(Database& db, Problems& problems, size_t& count) {
  for (const RecordKind& kind : RecordKinds()) {
    Result<bool> exists = TableExists(db, kind.table);
    if (!exists.ok()) return exists.status();
    if (!*exists) continue;
    Result<Table> keys = Collect(db,
                                 "SELECT t." + kind.key + ", s.digest FROM " + kind.table +
                                     " t LEFT JOIN record_seals s ON s.table_name = '" +
                                     kind.table + "' AND s.row_key = t." + kind.key + " ORDER BY 1",
                                 {});
    if (!keys.ok()) return keys.status();
    for (const Row& row : keys->rows) {
      ++count;
      const int64_t key = std::get<int64_t>(row[0]);
      const std::string where = kind.table + " row " + kind.key + " " + std::to_string(key);
      if (std::holds_alternative<std::monostate>(row[1])) {
        problems.push_back(where + ": no seal (written outside forage, or its seal was deleted)");
        continue;
      }
      Result<std::string> digest = RecordDigest(db, kind, key);
      if (!digest.ok()) return digest.status();
      if (*digest != std::get<std::string>(row[1]))
        problems.push_back(
            where + (kind.parts.empty() ? ": the stored row differs" : ": the stored rows differ") +
            " from what was sealed");
    }
    Result<Table> orphans = Collect(db,
                                    "SELECT row_key FROM record_seals WHERE table_name = '" +
                                        kind.table + "' AND row_key NOT IN (SELECT " + kind.key +
                                        " FROM " + kind.table + ") ORDER BY 1",
                                    {});
    if (!orphans.ok()) return orphans.status();
    for (const Row& row : orphans->rows) {
      problems.push_back("record_seals row (" + kind.table + ", " + Show(row[0]) +
                         "): sealed, but " + kind.table + " has no such row (it was deleted)");
    }
  }
  return Status::Ok();
}

Status RunInvariants(LineageStore& store, const RunInfo& run, Problems& problems) {
  Database& db = StoreAccess::Db(store);
  const std::string name = "run " + std::to_string(run.id);
  Result<Table> gens = Collect(
      db, "SELECT generation FROM generations WHERE run_id = ? ORDER BY generation", {run.id});
  if (!gens.ok()) return gens.status();
  for (size_t i = 0; i < gens->rows.size(); ++i) {
    if (std::get<int64_t>(gens->rows[i][0]) != static_cast<int64_t>(i)) {
      problems.push_back(name + ": generation " + std::to_string(i) +
                         " is missing (next stored: " + Show(gens->rows[i][0]) + ")");
      break;
    }
  }
  Result<ExperimentConfig> config = store.StoredExperimentConfig(run.experiment_id);
  if (!config.ok()) {
    problems.push_back(name +
                       ": its experiment's config does not parse: " + config.status().message());
    return Status::Ok();
  }
  if (run.ended && run.last_generation + 1 != config->generations) {
    problems.push_back(name + ": ended after " + std::to_string(run.last_generation + 1) +
                       " generation(s), the config says " + std::to_string(config->generations));
  }
  Result<Table> sizes =
      Collect(db,
              "SELECT g.generation, (SELECT COUNT(*) FROM population p WHERE p.run_id = "
              "g.run_id AND p.generation = g.generation) FROM generations g WHERE "
              "g.run_id = ? ORDER BY 1",
              {run.id});
  if (!sizes.ok()) return sizes.status();
  for (const Row& row : sizes->rows) {
    if (std::get<int64_t>(row[1]) != config->population) {
      problems.push_back(name + ", generation " + Show(row[0]) + ": population has " +
                         Show(row[1]) + " slot(s), the config says " +
                         std::to_string(config->population));
    }
  }
  if (config->invalid == InvalidPolicy::kRedraw) {
    // docs/protocol.md section 2: an invalid birth is drawn again, never a member.
    Result<Table> invalid =
        Collect(db,
                "SELECT p.generation, p.slot, p.organism_id FROM population p JOIN evaluations e "
                "ON e.run_id = p.run_id AND e.generation = p.generation AND e.organism_id = "
                "p.organism_id WHERE p.run_id = ? AND e.valid = 0 ORDER BY 1, 2",
                {run.id});
    if (!invalid.ok()) return invalid.status();
    for (const Row& row : invalid->rows) {
      problems.push_back(name + ", generation " + Show(row[0]) + ", slot " + Show(row[1]) +
                         ": organism " + Show(row[2]) +
                         " is invalid, but this experiment draws invalid births again");
    }
    Result<Table> late = Collect(db,
                                 "SELECT r.generation, r.slot, r.attempt, o.id FROM rejected_draws "
                                 "r JOIN organisms o ON o.run_id = r.run_id AND "
                                 "o.birth_generation = r.generation AND o.birth_slot = r.slot "
                                 "WHERE r.run_id = ? AND (o.rng_slot >> 32) <= r.attempt",
                                 {run.id});
    if (!late.ok()) return late.status();
    for (const Row& row : late->rows) {
      problems.push_back(name + ", generation " + Show(row[0]) + ", slot " + Show(row[1]) +
                         ": rejected draw " + Show(row[2]) + " is not before organism " +
                         Show(row[3]) + ", the draw that filled the slot");
    }
  }
  Result<Table> unborn = Collect(db,
                                 "SELECT o.id, o.birth_generation, o.birth_slot FROM organisms o "
                                 "WHERE o.run_id = ? AND NOT EXISTS "
                                 "(SELECT 1 FROM population p WHERE p.run_id = o.run_id AND "
                                 "p.generation = o.birth_generation "
                                 "AND p.slot = o.birth_slot AND p.organism_id = o.id)",
                                 {run.id});
  if (!unborn.ok()) return unborn.status();
  for (const Row& row : unborn->rows) {
    problems.push_back("organisms row id " + Show(row[0]) +
                       ": not in the population of its birth generation " + Show(row[1]) +
                       " at slot " + Show(row[2]));
  }
  Result<Table> strangers =
      Collect(db,
              "SELECT p.generation, p.slot, p.organism_id FROM population p LEFT JOIN "
              "organisms o ON o.id = p.organism_id WHERE p.run_id = ? AND (o.id IS "
              "NULL OR o.run_id <> p.run_id OR o.birth_generation > p.generation)",
              {run.id});
  if (!strangers.ok()) return strangers.status();
  for (const Row& row : strangers->rows) {
    problems.push_back(name + ", generation " + Show(row[0]) + ", slot " + Show(row[1]) +
                       ": organism " + Show(row[2]) +
                       " was not born in this run before this generation");
  }
  return Status::Ok();
}

// Each table's column names in order: the layout migrate checks before converting.
Result<std::map<std::string, std::string>> ColumnsByTable(Database& db) {
  Result<Table> t = Collect(db,
                            "SELECT m.name, group_concat(c.name, ', ') FROM sqlite_master m, "
                            "pragma_table_info(m.name) c WHERE m.type = 'table' AND m.name NOT "
                            "LIKE 'sqlite_%' GROUP BY m.name ORDER BY m.name",
                            {});
  if (!t.ok()) return t.status();
  std::map<std::string, std::string> columns;
  for (const Row& row : t->rows) {
    columns[std::get<std::string>(row[0])] = std::get<std::string>(row[1]);
  }
  return columns;
}

// An empty in-memory database with the schema this forage's migrations make at `db`'s version.
Result<Database> ReferenceFor(Database& db) {
  Result<Database> fresh = Database::Open(":memory:", Database::Access::kReadWriteCreate);
  if (!fresh.ok()) return fresh.status();
  Result<int64_t> version = db.QueryInt("PRAGMA user_version");
  if (!version.ok()) return version.status();
  if (Status s = Migrate(*fresh, static_cast<int>(*version)); !s.ok()) return s;
  return fresh;
}

}  // namespace

// Tampering usually starts by dropping an append-only trigger: the schema must be exactly
// what this forage's migrations make.
Status SchemaCheck(Database& db, Problems& problems) {
  Result<Database> fresh = ReferenceFor(db);
  if (!fresh.ok()) return fresh.status();
  Result<std::map<std::string, std::string>> expected = SchemaOf(*fresh);
  if (!expected.ok()) return expected.status();
  Result<std::map<std::string, std::string>> actual = SchemaOf(db);
  if (!actual.ok()) return actual.status();
  for (const auto& [object, sql] : *expected) {
    auto found = actual->find(object);
    if (found == actual->end()) {
      problems.push_back("schema: " + object + " is missing");
    } else if (found->second != sql) {
      problems.push_back("schema: " + object + " differs from this forage's definition");
    }
  }
  for (const auto& [object, sql] : *actual) {
    if (expected->count(object) == 0) problems.push_back("schema: " + object + " is not forage's");
  }
  return Status::Ok();
}

Status TableLayoutCheck(Database& db, Problems& problems) {
  Result<Database> fresh = ReferenceFor(db);
  if (!fresh.ok()) return fresh.status();
  Result<std::map<std::string, std::string>> expected = ColumnsByTable(*fresh);
  if (!expected.ok()) return expected.status();
  Result<std::map<std::string, std::string>> actual = ColumnsByTable(db);
  if (!actual.ok()) return actual.status();
  for (const auto& [table, columns] : *expected) {
    auto found = actual->find(table);
    if (found == actual->end()) {
      problems.push_back("table " + table + " is missing");
    } else if (found->second != columns) {
      problems.push_back("table " + table + " has columns (" + found->second + "), expected (" +
                         columns + ")");
    }
  }
  return Status::Ok();
}

StoreCheck RunCheck(const std::string& name,
                    const std::function<Status(std::vector<std::string>&)>& check) {
  StoreCheck c{name, {}};
  try {
    if (Status s = check(c.problems); !s.ok())
      c.problems.push_back("the check could not run: " + s.message());
  } catch (const std::exception& e) {
    // A tampered column can hold a value of the wrong type (text in an integer column).
    c.problems.push_back(std::string("the check could not run: a value of an unexpected type (") +
                         e.what() + ")");
  }
  return c;
}

std::vector<StoreCheck> CheckStore(LineageStore& store) {
  Database& db = StoreAccess::Db(store);
  std::vector<StoreCheck> checks;
  size_t genomes = 0, records = 0;
  checks.push_back(
      RunCheck("SQLite integrity check", [&](Problems& p) { return IntegrityCheck(db, p); }));
  checks.push_back(RunCheck("schema is this forage's (tables, views, triggers)",
                            [&](Problems& p) { return SchemaCheck(db, p); }));
  checks.push_back(
      RunCheck("every reference resolves", [&](Problems& p) { return ReferenceCheck(db, p); }));
  checks.push_back(RunCheck("genomes match their hashes",
                            [&](Problems& p) { return GenomeCheck(db, p, genomes); }));
  checks.back().name = std::to_string(genomes) + " genome(s) match their hashes";
  checks.push_back(RunCheck("experiments' config and description match their hashes",
                            [&](Problems& p) { return ExperimentTextCheck(db, p); }));
  checks.push_back(RunCheck("records match their seals",
                            [&](Problems& p) { return RecordSealCheck(db, p, records); }));
  checks.back().name =
      std::to_string(records) +
      " record(s) (experiments, runs, key organisms, maps, profiles) match their seals";
  return checks;
}

Status WorldInvariants(LineageStore& store, const WorldRecord& world, Problems& problems) {
  const std::string name = "world " + std::to_string(world.run_id);
  Database& db = StoreAccess::Db(store);
  Result<Table> epochs = Collect(
      db, "SELECT epoch, step, population FROM world_epochs WHERE run_id = ? ORDER BY epoch",
      {world.run_id});
  if (!epochs.ok()) return epochs.status();
  for (size_t i = 0; i < epochs->rows.size(); ++i) {
    const int64_t epoch = std::get<int64_t>(epochs->rows[i][0]);
    const int64_t step = std::get<int64_t>(epochs->rows[i][1]);
    if (epoch != static_cast<int64_t>(i)) {
      problems.push_back(name + ": epoch " + std::to_string(i) + " is missing");
      break;
    }
    if (step != epoch * static_cast<int64_t>(world.epoch_steps))
      problems.push_back(name + ": epoch " + std::to_string(epoch) + " is at step " +
                         std::to_string(step) + ", not " +
                         std::to_string(epoch * static_cast<int64_t>(world.epoch_steps)));
    Result<WorldState> state = StoredWorldState(store, world.run_id, epoch);
    if (!state.ok()) {
      problems.push_back(state.status().message());
    } else if (state->step != static_cast<uint64_t>(step)) {
      problems.push_back(name + ": epoch " + std::to_string(epoch) + "'s state is at step " +
                         std::to_string(state->step) + ", its row says " + std::to_string(step));
    } else if (const int64_t population = std::get<int64_t>(epochs->rows[i][2]);
               population != static_cast<int64_t>(state->organisms.size())) {
      problems.push_back(name + ": epoch " + std::to_string(epoch) + "'s state holds " +
                         std::to_string(state->organisms.size()) + " organism(s), its row says " +
                         std::to_string(population));
    }
  }
  Result<Table> unborn = Collect(db,
                                 "SELECT organism_id FROM world_births b WHERE run_id = ? AND NOT "
                                 "EXISTS (SELECT 1 FROM organism_rows o WHERE o.id = "
                                 "b.organism_id AND o.run_id = b.run_id) ORDER BY 1",
                                 {world.run_id});
  if (!unborn.ok()) return unborn.status();
  for (const Row& row : unborn->rows)
    problems.push_back(name + ": birth of organism " + Show(row[0]) + " without its organism row");
  return Status::Ok();
}

std::vector<StoreCheck> CheckWorld(LineageStore& store, const WorldRecord& world) {
  const std::string name = "world " + std::to_string(world.run_id);
  std::vector<StoreCheck> checks;
  checks.push_back(RunCheck(name + ": contiguous epochs whose states decode and match their hashes",
                            [&](Problems& p) { return WorldInvariants(store, world, p); }));
  const int64_t commits = world.last_epoch + 1;
  checks.push_back(
      RunCheck(name + ": seal chain over " + std::to_string(commits) + " epoch(s)",
               [&](Problems& p) { return CheckSealChain(store, world.run_id, commits, p); }));
  return checks;
}

std::vector<StoreCheck> CheckRun(LineageStore& store, const RunInfo& run) {
  const std::string name = "run " + std::to_string(run.id);
  std::vector<StoreCheck> checks;
  checks.push_back(RunCheck(
      name + ": contiguous generations, full populations, every organism born once in its slot",
      [&](Problems& p) { return RunInvariants(store, run, p); }));
  const int64_t commits = run.last_generation + 1 + (run.ended ? 1 : 0);
  checks.push_back(
      RunCheck(name + ": seal chain over " + std::to_string(commits) + " commit(s)",
               [&](Problems& p) { return CheckSealChain(store, run.id, commits, p); }));
  return checks;
}

}  // namespace forage::store
