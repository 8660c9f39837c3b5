#include "store/lineage_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>

#include <xxhash.h>

#include "engine/genome/genome_codec.h"
#include "engine/sim/ode_runtime.h"
#include "engine/util/number_format.h"
#include "store/migrations.h"

namespace forage::store {
namespace {

std::string Hex128(std::string_view text) {
  const XXH128_hash_t h = XXH3_128bits(text.data(), text.size());
  char buffer[33];
  std::snprintf(buffer, sizeof buffer, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return buffer;
}

std::string Hex64(uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

std::string JsonNumber(double v) {
  return std::isfinite(v) ? FormatDouble(v) : "null";
}

std::string JsonPoints(const std::vector<Vec2>& points) {
  std::string s = "[";
  for (size_t i = 0; i < points.size(); ++i) {
    s += (i ? ", [" : "[") + JsonNumber(points[i][0]) + ", " + JsonNumber(points[i][1]) + "]";
  }
  return s + "]";
}

int64_t BitsOf(double v) {
  int64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// The food positions an organism standing at the origin meets: per simulation, every food of
// the sequence (each placed from the origin, since later ones depend on where the organism is).
std::string FoodOffsets(const EvaluationSpec& spec, uint64_t food_seed) {
  EvaluationSpec s = spec;
  s.food_seed = food_seed;
  std::string json = "[";
  for (uint32_t sim = 0; sim < s.simulations(); ++sim) {
    std::vector<Vec2> foods;
    for (uint32_t f = 0; f < s.foods_per_simulation; ++f)
      foods.push_back(PlaceFood(s, sim, f, {0, 0}));
    json += (sim ? ", " : "") + JsonPoints(foods);
  }
  return json + "]";
}

Status CheckHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot read: " + std::strerror(errno));
  char header[16] = {};
  in.read(header, sizeof header);
  if (in.gcount() == 0) return Status::Ok();  // empty: becomes a store (write) or is refused later
  if (in.gcount() < 16 || std::memcmp(header, "SQLite format 3", 16) != 0) {
    return Status::InvalidInput(path + ": not a forage lineage store (not an SQLite database)");
  }
  return Status::Ok();
}

}  // namespace

std::string BuildFingerprint() {
  std::string compiler;
#if defined(__clang__)
  compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
  compiler = "GCC " __VERSION__;
#endif
  return "forage 0.1.0; engine " + std::to_string(kEngineVersion) + "; ODE " + OdeConfiguration() +
         "; " + compiler + "; -ffp-contract=off";
}

Result<std::unique_ptr<LineageStore>> LineageStore::Open(const std::string& path, Mode mode) {
  struct stat info {};
  const bool exists = ::stat(path.c_str(), &info) == 0;
  if (!exists && mode == Mode::kRead) return Status::NotFound(path + ": no such store");
  if (exists && S_ISDIR(info.st_mode))
    return Status::InvalidInput(path + ": is a directory, expected a store file");
  if (exists) {
    if (Status s = CheckHeader(path); !s.ok()) return s;
  }

  int lock_fd = -1;
  if (mode == Mode::kWrite) {
    // The writer lock: held for the process's lifetime and released by the kernel when it
    // dies, so a killed run never leaves a stale lock behind.
    const std::string lock_path = path + ".lock";
    lock_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd < 0)
      return Status::IoError(lock_path + ": cannot open the writer lock: " + std::strerror(errno));
    if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
      char holder[32] = {};
      const ssize_t n = ::pread(lock_fd, holder, sizeof holder - 1, 0);
      ::close(lock_fd);
      return Status::IoError(
          path + ": another forage process (pid " +
          std::string(n > 0 ? std::string(holder, static_cast<size_t>(n)) : "unknown") +
          ") is writing this store; wait for it to finish or stop it");
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(lock_fd, 0) != 0 || ::pwrite(lock_fd, pid.data(), pid.size(), 0) < 0) {
      // The pid is only a courtesy for the message above; the lock itself holds.
    }
  }
  auto release = [&] {
    if (lock_fd >= 0) ::close(lock_fd);
  };

