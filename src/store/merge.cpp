#include "store/merge.h"

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

#include "engine/evolve/experiment_config.h"
#include "engine/sim/build_fingerprint.h"
#include "engine/util/stop_request.h"
#include "engine/world/world_config.h"
#include "store/file_identity.h"
#include "store/genome_rows.h"
#include "store/integrity.h"
#include "store/store_access.h"
#include "store/table_catalogue.h"
#include "store/world_store.h"

namespace forage::store {
namespace {

struct Shard {
  std::string path;
  std::unique_ptr<LineageStore> store;
  ShardOf of;
  int64_t experiment = 0;
  std::string name, config_hash, description_hash, build, plugins;
  int64_t engine_version = 0;
  uint32_t repeats = 0;
  std::vector<RunInfo> runs;  // of the experiment
};

Result<std::string> One(Database& db, const std::string& sql, int64_t key) {
  Result<Statement> s = db.Prepare(sql);
  if (!s.ok()) return s.status();
  s->Bind(1, key);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  return *row ? s->Text(0) : std::string();
}

// An experiment's plugins as one line: name, version and file hash of each, by name.
Result<std::string> PluginsOf(Database& db, int64_t experiment) {
  return One(db,
             "SELECT COALESCE(group_concat(name || ' ' || version || ' ' || file_hash, ', '), '') "
             "FROM (SELECT * FROM experiment_plugins WHERE experiment_id = ? ORDER BY name)",
             experiment);
}

// The build without the machine it ran on: shards of one build may run on other CPUs.
std::string BuildOnly(const std::string& fingerprint) {
  std::string out;
  for (const FingerprintField& f : ParseFingerprint(fingerprint)) {
    if (f.name == "cpu" || f.name == "glibc") continue;
    out += f.name + " " + f.value + "; ";
  }
  return out;
}

Status Describe(Shard& s) {
  Database& db = StoreAccess::Db(*s.store);
  Result<std::vector<int64_t>> experiments = s.store->ExperimentIds();
  if (!experiments.ok()) return experiments.status();
  std::optional<ShardOf> found;
  for (int64_t e : *experiments) {
    Result<std::optional<ShardOf>> of = ExperimentShard(*s.store, e);
    if (!of.ok()) return of.status();
    if (!*of) continue;
    if (found) {
      return Status::InvalidInput(s.path + ": holds two sharded experiments (" +
                                  std::to_string(s.experiment) + " and " + std::to_string(e) +
                                  "); a shard store holds one");
    }
    found = *of;
    s.experiment = e;
  }
  if (!found) {
    return Status::InvalidInput(s.path +
                                ": is not a shard (no experiment in it was evolved with --shard)");
  }
  Result<std::vector<WorldRecord>> worlds = Worlds(*s.store);
  if (!worlds.ok()) return worlds.status();
  if (!worlds->empty()) {
    return Status::InvalidInput(
        s.path + ": holds world run " + std::to_string(worlds->front().run_id) +
        "; a world is not sharded and merge would drop it: merge the shards first, then run " +
        "the world on the merged store");
  }
  if (s.experiment != experiments->back()) {
    return Status::InvalidInput(s.path + ": experiment " + std::to_string(experiments->back()) +
                                " was added after the sharded one; a shard store ends with it");
  }
  s.of = *found;
  const auto text = [&](const char* column) {
    return One(db, std::string("SELECT ") + column + " FROM experiments WHERE id = ?",
               s.experiment);
  };
  for (auto [field, column] : {std::pair{&s.name, "name"},
                               {&s.config_hash, "config_hash"},
                               {&s.description_hash, "description_hash"},
                               {&s.build, "build"}}) {
    Result<std::string> v = text(column);
    if (!v.ok()) return v.status();
    *field = *v;
  }
  Result<std::string> engine = text("CAST(engine_version AS TEXT)");
  if (!engine.ok()) return engine.status();
  s.engine_version = std::stoll(*engine);
  Result<std::string> plugins = PluginsOf(db, s.experiment);
  if (!plugins.ok()) return plugins.status();
  s.plugins = *plugins;
  Result<std::string> config = s.store->ExperimentConfigText(s.experiment);
  if (!config.ok()) return config.status();
  Result<ExperimentConfig> parsed = ParseExperimentConfig(*config, s.path + ": stored config");
  if (!parsed.ok()) return parsed.status();
  s.repeats = parsed->repeats;
  Result<std::vector<RunInfo>> runs = s.store->Runs();
  if (!runs.ok()) return runs.status();
  for (const RunInfo& r : *runs) {
    if (r.experiment_id == s.experiment) s.runs.push_back(r);
  }
  return Status::Ok();
}

// A merged store must verify: a shard whose rows were altered after they were sealed is
// refused before anything of it is copied.
Status CheckWhole(const std::string& path, LineageStore& store) {
  size_t count = 0;
  std::string first;
  std::vector<StoreCheck> checks = CheckStore(store);
  Result<std::vector<RunInfo>> runs = store.Runs();
  if (!runs.ok()) return runs.status();
  for (const RunInfo& run : *runs) {
    for (StoreCheck& c : CheckRun(store, run)) checks.push_back(std::move(c));
  }
  Result<std::vector<WorldRecord>> worlds = Worlds(store);
  if (!worlds.ok()) return worlds.status();
  for (const WorldRecord& world : *worlds) {
    for (StoreCheck& c : CheckWorld(store, world)) checks.push_back(std::move(c));
  }
  for (const StoreCheck& check : checks) {
    for (const std::string& problem : check.problems) {
      if (count++ == 0) first = check.name + ": " + problem;
    }
  }
  if (count == 0) return Status::Ok();
  return Status::InvalidInput(path + ": verify finds " + std::to_string(count) +
                              " problem(s) in this shard (first: " + first +
                              "); nothing was merged. 'forage verify --db " + path +
                              "' lists them");
}

Status CheckFinished(const Shard& s) {
  std::map<uint32_t, const RunInfo*> by_repeat;
  for (const RunInfo& r : s.runs) by_repeat[r.repeat] = &r;
  for (uint32_t repeat = s.of.index; repeat < s.repeats; repeat += s.of.count) {
    auto found = by_repeat.find(repeat);
    if (found == by_repeat.end() || !found->second->ended) {
      const std::string where = found == by_repeat.end()
                                    ? "repeat " + std::to_string(repeat) + " has not begun"
                                    : "repeat " + std::to_string(repeat) + " has " +
                                          std::to_string(found->second->last_generation + 1) +
                                          " of " + std::to_string(found->second->generations) +
                                          " generations";
      return Status::InvalidInput(s.path + ": shard " + std::to_string(s.of.index) + "/" +
                                  std::to_string(s.of.count) + " is unfinished (" + where +
                                  "); run forage resume --db " + s.path + " first");
    }
  }
  return Status::Ok();
}

// Copies the rows `where` (with `key` bound to its ?) finds in `from` into the same table of
// `to`, column for column. OR IGNORE for tables whose rows shards share (genomes); `shift`
// is added to the integer columns 0 .. shifted-1 (renumbered ids).
Status CopyRows(Database& from, Database& to, const std::string& table, const std::string& where,
                int64_t key, bool or_ignore = false, int shifted = 0, int64_t shift = 0) {
  Result<Statement> read = from.Prepare("SELECT * FROM \"" + table + "\" WHERE " + where);
  if (!read.ok()) return read.status();
  read->Bind(1, key);
  std::optional<Statement> write;
  for (;;) {
    Result<bool> row = read->Step();
    if (!row.ok()) return row.status();
    if (!*row) return Status::Ok();
    if (!write) {
      std::string marks;
      for (int c = 0; c < read->ColumnCount(); ++c) marks += c == 0 ? "?" : ", ?";
      Result<Statement> w = to.Prepare(std::string("INSERT ") + (or_ignore ? "OR IGNORE " : "") +
                                       "INTO \"" + table + "\" VALUES (" + marks + ")");
      if (!w.ok()) return w.status();
      write.emplace(std::move(w).value());
    }
    for (int c = 0; c < read->ColumnCount(); ++c) {
      sqlite3_bind_value(write->handle(), c + 1, sqlite3_column_value(read->handle(), c));
    }
    for (int c = 0; c < shifted; ++c) write->Bind(c + 1, read->Int(c) + shift);
    if (Status s = write->Run(); !s.ok()) return s.WithContext("copying " + table);
  }
}

// The genomes of run `run`'s organisms, unpacked from `from` (either layout) and stored in
// `to` generation by generation, as the writer stores them.
Status CopyGenomes(Database& from, bool from_compact, Database& to, int64_t run) {
  GenomeRows source(from), target(to);
  BirthGenomeBatcher genomes(target, true);
  Result<Statement> s = from.Prepare(
      "SELECT id, parent1, parent2, birth_generation FROM organisms WHERE run_id = ? ORDER BY id");
  if (!s.ok()) return s.status();
  s->Bind(1, run);
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    const int64_t organism = s->Int(0);
    Result<std::string> bytes = OrganismGenomeBytes(from, source, organism, from_compact);
    if (!bytes.ok()) return bytes.status().WithContext("copying genomes");
    if (Status st = genomes.Add(run, s->Int(3), organism, s->IsNull(1) ? 0 : s->Int(1),
                                s->IsNull(2) ? 0 : s->Int(2), std::move(bytes).value());
        !st.ok())
      return st.WithContext("copying genomes");
  }
  return genomes.Finish().WithContext("copying genomes");
}

Status Interrupted() {
  return Status::Interrupted("nothing was merged: the merge is one transaction, and it was undone");
}

// Copies the rows of every table the catalogue merges `how` (with the experiment or with a run)
// that belong to `key`, in catalogue order (parents first), each record's seal after it.
Status CopyMerged(Database& from, Database& to, Merge how, int64_t key) {
  for (const StoredTable& table : Catalogue()) {
    if (table.merge != how) continue;
    const std::string name(table.name);
    if (Status st = CopyRows(from, to, name, std::string(table.merge_rows), key); !st.ok())
      return st;
    if (table.sealing == Sealing::kRecord) {
      if (Status st = CopyRows(from, to, "record_seals",
                               "table_name = '" + name + "' AND row_key = ?", key);
          !st.ok())
        return st;
    }
  }
  return Status::Ok();
}

// Refuses the output itself among the shards, and a file given twice (by any two paths).
Status CheckPaths(const LineageStore& out, const std::vector<std::string>& paths) {
  const std::optional<FileIdentity> out_file = IdentityOf(out.path());
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::optional<FileIdentity> id = IdentityOf(paths[i]);
    if (id && out_file && *id == *out_file) {
      return Status::InvalidInput(paths[i] +
                                  ": is the output store itself; merge into another file");
    }
    for (size_t j = 0; j < i; ++j) {
      if (id && IdentityOf(paths[j]) == id) {
        return Status::InvalidInput(paths[i] + ": is given twice (also as " + paths[j] + ")");
      }
    }
  }
  return Status::Ok();
}

