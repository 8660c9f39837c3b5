#include "store/foraging_store.h"

#include "store/store_access.h"

#include <cstdio>
#include <cstdlib>
#include <functional>

#include "store/seals.h"

#include "engine/util/hex.h"

namespace forage::store {
namespace {

Vec2 First(const MapSettings& s) {
  return s.conditional ? *s.conditional : Vec2{0, 0};
}

// The columns that identify a stored map (parameters 1-9, in the table's column order), for
// both the lookup and the insert.
void BindMapKey(Statement& q, int64_t organism, const MapSettings& s) {
  q.Bind(1, organism)
      .Bind(2, std::string_view(s.conditional ? "conditional" : "map"))
      .Bind(3, int64_t{s.resolution})
      .Bind(4, s.timer)
      .Bind(5, s.settle_time)
      .Bind(6, s.absorption_radius)
      .Bind(7, First(s)[0])
      .Bind(8, First(s)[1])
      .Bind(9, int64_t{kEngineVersion});
}

// Likewise for a stored profile (parameters 1-8).
void BindProfileKey(Statement& q, int64_t organism, const ProfileSettings& s) {
  q.Bind(1, organism)
      .Bind(2, int64_t{s.foods})
      .Bind(3, int64_t{s.trials})
      .Bind(4, s.timer)
      .Bind(5, s.settle_time)
      .Bind(6, s.absorption_radius)
      .Bind(7, static_cast<int64_t>(s.seed))
      .Bind(8, int64_t{kEngineVersion});
}

// The context condition of a lookup (parameter `n`): rows from before contexts were stored
// were computed under the built-in defaults.
std::string ContextCondition(const OrganismContext& o, int n) {
  const std::string p = "?" + std::to_string(n);
  return o.context_hash == DefaultContextHash()
             ? " AND (context_hash = " + p + " OR context_hash IS NULL)"
             : " AND context_hash = " + p;
}

// Whether a row of `table` already holds these settings (under any context).
Result<bool> SettingsTaken(LineageStore& store, const std::string& sql,
                           const std::function<void(Statement&)>& bind) {
  Result<Statement> q = StoreAccess::Db(store).Prepare(sql);
  if (!q.ok()) return q.status();
  bind(*q);
  return q->Step();
}

uint64_t ParseHash64(const std::string& text) {
  uint64_t v = 0;
  for (char c : text) {
    const int d = c >= '0' && c <= '9' ? c - '0' : (c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1);
    if (d < 0) return 0;  // a damaged value; verify reports it, drawing does not need it
    v = v * 16 + static_cast<uint64_t>(d);
  }
  return v;
}

}  // namespace

Result<std::optional<ForagingMap>> FindMap(LineageStore& store, const OrganismContext& organism,
                                           const MapSettings& settings) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT id FROM maps WHERE organism_id = ? AND kind = ? AND resolution = ? AND timer = ? AND "
      "settle_time = ? "
      "AND absorption_radius = ? AND first_x = ? AND first_y = ? AND engine_version = ?" +
      ContextCondition(organism, 10));
  if (!s.ok()) return s.status();
  BindMapKey(*s, organism.organism.stored(), settings);
  s->Bind(10, organism.context_hash);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<ForagingMap>();
  const int64_t id = s->Int(0);
  Result<Statement> cells = StoreAccess::Db(store).Prepare(
      "SELECT x, y, speed, absorbed, seconds, missed_first, trajectory_hash FROM map_cells WHERE "
      "map_id = ? ORDER BY cell");
  if (!cells.ok()) return cells.status();
  cells->Bind(1, id);
  ForagingMap map;
  map.settings = settings;
  for (;;) {
    Result<bool> r = cells->Step();
    if (!r.ok()) return r.status();
    if (!*r) break;
    MapCell c;
    c.position = {cells->Real(0), cells->Real(1)};
    c.speed = cells->Real(2);
    c.absorbed = cells->Int(3) != 0;
    c.seconds = cells->Real(4);
    c.missed_first = cells->Int(5) != 0;
    c.trajectory_hash = ParseHash64(cells->Text(6));
    map.cells.push_back(c);
  }
  return std::optional<ForagingMap>(std::move(map));
}

