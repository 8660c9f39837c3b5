#include "store/world_store.h"

#include <algorithm>
#include <map>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "engine/genome/description.h"
#include "engine/world/world_epoch_codec.h"
#include "store/seals.h"
#include "store/store_access.h"
#include "store/store_rows.h"

namespace forage::store {
namespace {

std::string StateHash(const std::string& bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  std::string out(16, '\0');
  for (int i = 0; i < 8; ++i) {
    out[i] = static_cast<char>(h.high64 >> (56 - 8 * i));
    out[8 + i] = static_cast<char>(h.low64 >> (56 - 8 * i));
  }
  return out;
}

// The births as the lineage's: founders are seeded (from the stored organism their group
// clones, when there is one), children clones of their parent with the mutations they drew.
std::vector<Birth> LineageBirths(const std::vector<WorldBirth>& births, uint64_t founders) {
  std::vector<Birth> out;
  for (const WorldBirth& w : births) {
    Birth b;
    b.organism = w.organism;
    b.genome = w.genome;
    b.key = w.key;
    if (w.parent == 0) {
      b.op = Operator::kSeeded;
      b.parent1 = w.seeded_from;
      b.slot = static_cast<uint32_t>(w.key.id0);
    } else {
      b.op = Operator::kClone;
      b.parent1 = w.parent;
      b.slot = static_cast<uint32_t>(founders + w.key.id0);
      b.mutation_events = w.mutations;
    }
    out.push_back(std::move(b));
  }
  return out;
}

Status InsertEvents(Database& db, int64_t run, const WorldEvents& e, double dt) {
  std::vector<TableRows> tables = {ShapeOf("world_births"), ShapeOf("world_deaths"),
                                   ShapeOf("world_items"), ShapeOf("world_absorptions"),
                                   ShapeOf("world_census")};
  for (const WorldBirth& b : e.births) {
    tables[0].rows.push_back({static_cast<int64_t>(b.organism), run, static_cast<int64_t>(b.step),
                              b.place.x, b.place.y, b.place.heading, b.energy});
  }
  for (const WorldDeath& d : e.deaths) {
    tables[1].rows.push_back({static_cast<int64_t>(d.organism), run, static_cast<int64_t>(d.step),
                              d.cause, d.energy, static_cast<int64_t>(d.age_steps)});
  }
  for (const WorldItem& i : e.appearances) {
    tables[2].rows.push_back(
        {run, static_cast<int64_t>(i.id), static_cast<int64_t>(i.appeared_step), i.x, i.y});
  }
  for (const WorldAbsorption& a : e.absorptions) {
    tables[3].rows.push_back({run, static_cast<int64_t>(a.item), static_cast<int64_t>(a.organism),
                              static_cast<int64_t>(a.step), a.energy_after});
  }
  for (const WorldCensus& c : e.censuses) {
    tables[4].rows.push_back(
        {run, static_cast<int64_t>(c.step), static_cast<double>(c.step) * dt,
         static_cast<int64_t>(c.population), c.energy, static_cast<int64_t>(c.counts.births),
         static_cast<int64_t>(c.counts.deaths), static_cast<int64_t>(c.counts.absorptions),
         static_cast<int64_t>(c.items)});
  }
  for (const TableRows& t : tables) {
    if (Status s = InsertRows(db, t); !s.ok()) return s;
  }
  return Status::Ok();
}

constexpr int64_t kEpochIdsPerRun = int64_t{1} << 32;

Status InsertEpoch(Database& db, int64_t run, int64_t epoch, const WorldState& state) {
  const std::string bytes = EncodeWorldState(state);
  const std::string hash = StateHash(bytes);
  // The row's id is the run's and epoch's, not the next free one: worlds committed at once, in
  // any order, store the same rows (stores before numbered them 1, 2, ... as they came).
  Result<Statement> s = db.Prepare(
      "INSERT INTO world_epochs (id, run_id, epoch, step, population, state, state_hash) VALUES "
      "(?, ?, ?, ?, ?, ?, ?)");
  if (!s.ok()) return s.status();
  s->Bind(1, run * kEpochIdsPerRun + epoch)
      .Bind(2, run)
      .Bind(3, epoch)
      .Bind(4, static_cast<int64_t>(state.step))
      .Bind(5, static_cast<int64_t>(state.organisms.size()))
      .BindBlob(6, bytes.data(), bytes.size())
      .BindBlob(7, hash.data(), hash.size());
  return s->Run();
}

Result<double> WorldDt(Database& db, int64_t run) {
  Result<Statement> s = db.Prepare("SELECT dt FROM worlds WHERE run_id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, run);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no world run " + std::to_string(run));
  return s->Real(0);
}

Result<uint64_t> FounderCount(Database& db, int64_t run) {
  Result<Statement> s =
      db.Prepare("SELECT count(*) FROM world_births WHERE run_id = ? AND step = 0");
  if (!s.ok()) return s.status();
  s->Bind(1, run);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  return static_cast<uint64_t>(s->Int(0));
}

}  // namespace

Status CreateWorldRun(LineageStore& store, int64_t run_id, int64_t experiment_id, uint64_t seed,
                      std::optional<int64_t> seed_organism, uint64_t epoch_steps, double dt,
                      uint32_t planned_epochs, const WorldEvents& founders,
                      const WorldState& state) {
  Database& db = StoreAccess::Db(store);
  Result<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  Result<Statement> s = db.Prepare(
      "INSERT INTO runs (id, experiment_id, repeat, seed, seed_organism, generations) VALUES "
      "(?, ?, 0, ?, ?, ?)");
  if (!s.ok()) return s.status();
  s->Bind(1, run_id)
      .Bind(2, experiment_id)
      .Bind(3, static_cast<int64_t>(seed))
      .BindOptional(4, seed_organism)
      .Bind(5, int64_t{planned_epochs});
  if (Status st = s->Run(); !st.ok()) return st;
  Result<Statement> w = db.Prepare("INSERT INTO worlds (run_id, epoch_steps, dt) VALUES (?, ?, ?)");
  if (!w.ok()) return w.status();
  w->Bind(1, run_id).Bind(2, static_cast<int64_t>(epoch_steps)).Bind(3, dt);
  if (Status st = w->Run(); !st.ok()) return st;
  if (Status st = SealRecord(db, "runs", run_id); !st.ok()) return st;
  if (Status st =
          store.AppendBirths(run_id, 0, LineageBirths(founders.births, founders.births.size()));
      !st.ok())
    return st;
  if (Status st = InsertEvents(db, run_id, founders, dt); !st.ok()) return st;
  if (Status st = InsertEpoch(db, run_id, 0, state); !st.ok()) return st;
  if (Status st = WriteSeal(db, run_id, 0); !st.ok()) return st;
  return txn->Commit();
}

Status CreateWorlds(LineageStore& store, const std::vector<WorldFounding>& worlds,
                    const ExecutionStart* shard) {
  Result<Transaction> txn = Transaction::Begin(StoreAccess::Db(store));
  if (!txn.ok()) return txn.status();
  for (const WorldFounding& w : worlds) {
    Result<int64_t> experiment = store.CreateExperiment(
        w.name, w.config_text, w.description_text, w.plugins, nullptr, nullptr, w.experiment_id);
    if (!experiment.ok()) return experiment.status();
    if (Status s = CreateWorldRun(store, w.run_id, *experiment, w.seed, w.seed_organism,
                                  w.epoch_steps, w.dt, w.planned_epochs, w.founders, w.state);
        !s.ok())
      return s;
  }
  if (shard != nullptr && !worlds.empty()) {
    ExecutionStart start = *shard;
    start.experiment_id = worlds.front().experiment_id;
    Result<int64_t> e = InsertExecutionStart(StoreAccess::Db(store), start);
    if (!e.ok()) return e.status();
  }
  return txn->Commit();
}

Result<std::optional<uint64_t>> FirstIdTakenFrom(LineageStore& store, int64_t run_id,
                                                 uint64_t from) {
  Result<Statement> s =
      StoreAccess::Db(store).Prepare("SELECT MIN(id) FROM organisms WHERE id >= ? AND run_id <> ?");
  if (!s.ok()) return s.status();
  s->Bind(1, static_cast<int64_t>(from)).Bind(2, run_id);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row || s->IsNull(0)) return std::optional<uint64_t>();
  return std::optional<uint64_t>(static_cast<uint64_t>(s->Int(0)));
}