// Opens every shard to read (CheckPaths has refused the output and doubles), refusing one that
// is not whole; sorted by shard index.
Result<std::vector<Shard>> OpenShards(const std::vector<std::string>& paths) {
  std::vector<Shard> shards;
  for (const std::string& path : paths) {
    Result<std::unique_ptr<LineageStore>> store =
        LineageStore::Open(path, LineageStore::Mode::kRead);
    if (!store.ok()) return store.status();
    Shard s;
    s.path = path;
    s.store = std::move(store).value();
    if (Status st = Describe(s); !st.ok()) return st;
    if (Status st = CheckWhole(s.path, *s.store); !st.ok()) return st;
    shards.push_back(std::move(s));
  }
  std::sort(shards.begin(), shards.end(),
            [](const Shard& a, const Shard& b) { return a.of.index < b.of.index; });
  return shards;
}

// N shards of one count, each index once, none missing; `shards` (path, shard) sorted by index.
Status CheckShardIndices(const std::vector<std::pair<std::string, ShardOf>>& shards) {
  const auto& [first_path, first] = shards.front();
  const auto name = [](const ShardOf& of) {
    return std::to_string(of.index) + "/" + std::to_string(of.count);
  };
  for (size_t i = 0; i < shards.size(); ++i) {
    const auto& [path, of] = shards[i];
    if (of.count != first.count) {
      return Status::InvalidInput(path + ": is shard " + name(of) + ", " + first_path + " shard " +
                                  name(first));
    }
    if (i > 0 && of.index == shards[i - 1].second.index) {
      return Status::InvalidInput(path + ": shard " + name(of) + " is given twice (also " +
                                  shards[i - 1].first + ")");
    }
  }
  for (uint32_t index = 0; index < first.count; ++index) {
    bool present = false;
    for (const auto& shard : shards) present = present || shard.second.index == index;
    if (!present) {
      return Status::InvalidInput("merge: shard " + std::to_string(index) + "/" +
                                  std::to_string(first.count) + " is missing");
    }
  }
  return Status::Ok();
}