Result<std::optional<int64_t>> SaveMap(LineageStore& store, const OrganismContext& organism,
                                       const ForagingMap& map) {
  const MapSettings& s = map.settings;
  Result<bool> taken = SettingsTaken(
      store,
      "SELECT 1 FROM maps WHERE organism_id = ? AND kind = ? AND resolution = ? AND timer = ? AND "
      "settle_time = ? AND absorption_radius = ? AND first_x = ? AND first_y = ? AND "
      "engine_version = ?",
      [&](Statement& q) { BindMapKey(q, organism.organism.stored(), s); });
  if (!taken.ok()) return taken.status();
  if (*taken) return std::optional<int64_t>();
  Result<Transaction> txn = Transaction::Begin(StoreAccess::Db(store));
  if (!txn.ok()) return txn.status();
  Result<Statement> m = StoreAccess::Db(store).Prepare(
      "INSERT INTO maps (organism_id, kind, resolution, timer, settle_time, absorption_radius, "
      "first_x, first_y, "
      "engine_version, context_hash) VALUES (?,?,?,?,?,?,?,?,?,?)");
  if (!m.ok()) return m.status();
  BindMapKey(*m, organism.organism.stored(), s);
  m->Bind(10, organism.context_hash);
  if (Status st = m->Run(); !st.ok()) return st;
  const int64_t id = sqlite3_last_insert_rowid(StoreAccess::Db(store).handle());
  Result<Statement> c = StoreAccess::Db(store).Prepare(
      "INSERT INTO map_cells (map_id, cell, x, y, speed, absorbed, seconds, missed_first, "
      "trajectory_hash) "
      "VALUES (?,?,?,?,?,?,?,?,?)");
  if (!c.ok()) return c.status();
  for (size_t i = 0; i < map.cells.size(); ++i) {
    const MapCell& cell = map.cells[i];
    c->Bind(1, id)
        .Bind(2, static_cast<int64_t>(i))
        .Bind(3, cell.position[0])
        .Bind(4, cell.position[1])
        .Bind(5, cell.speed)
        .Bind(6, int64_t{cell.absorbed ? 1 : 0})
        .Bind(7, cell.seconds)
        .Bind(8, int64_t{cell.missed_first ? 1 : 0})
        .Bind(9, Hex64(cell.trajectory_hash));
    if (Status st = c->Run(); !st.ok()) return st;
  }
  if (Status st = SealRecord(StoreAccess::Db(store), "maps", id); !st.ok()) return st;
  if (Status st = txn->Commit(); !st.ok()) return st;
  return std::optional<int64_t>(id);
}

Result<std::optional<ForagingProfile>> FindProfile(LineageStore& store,
                                                   const OrganismContext& organism,
                                                   const ProfileSettings& s) {
  Result<Statement> q = StoreAccess::Db(store).Prepare(
      "SELECT id FROM profiles WHERE organism_id = ? AND foods = ? AND trials = ? AND timer = ? "
      "AND settle_time = ? "
      "AND absorption_radius = ? AND seed = ? AND engine_version = ?" +
      ContextCondition(organism, 9));
  if (!q.ok()) return q.status();
  BindProfileKey(*q, organism.organism.stored(), s);
  q->Bind(9, organism.context_hash);
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<ForagingProfile>();
  Result<Statement> t = StoreAccess::Db(store).Prepare(
      "SELECT absorbed FROM profile_trials WHERE profile_id = ? ORDER BY trial");
  if (!t.ok()) return t.status();
  t->Bind(1, q->Int(0));
  ForagingProfile p;
  p.settings = s;
  for (;;) {
    Result<bool> r = t->Step();
    if (!r.ok()) return r.status();
    if (!*r) break;
    p.absorbed.push_back(static_cast<uint32_t>(t->Int(0)));
  }
  ComputeRates(p);
  return std::optional<ForagingProfile>(std::move(p));
}

Result<std::optional<int64_t>> SaveProfile(LineageStore& store, const OrganismContext& organism,
                                           const ForagingProfile& p) {
  const ProfileSettings& s = p.settings;
  Result<bool> taken = SettingsTaken(
      store,
      "SELECT 1 FROM profiles WHERE organism_id = ? AND foods = ? AND trials = ? AND timer = ? "
      "AND settle_time = ? AND absorption_radius = ? AND seed = ? AND engine_version = ?",
      [&](Statement& q) { BindProfileKey(q, organism.organism.stored(), s); });
  if (!taken.ok()) return taken.status();
  if (*taken) return std::optional<int64_t>();
  Result<Transaction> txn = Transaction::Begin(StoreAccess::Db(store));
  if (!txn.ok()) return txn.status();
  Result<Statement> q = StoreAccess::Db(store).Prepare(
      "INSERT INTO profiles (organism_id, foods, trials, timer, settle_time, absorption_radius, "
      "seed, engine_version, context_hash) "
      "VALUES (?,?,?,?,?,?,?,?,?)");
  if (!q.ok()) return q.status();
  BindProfileKey(*q, organism.organism.stored(), s);
  q->Bind(9, organism.context_hash);
  if (Status st = q->Run(); !st.ok()) return st;
  const int64_t id = sqlite3_last_insert_rowid(StoreAccess::Db(store).handle());
  Result<Statement> t = StoreAccess::Db(store).Prepare(
      "INSERT INTO profile_trials (profile_id, trial, absorbed) VALUES (?,?,?)");
  Result<Statement> r = StoreAccess::Db(store).Prepare(
      "INSERT INTO profile_rates (profile_id, k, success, ratio) VALUES (?,?,?,?)");
  if (!t.ok()) return t.status();
  if (!r.ok()) return r.status();
  for (size_t i = 0; i < p.absorbed.size(); ++i) {
    t->Bind(1, id).Bind(2, static_cast<int64_t>(i)).Bind(3, int64_t{p.absorbed[i]});
    if (Status st = t->Run(); !st.ok()) return st;
  }
  for (size_t k = 0; k < p.success.size(); ++k) {
    r->Bind(1, id).Bind(2, static_cast<int64_t>(k + 1)).Bind(3, p.success[k]).Bind(4, p.ratio[k]);
    if (Status st = r->Run(); !st.ok()) return st;
  }
  if (Status st = SealRecord(StoreAccess::Db(store), "profiles", id); !st.ok()) return st;
  if (Status st = txn->Commit(); !st.ok()) return st;
  return std::optional<int64_t>(id);
}