  Result<Database> db =
      Database::Open(path, mode == Mode::kWrite ? Database::Access::kReadWriteCreate
                                                : Database::Access::kReadOnly);
  if (!db.ok()) {
    release();
    return db.status();
  }
  Result<int64_t> app = db->QueryInt("PRAGMA application_id");
  Result<int64_t> version = db->QueryInt("PRAGMA user_version");
  Result<int64_t> objects = db->QueryInt("SELECT COUNT(*) FROM sqlite_master");
  if (!app.ok() || !version.ok() || !objects.ok()) {
    release();
    return Status::InvalidInput(path + ": not a readable forage lineage store (" +
                                (!app.ok()       ? app.status()
                                 : !version.ok() ? version.status()
                                                 : objects.status())
                                    .message() +
                                ")");
  }
  const bool empty = *app == 0 && *version == 0 && *objects == 0;
  if (!empty && *app != kApplicationId) {
    release();
    return Status::InvalidInput(path +
                                ": an SQLite database of another application (application_id " +
                                std::to_string(*app) + "), not a forage lineage store");
  }
  if (*version > CurrentSchemaVersion()) {
    release();
    return Status::InvalidInput(path + ": store schema version " + std::to_string(*version) +
                                " is newer than this forage supports (" +
                                std::to_string(CurrentSchemaVersion()) + "); use a newer forage");
  }
  if (empty && mode == Mode::kRead) {
    release();
    return Status::InvalidInput(path + ": an empty file, not a forage lineage store");
  }
  if (!empty && *version < CurrentSchemaVersion()) {
    release();
    return Status::InvalidInput(path + ": store schema version " + std::to_string(*version) +
                                " is older than this forage's (" +
                                std::to_string(CurrentSchemaVersion()) +
                                "); migrating needs an explicit request");
  }
  if (mode == Mode::kWrite) {
    for (const char* pragma : {"PRAGMA journal_mode = WAL", "PRAGMA synchronous = FULL",
                               "PRAGMA foreign_keys = ON", "PRAGMA busy_timeout = 0"}) {
      if (Status s = db->Execute(pragma); !s.ok()) {
        release();
        return s;
      }
    }
    if (empty) {
      if (Status s = Migrate(*db); !s.ok()) {
        release();
        return s;
      }
    }
  } else {
    (void)db->Execute("PRAGMA query_only = ON");
  }
  auto store = std::unique_ptr<LineageStore>(new LineageStore(std::move(db).value(), path));
  store->lock_fd_ = lock_fd;
  return store;
}

LineageStore::~LineageStore() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

Result<int64_t> LineageStore::CreateExperiment(const std::string& name,
                                               const std::string& config_text,
                                               const std::string& description_text) {
  Result<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  Result<Statement> s = db_.Prepare(
      "INSERT INTO experiments (name, config_text, config_hash, description_text, "
      "description_hash, "
      "engine_version, build) VALUES (?, ?, ?, ?, ?, ?, ?)");
  if (!s.ok()) return s.status();
  s->Bind(1, name)
      .Bind(2, config_text)
      .Bind(3, Hex128(config_text))
      .Bind(4, description_text)
      .Bind(5, Hex128(description_text))
      .Bind(6, int64_t{kEngineVersion})
      .Bind(7, BuildFingerprint());
  if (Status st = s->Run(); !st.ok()) return st;
  const int64_t id = sqlite3_last_insert_rowid(db_.handle());
  if (Status st = txn->Commit(); !st.ok()) return st;
  return id;
}

Status LineageStore::InsertBirths(int64_t run_id, uint32_t generation,
                                  const std::vector<Birth>& births) {
  Result<Statement> genome =
      db_.Prepare("INSERT OR IGNORE INTO genomes (hash, bytes) VALUES (?, ?)");
  Result<Statement> organism = db_.Prepare(
      "INSERT INTO organisms (id, run_id, birth_generation, birth_slot, genome_hash, operator, "
      "parent1, "
      "parent2, rng_seed, rng_purpose, rng_run, rng_generation, rng_slot) VALUES "
      "(?,?,?,?,?,?,?,?,?,?,?,?,?)");
  Result<Statement> mutation = db_.Prepare(
      "INSERT INTO mutations (organism_id, ordinal, phase, site, kind, old_value, new_value) "
      "VALUES (?,?,?,?,?,?,?)");
  if (!genome.ok()) return genome.status();
  if (!organism.ok()) return organism.status();
  if (!mutation.ok()) return mutation.status();
  for (const Birth& b : births) {
    const std::vector<uint8_t> bytes = EncodeBinary(*b.genome);
    const std::string hash = ContentHash(*b.genome);
    genome->Bind(1, hash).BindBlob(2, bytes.data(), bytes.size());
    if (Status s = genome->Run(); !s.ok()) return s;
    organism->Bind(1, static_cast<int64_t>(b.organism))
        .Bind(2, run_id)
        .Bind(3, int64_t{generation})
        .Bind(4, int64_t{b.slot})
        .Bind(5, hash)
        .Bind(6, Name(b.op))
        .BindOptional(
            7, b.parent1 ? std::optional<int64_t>(static_cast<int64_t>(b.parent1)) : std::nullopt)
        .BindOptional(
            8, b.parent2 ? std::optional<int64_t>(static_cast<int64_t>(b.parent2)) : std::nullopt)
        .Bind(9, static_cast<int64_t>(b.key.root_seed))
        .Bind(10, static_cast<int64_t>(b.key.purpose))
        .Bind(11, static_cast<int64_t>(b.key.id0))
        .Bind(12, static_cast<int64_t>(b.key.id1))
        .Bind(13, static_cast<int64_t>(b.key.id2));
    if (Status s = organism->Run(); !s.ok()) return s;
    int64_t ordinal = 0;
    for (const auto* list : {&b.splice_events, &b.mutation_events}) {
      const char* phase = list == &b.splice_events ? "splice" : "mutation";
      for (const MutationEvent& e : *list) {
        mutation->Bind(1, static_cast<int64_t>(b.organism))
            .Bind(2, ordinal++)
            .Bind(3, std::string_view(phase))
            .Bind(4, e.site)
            .Bind(5, Name(e.kind))
            .Bind(6, e.old_value)
            .Bind(7, e.new_value);
        if (Status s = mutation->Run(); !s.ok()) return s;
      }
    }
  }
  return Status::Ok();
}

Status LineageStore::InsertGeneration(int64_t run_id, uint32_t generation, uint64_t food_seed,
                                      const EvaluationSpec& spec,
                                      const std::vector<Member>& population) {
  Result<Statement> g = db_.Prepare(
      "INSERT INTO generations (run_id, generation, food_seed, food_offsets) VALUES (?,?,?,?)");
  if (!g.ok()) return g.status();
  g->Bind(1, run_id)
      .Bind(2, int64_t{generation})
      .Bind(3, static_cast<int64_t>(food_seed))
      .Bind(4, FoodOffsets(spec, food_seed));
  if (Status s = g->Run(); !s.ok()) return s;
  Result<Statement> p = db_.Prepare(
      "INSERT INTO population (run_id, generation, slot, organism_id) VALUES (?,?,?,?)");
  if (!p.ok()) return p.status();
  for (size_t slot = 0; slot < population.size(); ++slot) {
    p->Bind(1, run_id)
        .Bind(2, int64_t{generation})
        .Bind(3, static_cast<int64_t>(slot))
        .Bind(4, static_cast<int64_t>(population[slot].organism));
    if (Status s = p->Run(); !s.ok()) return s;
  }
  return Status::Ok();
}

Result<int64_t> LineageStore::CreateRun(int64_t experiment_id, uint32_t repeat, uint64_t seed,
                                        std::optional<int64_t> seed_organism, uint32_t generations,
                                        const std::vector<Birth>& births, uint64_t food_seed,
                                        const EvaluationSpec& spec) {
  Result<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  Result<Statement> s = db_.Prepare(
      "INSERT INTO runs (experiment_id, repeat, seed, seed_organism, generations) VALUES "
      "(?,?,?,?,?)");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment_id)
      .Bind(2, int64_t{repeat})
      .Bind(3, static_cast<int64_t>(seed))
      .BindOptional(4, seed_organism)
      .Bind(5, int64_t{generations});
  if (Status st = s->Run(); !st.ok()) return st;
  const int64_t run_id = sqlite3_last_insert_rowid(db_.handle());
  if (Status st = InsertBirths(run_id, 0, births); !st.ok()) return st;
  std::vector<Member> population;
  for (const Birth& b : births) population.push_back({b.organism, b.genome});
  if (Status st = InsertGeneration(run_id, 0, food_seed, spec, population); !st.ok()) return st;
  if (Status st = txn->Commit(); !st.ok()) return st;
  return run_id;
}