// The shards are all of one experiment (config, description, engine, build, plugins), each
// given once, each finished, none missing.
Status CheckShardsAgree(const std::vector<Shard>& shards) {
  const Shard& first = shards.front();
  std::vector<std::pair<std::string, ShardOf>> indices;
  for (const Shard& s : shards) indices.emplace_back(s.path, s.of);
  if (Status st = CheckShardIndices(indices); !st.ok()) return st;
  const std::string first_build = BuildOnly(first.build);
  for (const Shard& s : shards) {
    const auto differ = [&](const std::string& what, const std::string& a, const std::string& b) {
      return Status::InvalidInput(s.path + ": " + what + " " + b + " differs from " + first.path +
                                  "'s " + a + "; shards of one experiment share it");
    };
    if (s.experiment != first.experiment)
      return differ("experiment id", std::to_string(first.experiment),
                    std::to_string(s.experiment));
    if (s.name != first.name) return differ("experiment", first.name, s.name);
    if (s.config_hash != first.config_hash)
      return differ("config hash", first.config_hash, s.config_hash);
    if (s.description_hash != first.description_hash)
      return differ("description hash", first.description_hash, s.description_hash);
    if (s.engine_version != first.engine_version)
      return differ("engine version", std::to_string(first.engine_version),
                    std::to_string(s.engine_version));
    if (BuildOnly(s.build) != first_build) return differ("build", first.build, s.build);
    if (s.plugins != first.plugins) return differ("plugins", first.plugins, s.plugins);
    if (Status st = CheckFinished(s); !st.ok()) return st;
  }
  return Status::Ok();
}