Status AppendWorldEpoch(LineageStore& store, int64_t run_id, int64_t epoch,
                        const WorldEvents& events, const WorldState& state,
                        const std::string& end_outcome) {
  Database& db = StoreAccess::Db(store);
  Result<double> dt = WorldDt(db, run_id);
  if (!dt.ok()) return dt.status();
  Result<uint64_t> founders = FounderCount(db, run_id);
  if (!founders.ok()) return founders.status();
  Result<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  if (Status st = store.AppendBirths(run_id, static_cast<uint32_t>(epoch),
                                     LineageBirths(events.births, *founders));
      !st.ok())
    return st;
  if (Status st = InsertEvents(db, run_id, events, *dt); !st.ok()) return st;
  if (Status st = InsertEpoch(db, run_id, epoch, state); !st.ok()) return st;
  if (!end_outcome.empty()) {
    Result<Statement> end =
        db.Prepare("INSERT INTO world_ends (run_id, epoch, outcome) VALUES (?, ?, ?)");
    if (!end.ok()) return end.status();
    end->Bind(1, run_id).Bind(2, epoch).Bind(3, end_outcome);
    if (Status st = end->Run(); !st.ok()) return st;
  }
  if (Status st = WriteSeal(db, run_id, epoch); !st.ok()) return st;
  return txn->Commit();
}