Status LineageStore::AppendGeneration(int64_t run_id, const GenerationOutcome& o, bool last,
                                      uint64_t next_food_seed, const EvaluationSpec& spec) {
  Result<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  Result<Statement> e = db_.Prepare(
      "INSERT INTO evaluations (run_id, generation, organism_id, food_seed, valid, invalid_reason, "
      "fitness, "
      "fitness_bits, foods_absorbed, trajectory_hash, engine_version) VALUES "
      "(?,?,?,?,?,?,?,?,?,?,?)");
  Result<Statement> sim = db_.Prepare(
      "INSERT INTO simulations (run_id, generation, organism_id, sim, direction, foods, "
      "foods_absorbed, steps, "
      "w_l, w_s, w_r, w, log_w, outcome, diverged_at_step, trajectory_hash) VALUES "
      "(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  if (!e.ok()) return e.status();
  if (!sim.ok()) return sim.status();
  for (size_t i = 0; i < o.evaluated.size(); ++i) {
    const EvaluationResult& r = o.evaluations[i];
    const auto organism = static_cast<int64_t>(o.evaluated[i]);
    int64_t absorbed = 0;
    for (const SimulationResult& s : r.simulations) absorbed += s.foods_absorbed;
    e->Bind(1, run_id)
        .Bind(2, int64_t{o.generation})
        .Bind(3, organism)
        .Bind(4, static_cast<int64_t>(o.food_seed))
        .Bind(5, int64_t{r.valid ? 1 : 0});
    if (r.valid) {
      e->BindNull(6);
    } else {
      e->Bind(6, r.invalid_reason);
    }
    e->Bind(7, r.fitness)
        .Bind(8, BitsOf(r.fitness))
        .Bind(9, absorbed)
        .Bind(10, Hex64(r.trajectory_hash))
        .Bind(11, int64_t{r.engine_version});
    if (Status s = e->Run(); !s.ok()) return s;
    for (const SimulationResult& s : r.simulations) {
      std::string w_s = "[";
      for (size_t k = 0; k < s.score.w_s.size(); ++k)
        w_s += (k ? ", " : "") + JsonNumber(s.score.w_s[k]);
      w_s += "]";
      sim->Bind(1, run_id)
          .Bind(2, int64_t{o.generation})
          .Bind(3, organism)
          .Bind(4, int64_t{s.index});
      if (std::isfinite(s.direction)) {
        sim->Bind(5, s.direction);
      } else {
        sim->BindNull(5);
      }
      sim->Bind(6, JsonPoints(s.foods))
          .Bind(7, int64_t{s.foods_absorbed})
          .Bind(8, int64_t{s.steps})
          .Bind(9, s.score.w_l)
          .Bind(10, w_s)
          .Bind(11, s.score.w_r)
          .Bind(12, s.score.w)
          .Bind(13, s.score.log_w)
          .Bind(14, Name(s.outcome))
          .Bind(15, int64_t{s.diverged_at_step})
          .Bind(16, Hex64(s.trajectory_hash));
      if (Status st = sim->Run(); !st.ok()) return st;
    }
  }
  if (last) {
    Result<Statement> end = db_.Prepare("INSERT INTO run_ends (run_id, generations) VALUES (?, ?)");
    if (!end.ok()) return end.status();
    end->Bind(1, run_id).Bind(2, int64_t{o.generation} + 1);
    if (Status s = end->Run(); !s.ok()) return s;
  } else {
    Result<Statement> sel = db_.Prepare(
        "INSERT INTO selections (run_id, generation, slot, organism_id, method) VALUES "
        "(?,?,?,?,?)");
    if (!sel.ok()) return sel.status();
    for (size_t slot = 0; slot < o.survivors.size(); ++slot) {
      sel->Bind(1, run_id)
          .Bind(2, int64_t{o.generation})
          .Bind(3, static_cast<int64_t>(slot))
          .Bind(4, static_cast<int64_t>(o.survivors[slot].organism))
          .Bind(5, Name(o.survivors[slot].method));
      if (Status s = sel->Run(); !s.ok()) return s;
    }
    if (Status s = InsertBirths(run_id, o.generation + 1, o.births); !s.ok()) return s;
    if (Status s =
            InsertGeneration(run_id, o.generation + 1, next_food_seed, spec, o.next_population);
        !s.ok())
      return s;
  }
  return txn->Commit();
}

Result<uint64_t> LineageStore::NextOrganismId() {
  Result<int64_t> max = db_.QueryInt("SELECT COALESCE(MAX(id), 0) FROM organisms");
  if (!max.ok()) return max.status();
  return static_cast<uint64_t>(*max) + 1;
}

Result<std::vector<RunInfo>> LineageStore::Runs() {
  Result<Statement> s = db_.Prepare(
      "SELECT r.id, r.experiment_id, r.repeat, r.seed, r.seed_organism, r.generations, "
      "EXISTS (SELECT 1 FROM run_ends e WHERE e.run_id = r.id), "
      "(SELECT MAX(generation) FROM generations g WHERE g.run_id = r.id), "
      "EXISTS (SELECT 1 FROM evaluations v WHERE v.run_id = r.id AND v.generation = "
      "  (SELECT MAX(generation) FROM generations g WHERE g.run_id = r.id)) "
      "FROM runs r ORDER BY r.id");
  if (!s.ok()) return s.status();
  std::vector<RunInfo> runs;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    RunInfo r;
    r.id = s->Int(0);
    r.experiment_id = s->Int(1);
    r.repeat = static_cast<uint32_t>(s->Int(2));
    r.seed = static_cast<uint64_t>(s->Int(3));
    if (!s->IsNull(4)) r.seed_organism = s->Int(4);
    r.generations = static_cast<uint32_t>(s->Int(5));
    r.ended = s->Int(6) != 0;
    r.last_generation = s->IsNull(7) ? -1 : s->Int(7);
    r.last_evaluated = s->Int(8) != 0;
    runs.push_back(r);
  }
  return runs;
}