// The shard at `path` holds the output's experiments before `first` (`what` names it), by
// config hash: it was made from the output, or from a copy of it.
Status SameExperimentsBefore(Database& from, const std::string& path, Database& to,
                             const std::string& out_path, int64_t first, const char* what) {
  for (int64_t e = 1; e < first; ++e) {
    Result<std::string> theirs = One(from, "SELECT config_hash FROM experiments WHERE id = ?", e);
    Result<std::string> ours = One(to, "SELECT config_hash FROM experiments WHERE id = ?", e);
    if (!theirs.ok()) return theirs.status();
    if (!ours.ok()) return ours.status();
    if (*theirs != *ours) {
      return Status::InvalidInput(path + ": experiment " + std::to_string(e) + " before " + what +
                                  " differs from " + out_path + "'s");
    }
  }
  return Status::Ok();
}

// The output must hold exactly what every shard held before its experiment, so that the
// merged experiment numbers as one process would have numbered it.
Status CheckOutputMatches(LineageStore& out, const std::vector<Shard>& shards) {
  const Shard& first = shards.front();
  Database& to = StoreAccess::Db(out);
  Result<int64_t> next_experiment = to.QueryInt("SELECT COALESCE(MAX(id), 0) + 1 FROM experiments");
  if (!next_experiment.ok()) return next_experiment.status();
  if (*next_experiment != first.experiment) {
    return Status::InvalidInput(
        out.path() + ": its next experiment would be " + std::to_string(*next_experiment) +
        ", but the shards' experiment is " + std::to_string(first.experiment) +
        " (merge into the store the shards were made from, or into a new file)");
  }
  for (const Shard& s : shards) {
    Database& from = StoreAccess::Db(*s.store);
    if (Status st = SameExperimentsBefore(from, s.path, to, out.path(), first.experiment,
                                          "the sharded one");
        !st.ok())
      return st;
    for (const char* table : {"runs", "organisms"}) {
      Result<int64_t> theirs =
          from.QueryInt(std::string("SELECT COUNT(*) FROM ") + table +
                        (std::string(table) == "runs"
                             ? " WHERE experiment_id < "
                             : " o JOIN runs r ON r.id = o.run_id WHERE r.experiment_id < ") +
                        std::to_string(first.experiment));
      Result<int64_t> ours = to.QueryInt(std::string("SELECT COUNT(*) FROM ") + table);
      if (!theirs.ok()) return theirs.status();
      if (!ours.ok()) return ours.status();
      if (*theirs != *ours) {
        return Status::InvalidInput(out.path() + ": holds " + std::to_string(*ours) + " " + table +
                                    ", but " + s.path + " held " + std::to_string(*theirs) +
                                    " before its experiment");
      }
    }
  }
  return Status::Ok();
}

