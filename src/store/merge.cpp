#include "store/merge.h"

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

#include "engine/evolve/experiment_config.h"
#include "engine/sim/build_fingerprint.h"
#include "engine/util/stop_request.h"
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
  Result<std::string> plugins = One(
      db,
      "SELECT COALESCE(group_concat(name || ' ' || version || ' ' || file_hash, ', '), '') FROM "
      "(SELECT * FROM experiment_plugins WHERE experiment_id = ? ORDER BY name)",
      s.experiment);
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
Status CheckWhole(Shard& s) {
  size_t count = 0;
  std::string first;
  std::vector<StoreCheck> checks = CheckStore(*s.store);
  Result<std::vector<RunInfo>> runs = s.store->Runs();
  if (!runs.ok()) return runs.status();
  for (const RunInfo& run : *runs) {
    for (StoreCheck& c : CheckRun(*s.store, run)) checks.push_back(std::move(c));
  }
  for (const StoreCheck& check : checks) {
    for (const std::string& problem : check.problems) {
      if (count++ == 0) first = check.name + ": " + problem;
    }
  }
  if (count == 0) return Status::Ok();
  return Status::InvalidInput(s.path + ": verify finds " + std::to_string(count) +
                              " problem(s) in this shard (first: " + first +
                              "); nothing was merged. 'forage verify --db " + s.path +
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

// Opens every shard to read, refusing the output itself, a file given twice and a shard that
// is not whole; sorted by shard index.
Result<std::vector<Shard>> OpenShards(const LineageStore& out,
                                      const std::vector<std::string>& paths) {
  const std::optional<FileIdentity> out_file = IdentityOf(out.path());
  std::vector<Shard> shards;
  for (const std::string& path : paths) {
    const std::optional<FileIdentity> id = IdentityOf(path);
    if (id && out_file && *id == *out_file) {
      return Status::InvalidInput(path + ": is the output store itself; merge into another file");
    }
    for (const Shard& seen : shards) {
      if (id && IdentityOf(seen.path) == id) {
        return Status::InvalidInput(path + ": is given twice (also as " + seen.path + ")");
      }
    }
    Result<std::unique_ptr<LineageStore>> store =
        LineageStore::Open(path, LineageStore::Mode::kRead);
    if (!store.ok()) return store.status();
    Shard s;
    s.path = path;
    s.store = std::move(store).value();
    if (Status st = Describe(s); !st.ok()) return st;
    if (Status st = CheckWhole(s); !st.ok()) return st;
    shards.push_back(std::move(s));
  }
  std::sort(shards.begin(), shards.end(),
            [](const Shard& a, const Shard& b) { return a.of.index < b.of.index; });
  return shards;
}

// The shards are all of one experiment (config, description, engine, build, plugins), each
// given once, each finished, none missing.
Status CheckShardsAgree(const std::vector<Shard>& shards) {
  const Shard& first = shards.front();
  const std::string first_build = BuildOnly(first.build);
  for (size_t i = 0; i < shards.size(); ++i) {
    const Shard& s = shards[i];
    const auto differ = [&](const std::string& what, const std::string& a, const std::string& b) {
      return Status::InvalidInput(s.path + ": " + what + " " + b + " differs from " + first.path +
                                  "'s " + a + "; shards of one experiment share it");
    };
    if (s.of.count != first.of.count) {
      return Status::InvalidInput(s.path + ": is shard " + std::to_string(s.of.index) + "/" +
                                  std::to_string(s.of.count) + ", " + first.path + " shard " +
                                  std::to_string(first.of.index) + "/" +
                                  std::to_string(first.of.count));
    }
    if (i > 0 && s.of.index == shards[i - 1].of.index) {
      return Status::InvalidInput(s.path + ": shard " + std::to_string(s.of.index) + "/" +
                                  std::to_string(s.of.count) + " is given twice (also " +
                                  shards[i - 1].path + ")");
    }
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
  for (uint32_t index = 0; index < first.of.count; ++index) {
    bool present = false;
    for (const Shard& s : shards) present = present || s.of.index == index;
    if (!present) {
      return Status::InvalidInput("merge: shard " + std::to_string(index) + "/" +
                                  std::to_string(first.of.count) + " is missing");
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
    for (int64_t e = 1; e < first.experiment; ++e) {
      Result<std::string> theirs = One(from, "SELECT config_hash FROM experiments WHERE id = ?", e);
      Result<std::string> ours = One(to, "SELECT config_hash FROM experiments WHERE id = ?", e);
      if (!theirs.ok()) return theirs.status();
      if (!ours.ok()) return ours.status();
      if (*theirs != *ours) {
        return Status::InvalidInput(s.path + ": experiment " + std::to_string(e) +
                                    " before the sharded one differs from " + out.path() + "'s");
      }
    }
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
      const int64_t r = run.id;
      if (StopRequested() != 0) return Interrupted();
      if (Status st = CopyGenomes(from, s.store->compact(), to, r); !st.ok()) return st;
      if (Status st = CopyMerged(from, to, Merge::kWithRun, r); !st.ok()) return st;
      ++report.runs;
      Result<int64_t> n =
          from.QueryInt("SELECT COUNT(*) FROM organisms WHERE run_id = " + std::to_string(r));
      if (!n.ok()) return n.status();
      report.organisms += static_cast<uint64_t>(*n);
    }
    // How each shard was made stays on record, renumbered after the output's own rows.
    Result<int64_t> offset = to.QueryInt("SELECT COALESCE(MAX(id), 0) FROM executions");
    if (!offset.ok()) return offset.status();
    // id and execution, the start row's id, both move past the output's own rows.
    if (Status st = CopyRows(from, to, "executions", "id >= ? ORDER BY id", 0, false, 2, *offset);
        !st.ok())
      return st;
  }
  if (StopRequested() != 0) return Interrupted();
  ExecutionStart merge = execution;
  merge.experiment_id = first.experiment;
  Result<int64_t> e = InsertExecutionStart(to, merge);
  if (!e.ok()) return e.status();
  if (Status s = txn->Commit(); !s.ok()) return s;
  if (Status s = EndExecution(out, *e, 0, 0.0, "completed"); !s.ok()) return s;
  return report;
}

}  // namespace

Result<MergeReport> MergeShards(LineageStore& out, const std::vector<std::string>& paths,
                                const ExecutionStart& execution) {
  if (paths.empty()) return Status::InvalidInput("merge: no shard given");
  Result<std::vector<Shard>> shards = OpenShards(out, paths);
  if (!shards.ok()) return shards.status();
  if (Status s = CheckShardsAgree(*shards); !s.ok()) return s;
  if (StopRequested() != 0) return Interrupted();
  if (Status s = CheckOutputMatches(out, *shards); !s.ok()) return s;
  return CopyShards(out, *shards, execution);
}

}  // namespace forage::store