Result<std::vector<WorldRecord>> Worlds(LineageStore& store) {
  std::vector<WorldRecord> out;
  if (!store.has_worlds()) return out;
  Database& db = StoreAccess::Db(store);
  Result<Statement> s = db.Prepare(
      "SELECT w.run_id, r.experiment_id, e.config_text, e.description_text, r.seed_organism, "
      "r.seed, w.epoch_steps, "
      "(SELECT max(epoch) FROM world_epochs p WHERE p.run_id = w.run_id), "
      "(SELECT step FROM world_epochs p WHERE p.run_id = w.run_id ORDER BY epoch DESC LIMIT 1), "
      "(SELECT population FROM world_epochs p WHERE p.run_id = w.run_id ORDER BY epoch DESC "
      "LIMIT 1), "
      "(SELECT max(epoch) FROM world_ends d WHERE d.run_id = w.run_id), "
      "(SELECT outcome FROM world_ends d WHERE d.run_id = w.run_id ORDER BY epoch DESC LIMIT 1) "
      "FROM worlds w JOIN runs r ON r.id = w.run_id JOIN experiments e ON e.id = r.experiment_id "
      "ORDER BY w.run_id");
  if (!s.ok()) return s.status();
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    WorldRecord w;
    w.run_id = s->Int(0);
    w.experiment_id = s->Int(1);
    w.config_text = s->Text(2);
    w.description_text = s->Text(3);
    if (!s->IsNull(4)) w.seed_organism = s->Int(4);
    w.seed = static_cast<uint64_t>(s->Int(5));
    w.epoch_steps = static_cast<uint64_t>(s->Int(6));
    w.last_epoch = s->IsNull(7) ? -1 : s->Int(7);
    w.last_step = s->IsNull(8) ? 0 : static_cast<uint64_t>(s->Int(8));
    w.last_population = s->IsNull(9) ? 0 : static_cast<uint64_t>(s->Int(9));
    w.ended_epoch = s->IsNull(10) ? -1 : s->Int(10);
    w.outcome = s->IsNull(11) ? "" : s->Text(11);
    out.push_back(std::move(w));
  }
  return out;
}