// One run's genomes and rows (parents first), counted in `report`.
Status CopyRun(Database& from, bool from_compact, Database& to, int64_t run, MergeReport& report) {
  if (StopRequested() != 0) return Interrupted();
  if (Status st = CopyGenomes(from, from_compact, to, run); !st.ok()) return st;
  if (Status st = CopyMerged(from, to, Merge::kWithRun, run); !st.ok()) return st;
  ++report.runs;
  Result<int64_t> n =
      from.QueryInt("SELECT COUNT(*) FROM organisms WHERE run_id = " + std::to_string(run));
  if (!n.ok()) return n.status();
  report.organisms += static_cast<uint64_t>(*n);
  return Status::Ok();
}

// How a shard was made stays on record, renumbered after the output's own rows.
Status CopyExecutions(Database& from, Database& to) {
  Result<int64_t> offset = to.QueryInt("SELECT COALESCE(MAX(id), 0) FROM executions");
  if (!offset.ok()) return offset.status();
  // id and execution, the start row's id, both move past the output's own rows.
  return CopyRows(from, to, "executions", "id >= ? ORDER BY id", 0, false, 2, *offset);
}

// The merge's own execution, then the commit of everything.
Result<MergeReport> Commit(LineageStore& out, Transaction& txn, const ExecutionStart& execution,
                           const MergeReport& report) {
  if (StopRequested() != 0) return Interrupted();
  ExecutionStart merge = execution;
  merge.experiment_id = report.experiment_id;
  Result<int64_t> e = InsertExecutionStart(StoreAccess::Db(out), merge);
  if (!e.ok()) return e.status();
  if (Status s = txn.Commit(); !s.ok()) return s;
  if (Status s = EndExecution(out, *e, 0, 0.0, "completed"); !s.ok()) return s;
  return report;
}

// Every shard's runs, rows and executions into the output, in one transaction.
Result<MergeReport> CopyShards(LineageStore& out, const std::vector<Shard>& shards,
                               const ExecutionStart& execution) {
  const Shard& first = shards.front();
  Database& to = StoreAccess::Db(out);
  Result<Transaction> txn = Transaction::Begin(to);
  if (!txn.ok()) return txn.status();
  MergeReport report;
  report.experiment_id = first.experiment;
  report.shards = static_cast<uint32_t>(shards.size());
  {
    Database& from = StoreAccess::Db(*first.store);
    if (Status st = CopyMerged(from, to, Merge::kWithExperiment, first.experiment); !st.ok())
      return st;
  }
  for (const Shard& s : shards) {
    Database& from = StoreAccess::Db(*s.store);
    for (const RunInfo& run : s.runs) {
      if (Status st = CopyRun(from, s.store->compact(), to, run.id, report); !st.ok()) return st;
    }
    if (Status st = CopyExecutions(from, to); !st.ok()) return st;
  }
  return Commit(out, *txn, execution, report);
}

// ---- Shards of a world batch (forage world --seeds A-B --shard I/N) ----