Result<std::optional<KnockoutReport>> FindKnockouts(LineageStore& store,
                                                    const OrganismContext& organism,
                                                    uint64_t food_seed) {
  Result<Statement> q = StoreAccess::Db(store).Prepare(
      "SELECT id, fitness, foods_absorbed, trajectory_hash FROM knockouts WHERE organism_id = ? "
      "AND food_seed = ? AND engine_version = ? AND context_hash = ?");
  if (!q.ok()) return q.status();
  q->Bind(1, organism.organism)
      .Bind(2, static_cast<int64_t>(food_seed))
      .Bind(3, int64_t{kEngineVersion})
      .Bind(4, organism.context_hash);
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<KnockoutReport>();
  KnockoutReport report;
  report.valid = true;
  report.fitness = q->Real(1);
  report.foods_absorbed = static_cast<uint32_t>(q->Int(2));
  report.trajectory_hash = ParseHash64(q->Text(3));
  Result<Statement> r = StoreAccess::Db(store).Prepare(
      "SELECT target, neuron, block, type, fitness, foods_absorbed, trajectory_hash FROM "
      "knockout_results WHERE knockout_id = ? ORDER BY row");
  if (!r.ok()) return r.status();
  r->Bind(1, q->Int(0));
  for (;;) {
    Result<bool> next = r->Step();
    if (!next.ok()) return next.status();
    if (!*next) break;
    KnockoutEntry e;
    e.food_sensors = r->Text(0) == "food sensors";
    if (!e.food_sensors) {
      e.neuron = static_cast<uint32_t>(r->Int(1));
      e.block = r->IsNull(2) ? -1 : static_cast<int32_t>(r->Int(2));
      e.type = NeuronTypeFromName(r->Text(3)).value_or(NeuronType::kSum);
    }
    e.fitness = r->Real(4);
    e.foods_absorbed = static_cast<uint32_t>(r->Int(5));
    e.trajectory_hash = ParseHash64(r->Text(6));
    report.knockouts.push_back(e);
  }
  return std::optional<KnockoutReport>(std::move(report));
}

Result<int64_t> SaveKnockouts(LineageStore& store, const OrganismContext& organism,
                              uint64_t food_seed, const KnockoutReport& report) {
  Result<Transaction> txn = Transaction::Begin(StoreAccess::Db(store));
  if (!txn.ok()) return txn.status();
  Result<Statement> k = StoreAccess::Db(store).Prepare(
      "INSERT INTO knockouts (organism_id, food_seed, engine_version, context_hash, fitness, "
      "foods_absorbed, trajectory_hash) VALUES (?,?,?,?,?,?,?)");
  if (!k.ok()) return k.status();
  k->Bind(1, organism.organism)
      .Bind(2, static_cast<int64_t>(food_seed))
      .Bind(3, int64_t{kEngineVersion})
      .Bind(4, organism.context_hash)
      .Bind(5, report.fitness)
      .Bind(6, int64_t{report.foods_absorbed})
      .Bind(7, Hex64(report.trajectory_hash));
  if (Status st = k->Run(); !st.ok()) return st;
  const int64_t id = sqlite3_last_insert_rowid(StoreAccess::Db(store).handle());
  Result<Statement> r = StoreAccess::Db(store).Prepare(
      "INSERT INTO knockout_results (knockout_id, row, target, neuron, block, type, fitness, "
      "foods_absorbed, trajectory_hash) VALUES (?,?,?,?,?,?,?,?,?)");
  if (!r.ok()) return r.status();
  for (size_t i = 0; i < report.knockouts.size(); ++i) {
    const KnockoutEntry& e = report.knockouts[i];
    r->Bind(1, id)
        .Bind(2, static_cast<int64_t>(i))
        .Bind(3, std::string_view(e.food_sensors ? "food sensors" : "neuron"));
    if (e.food_sensors) {
      r->BindNull(4).BindNull(5).BindNull(6);
    } else {
      r->Bind(4, int64_t{e.neuron});
      if (e.block >= 0) {
        r->Bind(5, int64_t{e.block});
      } else {
        r->BindNull(5);
      }
      r->Bind(6, Info(e.type).name);
    }
    r->Bind(7, e.fitness).Bind(8, int64_t{e.foods_absorbed}).Bind(9, Hex64(e.trajectory_hash));
    if (Status st = r->Run(); !st.ok()) return st;
  }
  if (Status st = SealRecord(StoreAccess::Db(store), "knockouts", id); !st.ok()) return st;
  if (Status st = txn->Commit(); !st.ok()) return st;
  return id;
}