Result<WorldRecord> FindWorld(LineageStore& store, int64_t run_id) {
  Result<std::vector<WorldRecord>> worlds = Worlds(store);
  if (!worlds.ok()) return worlds.status();
  for (WorldRecord& w : *worlds) {
    if (w.run_id == run_id) return std::move(w);
  }
  std::string known;
  for (const WorldRecord& w : *worlds)
    known += (known.empty() ? "" : ", ") + std::to_string(w.run_id);
  return Status::NotFound(
      store.path() + ": no world run " + std::to_string(run_id) +
      (known.empty() ? " (the store holds no world)" : " (its worlds: " + known + ")"));
}

Result<WorldState> StoredWorldState(LineageStore& store, int64_t run_id, int64_t epoch) {
  Database& db = StoreAccess::Db(store);
  Result<Statement> s =
      db.Prepare("SELECT state, state_hash FROM world_epochs WHERE run_id = ? AND epoch = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, run_id).Bind(2, epoch);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  const std::string where =
      store.path() + ": world " + std::to_string(run_id) + ", epoch " + std::to_string(epoch);
  if (!*row) return Status::NotFound(where + ": not stored");
  const std::string bytes = s->Blob(0);
  if (StateHash(bytes) != s->Blob(1))
    return Status::InvalidInput(where + ": the stored state does not match its hash (damaged)");
  Result<WorldState> state = DecodeWorldState(bytes);
  if (!state.ok()) return state.status().WithContext(where);
  for (WorldOrganism& o : state->organisms) {
    Result<Genome> genome = store.OrganismGenome(OrganismId(o.id));
    if (!genome.ok()) return genome.status().WithContext(where);
    o.genome = std::make_shared<const Genome>(std::move(genome).value());
  }
  return state;
}

Result<WorldSetup> StoredWorldSetup(const WorldRecord& world, const std::string& store_path) {
  return WorldSetupFromTexts(world.config_text, world.description_text,
                             store_path + ": world " + std::to_string(world.run_id));
}

Result<std::vector<CensusRow>> WorldCensusRows(LineageStore& store, int64_t run_id) {
  Database& db = StoreAccess::Db(store);
  Result<Statement> s = db.Prepare(
      "SELECT step, seconds, population, energy, births, deaths, absorptions, items FROM "
      "world_census WHERE run_id = ? ORDER BY step");
  if (!s.ok()) return s.status();
  s->Bind(1, run_id);
  std::vector<CensusRow> out;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    CensusRow c;
    c.step = static_cast<uint64_t>(s->Int(0));
    c.seconds = s->Real(1);
    c.population = static_cast<uint64_t>(s->Int(2));
    c.energy = s->Real(3);
    c.births = static_cast<uint64_t>(s->Int(4));
    c.deaths = static_cast<uint64_t>(s->Int(5));
    c.absorptions = static_cast<uint64_t>(s->Int(6));
    c.items = static_cast<uint64_t>(s->Int(7));
    out.push_back(c);
  }
  return out;
}