// One shard of a world batch: its mark (the executions row its founding wrote) and the batch's
// worlds it holds, by run.
struct WorldShard {
  std::string path;
  std::unique_ptr<LineageStore> store;
  ShardOf of;
  int64_t first_experiment = 0;  // the mark's: its first world's experiment
  std::vector<WorldRecord> worlds;
  std::vector<uint64_t> first_ids;  // each world's first founder
  std::string setting;              // the batch's config with the seed set aside, description,
                                    // engine, build and plugins: the same in every world
};

// The world batch shard a store was made as, if it is one.
Result<std::optional<std::pair<int64_t, ShardOf>>> WorldShardMark(LineageStore& store) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT experiment_id, shard_index, shard_count FROM executions WHERE event = 'start' AND "
      "command = 'world' AND shard_count IS NOT NULL ORDER BY id");
  if (!s.ok()) return s.status();
  std::optional<std::pair<int64_t, ShardOf>> mark;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) return mark;
    if (mark) {
      return Status::InvalidInput(store.path() +
                                  ": holds two world batch shards; a shard store holds one");
    }
    mark = std::make_pair(
        s->Int(0), ShardOf{static_cast<uint32_t>(s->Int(1)), static_cast<uint32_t>(s->Int(2))});
  }
}

// What must be the same in every world of the batch, whatever its seed.
Result<std::string> WorldSetting(Database& db, const WorldRecord& w, const std::string& where) {
  Result<WorldConfig> config = ParseWorldConfig(w.config_text, where + ": stored config");
  if (!config.ok()) return config.status();
  config->seed = 0;
  Result<std::string> engine =
      One(db, "SELECT CAST(engine_version AS TEXT) FROM experiments WHERE id = ?", w.experiment_id);
  if (!engine.ok()) return engine.status();
  Result<std::string> build =
      One(db, "SELECT build FROM experiments WHERE id = ?", w.experiment_id);
  if (!build.ok()) return build.status();
  Result<std::string> plugins = PluginsOf(db, w.experiment_id);
  if (!plugins.ok()) return plugins.status();
  return CanonicalWorldText(*config) + "\n" + w.description_text + "\n" + *engine + "\n" +
         BuildOnly(*build) + "\n" + *plugins;
}

Result<WorldShard> OpenWorldShard(const std::string& path) {
  Result<std::unique_ptr<LineageStore>> store = LineageStore::Open(path, LineageStore::Mode::kRead);
  if (!store.ok()) return store.status();
  WorldShard s;
  s.path = path;
  s.store = std::move(store).value();
  Result<std::optional<std::pair<int64_t, ShardOf>>> mark = WorldShardMark(*s.store);
  if (!mark.ok()) return mark.status();
  if (!*mark) {
    return Status::InvalidInput(path +
                                ": is not a shard of a world batch (forage world --seeds A-B "
                                "--shard I/N makes one)");
  }
  s.first_experiment = (*mark)->first;
  s.of = (*mark)->second;
  if (Status st = CheckWhole(path, *s.store); !st.ok()) return st;
  Result<std::vector<WorldRecord>> worlds = Worlds(*s.store);
  if (!worlds.ok()) return worlds.status();
  Database& db = StoreAccess::Db(*s.store);
  for (const WorldRecord& w : *worlds) {
    if (w.experiment_id < s.first_experiment) continue;  // copied with the store it came from
    if (w.outcome.empty() || w.ended_epoch != w.last_epoch) {
      return Status::InvalidInput(
          path + ": shard " + std::to_string(s.of.index) + "/" + std::to_string(s.of.count) +
          " is unfinished (world " + std::to_string(w.run_id) + " has reached epoch " +
          std::to_string(w.last_epoch) + "); run forage resume --db " + path + " first");
    }
    Result<int64_t> first =
        db.QueryInt("SELECT MIN(organism_id) FROM world_births WHERE step = 0 AND run_id = " +
                    std::to_string(w.run_id));
    if (!first.ok()) return first.status();
    Result<std::string> setting = WorldSetting(db, w, path);
    if (!setting.ok()) return setting.status();
    if (!s.setting.empty() && *setting != s.setting) {
      return Status::InvalidInput(path + ": world " + std::to_string(w.run_id) +
                                  " is set up otherwise than world " +
                                  std::to_string(s.worlds.front().run_id) +
                                  " (config, description, engine, build or plugins); the worlds "
                                  "of a batch differ in their seed alone");
    }
    s.setting = *setting;
    s.worlds.push_back(w);
    s.first_ids.push_back(static_cast<uint64_t>(*first));
  }
  if (s.worlds.empty())
    return Status::InvalidInput(path + ": its world batch shard holds no world");
  return s;
}