namespace {

// "[1.5, -2, 3]" (SQLite's json_extract of a number array) as numbers: every number was written
// by FormatDouble, whose shortest round-trip text reads back to the same bits.
template <typename T>
std::vector<T> NumberArray(const std::string& text) {
  std::vector<T> values;
  const char* p = text.c_str();
  while (*p != '\0') {
    if (*p == '[' || *p == ',' || *p == ' ' || *p == ']') {
      ++p;
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) break;
    values.push_back(static_cast<T>(v));
    p = end;
  }
  return values;
}

}  // namespace

Result<std::optional<StoredAssay>> FindAssay(LineageStore& store, const OrganismContext& organism,
                                             const std::string& protocol) {
  Result<Statement> q = StoreAccess::Db(store).Prepare(
      "SELECT report, steers, p_value, json_extract(report, '$.intact'), "
      "json_extract(report, '$.ablated'), json_extract(report, '$.intact_absorbed'), "
      "json_extract(report, '$.ablated_absorbed'), json_extract(report, '$.mean_intact'), "
      "json_extract(report, '$.mean_ablated'), json_extract(report, '$.directions_approached'), "
      "json_extract(report, '$.reading') FROM assays WHERE organism_id = ? AND "
      "engine_version = ? AND context_hash = ? AND protocol = ?");
  if (!q.ok()) return q.status();
  q->Bind(1, organism.organism)
      .Bind(2, int64_t{kEngineVersion})
      .Bind(3, organism.context_hash)
      .Bind(4, protocol);
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<StoredAssay>();
  StoredAssay a;
  a.json = q->Text(0);
  a.report.valid = true;
  a.report.steers = q->Int(1) == 1;
  a.report.p_value = q->Real(2);
  a.report.intact = NumberArray<double>(q->Text(3));
  a.report.ablated = NumberArray<double>(q->Text(4));
  a.report.intact_absorbed = NumberArray<uint32_t>(q->Text(5));
  a.report.ablated_absorbed = NumberArray<uint32_t>(q->Text(6));
  a.report.mean_intact = q->Real(7);
  a.report.mean_ablated = q->Real(8);
  a.report.directions_approached = static_cast<uint32_t>(q->Int(9));
  a.report.reading = q->Text(10);
  return std::optional<StoredAssay>(std::move(a));
}

Result<int64_t> SaveAssay(LineageStore& store, const OrganismContext& organism,
                          const std::string& protocol, const AssayReport& report,
                          const std::string& json) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "INSERT INTO assays (organism_id, engine_version, context_hash, protocol, steers, p_value, "
      "report) VALUES (?,?,?,?,?,?,?)");
  if (!s.ok()) return s.status();
  s->Bind(1, organism.organism)
      .Bind(2, int64_t{kEngineVersion})
      .Bind(3, organism.context_hash)
      .Bind(4, protocol)
      .Bind(5, int64_t{report.steers ? 1 : 0})
      .Bind(6, report.p_value)
      .Bind(7, json);
  Result<Transaction> txn = Transaction::Begin(StoreAccess::Db(store));
  if (!txn.ok()) return txn.status();
  if (Status st = s->Run(); !st.ok()) return st;
  const auto id = static_cast<int64_t>(sqlite3_last_insert_rowid(StoreAccess::Db(store).handle()));
  if (Status st = SealRecord(StoreAccess::Db(store), "assays", id); !st.ok()) return st;
  if (Status st = txn->Commit(); !st.ok()) return st;
  return id;
}

}  // namespace forage::store