namespace {

// Each line's living at each of `census`'s steps, from the world's stored births and deaths;
// the first `founders` founders (in id order) are the population's.
Result<std::vector<LineageCensusRow>> LinesAtCensuses(LineageStore& store, int64_t run_id,
                                                      uint32_t founders,
                                                      const std::vector<CensusRow>& census) {
  Database& db = StoreAccess::Db(store);
  // Births in id order: a parent is always born before its child.
  Result<Statement> births = db.Prepare(
      "SELECT b.organism_id, b.step, o.parent1, (SELECT d.step FROM world_deaths d WHERE "
      "d.run_id = b.run_id AND d.organism_id = b.organism_id) FROM world_births b JOIN organisms "
      "o ON o.id = b.organism_id WHERE b.run_id = ? ORDER BY b.organism_id");
  if (!births.ok()) return births.status();
  births->Bind(1, run_id);
  struct Life {
    uint64_t born = 0, died = UINT64_MAX;
    uint8_t line = 0;
  };
  std::map<int64_t, Life> lives;
  uint64_t founders_seen = 0;
  std::vector<std::pair<uint64_t, int>> changes[2];  // (step, +1 born / -1 died) per line
  for (;;) {
    Result<bool> row = births->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    Life life;
    life.born = static_cast<uint64_t>(births->Int(1));
    if (!births->IsNull(3)) life.died = static_cast<uint64_t>(births->Int(3));
    if (life.born == 0) {
      life.line = founders_seen++ < founders ? 0 : 1;
    } else {
      auto parent = lives.find(births->IsNull(2) ? 0 : births->Int(2));
      if (parent == lives.end()) {
        return Status::InvalidInput("world " + std::to_string(run_id) + ": organism " +
                                    std::to_string(births->Int(0)) +
                                    "'s parent was not born in the world");
      }
      life.line = parent->second.line;
    }
    lives[births->Int(0)] = life;
    changes[life.line].push_back({life.born, +1});
    if (life.died != UINT64_MAX) changes[life.line].push_back({life.died, -1});
  }
  std::vector<LineageCensusRow> out;
  for (auto& c : changes) std::sort(c.begin(), c.end());
  size_t next[2] = {0, 0};
  int64_t alive[2] = {0, 0};
  for (const CensusRow& row : census) {
    LineageCensusRow r;
    r.step = row.step;
    r.seconds = row.seconds;
    // A census at step s counts the births and deaths of step s (it comes last in a step).
    for (int line = 0; line < 2; ++line) {
      while (next[line] < changes[line].size() && changes[line][next[line]].first <= row.step)
        alive[line] += changes[line][next[line]++].second;
      r.alive[line] = static_cast<uint64_t>(alive[line]);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

Result<std::vector<LineageCensusRow>> WorldLineageCensus(LineageStore& store,
                                                         const WorldRecord& world) {
  Result<WorldCensusView> view = ReadWorldCensus(store, world);
  if (!view.ok()) return view.status();
  if (view->has_rival()) return std::move(view->lines);
  return LinesAtCensuses(store, world.run_id, view->config.founders, view->rows);
}

Result<WorldCensusView> ReadWorldCensus(LineageStore& store, const WorldRecord& world) {
  WorldCensusView view;
  Result<WorldConfig> config = ParseWorldConfig(world.config_text, "stored world config");
  if (!config.ok()) return config.status();
  view.config = std::move(config).value();
  Result<std::vector<CensusRow>> rows = WorldCensusRows(store, world.run_id);
  if (!rows.ok()) return rows.status();
  view.rows = std::move(rows).value();
  if (view.has_rival()) {
    Result<std::vector<LineageCensusRow>> lines =
        LinesAtCensuses(store, world.run_id, view.config.founders, view.rows);
    if (!lines.ok()) return lines.status();
    view.lines = std::move(lines).value();
  }
  return view;
}

Table WorldCensusView::ToTable() const {
  Table t;
  t.columns = {"seconds", "population", "energy", "births", "deaths", "absorptions", "items"};
  if (has_rival())
    t.columns.insert(t.columns.end(), {"population_line", "rival_line", "rival_share"});
  for (size_t i = 0; i < rows.size(); ++i) {
    const CensusRow& r = rows[i];
    t.rows.push_back({r.seconds, static_cast<int64_t>(r.population), r.energy,
                      static_cast<int64_t>(r.births), static_cast<int64_t>(r.deaths),
                      static_cast<int64_t>(r.absorptions), static_cast<int64_t>(r.items)});
    if (has_rival() && i < lines.size()) {
      const std::array<uint64_t, 2>& a = lines[i].alive;
      const uint64_t total = a[0] + a[1];
      t.rows.back().push_back(static_cast<int64_t>(a[0]));
      t.rows.back().push_back(static_cast<int64_t>(a[1]));
      t.rows.back().push_back(total == 0 ? Value() : Value(double(a[1]) / double(total)));
    }
  }
  return t;
}

Result<WorldEvents> StoredWorldEvents(LineageStore& store, int64_t run_id, uint64_t from,
                                      uint64_t to) {
  Database& db = StoreAccess::Db(store);
  WorldEvents e;
  auto query = [&](const std::string& sql, auto&& take) -> Status {
    Result<Statement> s = db.Prepare(sql);
    if (!s.ok()) return s.status();
    s->Bind(1, run_id).Bind(2, static_cast<int64_t>(from)).Bind(3, static_cast<int64_t>(to));
    for (;;) {
      Result<bool> row = s->Step();
      if (!row.ok()) return row.status();
      if (!*row) return Status::Ok();
      take(*s);
    }
  };
  if (Status st = query(
          "SELECT organism_id, step, cause, energy, age_steps FROM world_deaths WHERE run_id = ? "
          "AND step BETWEEN ? AND ? ORDER BY step, organism_id",
          [&](Statement& s) {
            e.deaths.push_back({static_cast<uint64_t>(s.Int(0)), static_cast<uint64_t>(s.Int(1)),
                                s.Text(2), s.Real(3), static_cast<uint64_t>(s.Int(4))});
          });
      !st.ok())
    return st;
  if (Status st = query(
          "SELECT item, organism_id, step, energy_after FROM world_absorptions WHERE run_id = ? "
          // The order they happened in: organisms in id order, each eating items in number
          // order (docs/world.md, "Order of a step").
          "AND step BETWEEN ? AND ? ORDER BY step, organism_id, item",
          [&](Statement& s) {
            e.absorptions.push_back({static_cast<uint64_t>(s.Int(0)),
                                     static_cast<uint64_t>(s.Int(1)),
                                     static_cast<uint64_t>(s.Int(2)), s.Real(3)});
          });
      !st.ok())
    return st;
  if (Status st = query(
          // The parent is a world organism's; a founder's (the organism it was cloned from,
          // outside the world) is 0, as WorldBirth has it.
          "SELECT b.organism_id, b.step, b.x, b.y, b.heading, b.energy, CASE WHEN EXISTS "
          "(SELECT 1 FROM world_births p WHERE p.organism_id = o.parent1 AND p.run_id = "
          "b.run_id) THEN o.parent1 ELSE 0 END FROM world_births b JOIN organisms o ON o.id = "
          "b.organism_id WHERE b.run_id = ?1 AND b.step BETWEEN ?2 AND ?3 "
          "ORDER BY b.step, b.organism_id",
          [&](Statement& s) {
            WorldBirth b;
            b.organism = static_cast<uint64_t>(s.Int(0));
            b.step = static_cast<uint64_t>(s.Int(1));
            b.place = {s.Real(2), s.Real(3), s.Real(4)};
            b.energy = s.Real(5);
            b.parent = static_cast<uint64_t>(s.Int(6));
            e.births.push_back(std::move(b));
          });
      !st.ok())
    return st;
  if (Status st = query(
          "SELECT item, step, x, y FROM world_items WHERE run_id = ? AND step BETWEEN ? AND ? "
          "ORDER BY item",
          [&](Statement& s) {
            e.appearances.push_back({static_cast<uint64_t>(s.Int(0)), s.Real(2), s.Real(3),
                                     static_cast<uint64_t>(s.Int(1))});
          });
      !st.ok())
    return st;
  return e;
}

}  // namespace forage::store