// Where the whole batch is numbered from, as shard `s` says: world i's run, experiment, seed
// and first organism id are these + i (+ i x the id block).
struct BatchBases {
  int64_t run = 0, experiment = 0;
  uint64_t seed = 0, organism = 0;
  bool operator==(const BatchBases&) const = default;
};

// Each world of shard s is world i = index + j x count of the batch: numbered from the bases.
Result<BatchBases> ShardBases(const WorldShard& s) {
  BatchBases b;
  const WorldRecord& w0 = s.worlds.front();
  const int64_t i0 = s.of.index;
  b.run = w0.run_id - i0;
  b.experiment = w0.experiment_id - i0;
  b.seed = w0.seed - static_cast<uint64_t>(i0);
  b.organism = s.first_ids.front() - static_cast<uint64_t>(i0) * kWorldIdBlock;
  for (size_t j = 0; j < s.worlds.size(); ++j) {
    const int64_t i = i0 + static_cast<int64_t>(j * s.of.count);
    const WorldRecord& w = s.worlds[j];
    const auto u = static_cast<uint64_t>(i);
    if (w.run_id != b.run + i || w.experiment_id != b.experiment + i || w.seed != b.seed + u ||
        s.first_ids[j] != b.organism + u * kWorldIdBlock) {
      return Status::InvalidInput(s.path + ": world " + std::to_string(w.run_id) +
                                  " is not numbered as world " + std::to_string(i) +
                                  " of its batch (run, experiment, seed or first organism id)");
    }
  }
  return b;
}

// All N shards, once each, of one batch, each with the worlds its index gives it.
Result<BatchBases> CheckWorldShardsAgree(const std::vector<WorldShard>& shards) {
  const WorldShard& first = shards.front();
  std::vector<std::pair<std::string, ShardOf>> indices;
  for (const WorldShard& s : shards) indices.emplace_back(s.path, s.of);
  if (Status st = CheckShardIndices(indices); !st.ok()) return st;
  Result<BatchBases> bases = ShardBases(first);
  if (!bases.ok()) return bases.status();
  size_t total = 0;
  for (const WorldShard& s : shards) {
    total += s.worlds.size();
    if (s.setting != first.setting) {
      return Status::InvalidInput(s.path + ": its worlds are set up otherwise than " + first.path +
                                  "'s (config, description, engine, build or "
                                  "plugins); shards of one batch share them");
    }
    Result<BatchBases> b = ShardBases(s);
    if (!b.ok()) return b.status();
    if (!(*b == *bases)) {
      return Status::InvalidInput(s.path + ": its worlds are numbered as another batch than " +
                                  first.path +
                                  "'s (its first run, experiment, seed or organism "
                                  "id differs)");
    }
  }
  for (const WorldShard& s : shards) {
    const size_t expected = s.of.Of(total);
    if (s.worlds.size() != expected) {
      return Status::InvalidInput(
          s.path + ": shard " + std::to_string(s.of.index) + "/" + std::to_string(s.of.count) +
          " holds " + std::to_string(s.worlds.size()) + " world(s) of a batch of " +
          std::to_string(total) + ", which gives it " + std::to_string(expected));
    }
  }
  return bases;
}