Result<std::string> LineageStore::ExperimentConfigText(int64_t experiment_id) {
  Result<Statement> s = db_.Prepare("SELECT config_text FROM experiments WHERE id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment_id);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no experiment " + std::to_string(experiment_id));
  return s->Text(0);
}

Result<std::string> LineageStore::ExperimentDescriptionText(int64_t experiment_id) {
  Result<Statement> s = db_.Prepare("SELECT description_text FROM experiments WHERE id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment_id);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no experiment " + std::to_string(experiment_id));
  return s->Text(0);
}

Result<Genome> LineageStore::OrganismGenome(int64_t organism_id) {
  Result<Statement> s = db_.Prepare(
      "SELECT g.bytes, g.hash FROM organisms o JOIN genomes g ON g.hash = o.genome_hash WHERE o.id "
      "= ?");
  if (!s.ok()) return s.status();
  s->Bind(1, organism_id);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no organism " + std::to_string(organism_id) + " in " + path_);
  const std::string bytes = s->Blob(0);
  Result<Genome> g =
      DecodeBinary(bytes, path_ + ": genome of organism " + std::to_string(organism_id));
  if (!g.ok()) return g.status();
  if (ContentHash(*g) != s->Text(1)) {
    return Status::InvalidInput(path_ + ": the genome bytes of organism " +
                                std::to_string(organism_id) + " do not match their hash " +
                                s->Text(1));
  }
  return g;
}

Result<std::vector<Member>> LineageStore::Population(int64_t run_id, int64_t generation) {
  Result<Statement> s = db_.Prepare(
      "SELECT p.organism_id FROM population p WHERE p.run_id = ? AND p.generation = ? ORDER BY "
      "p.slot");
  if (!s.ok()) return s.status();
  s->Bind(1, run_id).Bind(2, generation);
  std::vector<Member> members;
  std::map<int64_t, std::shared_ptr<const Genome>> cache;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    const int64_t id = s->Int(0);
    auto it = cache.find(id);
    if (it == cache.end()) {
      Result<Genome> g = OrganismGenome(id);
      if (!g.ok()) return g.status();
      it = cache.emplace(id, std::make_shared<const Genome>(std::move(g).value())).first;
    }
    members.push_back({static_cast<uint64_t>(id), it->second});
  }
  return members;
}

}  // namespace forage::store