// The output must hold what every shard held before the batch: its next experiment, run and
// organism id are the batch's first.
Status CheckWorldOutputMatches(LineageStore& out, const std::vector<WorldShard>& shards,
                               const BatchBases& bases) {
  Result<int64_t> experiment = out.NextExperimentId();
  Result<int64_t> run = out.NextRunId();
  Result<OrganismId> organism = out.NextOrganismId();
  if (!experiment.ok()) return experiment.status();
  if (!run.ok()) return run.status();
  if (!organism.ok()) return organism.status();
  if (*experiment != bases.experiment || *run != bases.run || organism->value() != bases.organism) {
    return Status::InvalidInput(
        out.path() + ": its next experiment, run and organism would be " +
        std::to_string(*experiment) + ", " + std::to_string(*run) + " and " + organism->text() +
        ", but the batch's first world is numbered " + std::to_string(bases.experiment) + ", " +
        std::to_string(bases.run) + " and " + std::to_string(bases.organism) +
        " (merge into the store the shards were made from, or into a new file)");
  }
  Database& to = StoreAccess::Db(out);
  for (const WorldShard& s : shards) {
    if (Status st = SameExperimentsBefore(StoreAccess::Db(*s.store), s.path, to, out.path(),
                                          bases.experiment, "the batch");
        !st.ok())
      return st;
  }
  return Status::Ok();
}

Result<MergeReport> CopyWorldShards(LineageStore& out, const std::vector<WorldShard>& shards,
                                    const BatchBases& bases, const ExecutionStart& execution) {
  Database& to = StoreAccess::Db(out);
  Result<Transaction> txn = Transaction::Begin(to);
  if (!txn.ok()) return txn.status();
  MergeReport report;
  report.experiment_id = bases.experiment;
  report.shards = static_cast<uint32_t>(shards.size());
  report.worlds = true;
  for (const WorldShard& s : shards) {
    Database& from = StoreAccess::Db(*s.store);
    for (const WorldRecord& w : s.worlds) {
      // Each world is an experiment of its own: its row, then its run's.
      if (Status st = CopyMerged(from, to, Merge::kWithExperiment, w.experiment_id); !st.ok())
        return st;
      if (Status st = CopyRun(from, s.store->compact(), to, w.run_id, report); !st.ok()) return st;
    }
    if (Status st = CopyExecutions(from, to); !st.ok()) return st;
  }
  return Commit(out, *txn, execution, report);
}

Result<MergeReport> MergeWorldShards(LineageStore& out, const std::vector<std::string>& paths,
                                     const ExecutionStart& execution) {
  std::vector<WorldShard> shards;
  for (const std::string& path : paths) {
    Result<WorldShard> s = OpenWorldShard(path);
    if (!s.ok()) return s.status();
    shards.push_back(std::move(s).value());
  }
  std::sort(shards.begin(), shards.end(),
            [](const WorldShard& a, const WorldShard& b) { return a.of.index < b.of.index; });
  Result<BatchBases> bases = CheckWorldShardsAgree(shards);
  if (!bases.ok()) return bases.status();
  if (StopRequested() != 0) return Interrupted();
  if (Status st = CheckWorldOutputMatches(out, shards, *bases); !st.ok()) return st;
  return CopyWorldShards(out, shards, *bases, execution);
}

// Whether the first shard is one of a world batch: the kind of merge.
Result<bool> IsWorldBatchShard(const std::string& path) {
  Result<std::unique_ptr<LineageStore>> store = LineageStore::Open(path, LineageStore::Mode::kRead);
  if (!store.ok()) return store.status();
  Result<std::optional<std::pair<int64_t, ShardOf>>> mark = WorldShardMark(**store);
  if (!mark.ok()) return mark.status();
  return mark->has_value();
}

}  // namespace

Result<MergeReport> MergeShards(LineageStore& out, const std::vector<std::string>& paths,
                                const ExecutionStart& execution) {
  if (paths.empty()) return Status::InvalidInput("merge: no shard given");
  if (Status st = CheckPaths(out, paths); !st.ok()) return st;
  Result<bool> worlds = IsWorldBatchShard(paths.front());
  if (!worlds.ok()) return worlds.status();
  if (*worlds) return MergeWorldShards(out, paths, execution);
  Result<std::vector<Shard>> shards = OpenShards(paths);
  if (!shards.ok()) return shards.status();
  if (Status s = CheckShardsAgree(*shards); !s.ok()) return s;
  if (StopRequested() != 0) return Interrupted();
  if (Status s = CheckOutputMatches(out, *shards); !s.ok()) return s;
  return CopyShards(out, *shards, execution);
}

}  // namespace forage::store
