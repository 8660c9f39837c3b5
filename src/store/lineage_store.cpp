#include "store/lineage_store.h"

#include "engine/world/world_config.h"

#include "store/executions.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>

#include "engine/genome/genome_codec.h"
#include "engine/sim/ode_runtime.h"
#include "engine/util/number_format.h"
#include "store/file_identity.h"
#include "store/file_placement.h"
#include "store/genome_rows.h"
#include "store/integrity.h"
#include "store/layout_functions.h"
#include "store/migrations.h"
#include "store/seals.h"
#include "store/store_file_descriptor.h"
#include "store/store_rows.h"

#include "engine/evolve/experiment_config.h"
#include "engine/util/hex.h"

namespace forage::store {
namespace {

// Read through the process's own descriptor of the file, never one opened and closed here
// (store_file_descriptor.h: that close would drop the locks of the process's connections).
Status CheckHeader(const std::string& path) {
  Result<int> fd = StoreFileDescriptor(path);
  if (!fd.ok()) return fd.status();
  char header[16] = {};
  const ssize_t n = ::pread(*fd, header, sizeof header, 0);
  if (n < 0) return Status::IoError(path + ": cannot read: " + std::strerror(errno));
  if (n == 0) return Status::Ok();  // empty: refused once SQLite has opened it
  if (n < 16 || std::memcmp(header, "SQLite format 3", 16) != 0) {
    return Status::InvalidInput(path + ": not a forage lineage store (not an SQLite database)");
  }
  return Status::Ok();
}

// Seals every commit of every run that has none, and every record without a seal (stores
// made before commit seals or record seals existed).
Status SealUnsealedCommits(Database& db) {
  Result<Statement> runs = db.Prepare(
      "SELECT r.id, (SELECT MAX(generation) FROM generations g WHERE g.run_id = r.id), "
      "EXISTS (SELECT 1 FROM run_ends e WHERE e.run_id = r.id) FROM runs r ORDER BY r.id");
  if (!runs.ok()) return runs.status();
  std::vector<std::pair<int64_t, int64_t>> todo;
  for (;;) {
    Result<bool> row = runs->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    todo.push_back({runs->Int(0), runs->Int(1) + 1 + runs->Int(2)});
  }
  Result<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  Result<Statement> sealed =
      db.Prepare("SELECT 1 FROM seals WHERE run_id = ? AND commit_index = ?");
  if (!sealed.ok()) return sealed.status();
  for (auto [run, commits] : todo) {
    for (int64_t c = 0; c < commits; ++c) {
      sealed->Bind(1, run).Bind(2, c);
      Result<bool> has = sealed->Step();
      sealed->Reset();
      if (!has.ok()) return has.status();
      if (*has) continue;
      if (Status s = WriteSeal(db, run, c); !s.ok()) return s;
    }
  }
  if (Status s = SealUnsealedRecords(db); !s.ok()) return s;
  return txn->Commit();
}

}  // namespace

namespace {

// SQLite's quick check, before anything is appended: a store whose pages are damaged must
// not grow on top of the damage.
Status QuickCheck(Database& db, const std::string& path) {
  Result<Statement> s = db.Prepare("PRAGMA quick_check");
  std::string found;
  if (s.ok()) {
    for (;;) {
      Result<bool> row = s->Step();
      if (!row.ok()) {
        found = row.status().message();
        break;
      }
      if (!*row) break;
      if (s->Text(0) != "ok") found += (found.empty() ? "" : "; ") + s->Text(0);
    }
  } else {
    found = s.status().message();
  }
  if (found.empty()) return Status::Ok();
  return Status::InvalidInput(
      path + ": the store is damaged (SQLite quick_check: " + found.substr(0, 300) +
      "); nothing was written. 'forage verify --db " + path + "' shows what is wrong");
}

// A new store is made whole beside its path and then linked into place, so that a kill, a
// signal or a full disk during its creation leaves no store at all, never a half-made one.
Status CreateWhole(const std::string& path) {
  const std::string creating = path + ".creating";
  if (Status s = RemoveLeftover(creating); !s.ok()) return s;
  Status made = [&]() -> Status {
    Result<Database> db = Database::Open(creating, Database::Access::kReadWriteCreate);
    if (!db.ok()) return db.status();
    for (const char* pragma : {"PRAGMA journal_mode = WAL", "PRAGMA synchronous = FULL"}) {
      if (Status s = db->Execute(pragma); !s.ok()) return s;
    }
    if (Status s = RegisterLayoutFunctions(*db); !s.ok()) return s;
    return Migrate(*db);
  }();  // closing the only connection checkpoints the WAL into the file and removes it
  if (!made.ok()) {
    (void)RemoveLeftover(creating);
    return made.WithContext(path + ": making the new store");
  }
  return PlaceWithoutReplacing(creating, path);
}

bool NoExperiment(Database& db) {
  Result<int64_t> n = db.QueryInt("SELECT COUNT(*) FROM experiments");
  return n.ok() && *n == 0;
}

// Migrate refuses a store whose layout is not exactly what its version's migrations made: the
// conversion would carry the damage into a store that then looks whole.
Status CheckOldLayout(Database& db, const std::string& path, int64_t version) {
  std::vector<std::string> problems;
  if (Status s = TableLayoutCheck(db, problems); !s.ok()) return s.WithContext(path);
  if (problems.empty()) return Status::Ok();
  std::string shown;
  for (size_t i = 0; i < problems.size() && i < 3; ++i) shown += (i ? "; " : "") + problems[i];
  return Status::InvalidInput(
      path + ": the layout is not that of a version-" + std::to_string(version) + " store (" +
      shown + (problems.size() > 3 ? "; ..." : "") +
      "); nothing was converted. 'forage verify --db " + path + "' shows what is wrong");
}

// The backup is written under a temporary name and renamed once SQLite has finished it, so a
// kill never leaves a backup that is not a whole database.
Status BackUp(Database& db, const std::string& backup) {
  struct stat existing {};
  if (::lstat(backup.c_str(), &existing) == 0) {
    return Status::InvalidInput(backup + ": a backup is already there; move it away first");
  }
  const std::string partial = backup + ".partial";
  if (Status s = RemoveLeftover(partial); !s.ok()) return s;
  // A consistent copy taken through SQLite, so that a WAL is included; the path is bound,
  // never spliced into the SQL.
  Result<Statement> vacuum = db.Prepare("VACUUM INTO ?");
  if (!vacuum.ok()) return vacuum.status().WithContext("backup before migrating");
  vacuum->Bind(1, partial);
  if (Status s = vacuum->Run(); !s.ok()) {
    (void)RemoveLeftover(partial);
    return s.WithContext("backup before migrating");
  }
  int fd = ::open(partial.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  return PlaceWithoutReplacing(partial, backup).WithContext("backup before migrating");
}

}  // namespace

Result<std::unique_ptr<LineageStore>> LineageStore::Open(const std::string& path, Mode mode) {
  if (path.empty()) return Status::InvalidInput("--db: an empty path; name the store file");
  struct stat link {};
  struct stat info {};
  const bool named = ::lstat(path.c_str(), &link) == 0;
  const bool exists = ::stat(path.c_str(), &info) == 0;
  if (named && !exists) {
    return Status::InvalidInput(path + ": a dangling symbolic link, not a store");
  }
  if (!exists && mode != Mode::kCreate) {
    return Status::NotFound(
        path + ": no such store" +
        (mode == Mode::kRead ? std::string() : " (only evolve and stages create stores)"));
  }
  if (exists && !S_ISREG(info.st_mode)) {
    return Status::InvalidInput(path + ": " + KindOfFile(info.st_mode) + ", expected a store file");
  }
  if (exists) {
    if (Status s = CheckHeader(path); !s.ok()) return s;
  }

  const bool writing = mode != Mode::kRead;
  std::optional<WriterLock> lock;
  // A refused open leaves no lock file it made itself behind.
  const std::string lock_path = ResolvedPath(path) + ".lock";
  struct stat lock_info {};
  const bool lock_existed = ::lstat(lock_path.c_str(), &lock_info) == 0;
  struct RemoveLockUnlessKept {
    const std::string& path;
    bool remove;
    ~RemoveLockUnlessKept() {
      if (remove) ::unlink(path.c_str());
    }
  } lock_cleanup{lock_path, false};
  if (writing) {
    Result<WriterLock> taken = WriterLock::Acquire(path);
    if (!taken.ok()) return taken.status();
    lock = std::move(taken).value();
    lock_cleanup.remove = !lock_existed;
    if (!exists) {
      if (Status s = CreateWhole(path); !s.ok()) return s;
    }
    // Before SQLite opens it: a second path to the same file (a hard link) has another -wal
    // name, so a writer through it would not see the first writer's commits at all.
    if (Status s = lock->LockStoreFile(path); !s.ok()) return s;
  }
  Result<Database> db =
      Database::Open(path, writing ? Database::Access::kReadWrite : Database::Access::kReadOnly);
  if (!db.ok()) return db.status();
  Result<int64_t> app = db->QueryInt("PRAGMA application_id");
  Result<int64_t> version = db->QueryInt("PRAGMA user_version");
  Result<int64_t> objects = db->QueryInt("SELECT COUNT(*) FROM sqlite_master");
  if (!app.ok() || !version.ok() || !objects.ok()) {
    const std::string why = (!app.ok()       ? app.status()
                             : !version.ok() ? version.status()
                                             : objects.status())
                                .message();
    if (why.find("malformed") != std::string::npos) {
      return Status::InvalidInput(path + ": the store is damaged (" + why + "); nothing was " +
                                  "written. 'forage verify --db " + path + "' shows what is wrong");
    }
    return Status::InvalidInput(path + ": not a readable forage lineage store (" + why + ")");
  }
  const bool empty = *app == 0 && *version == 0 && *objects == 0;
  if (empty && exists) {
    return Status::InvalidInput(path +
                                ": an empty file, not a forage lineage store (a new store is "
                                "made only where no file exists; remove it if it is a leftover)");
  }
  if (!empty && *app != kApplicationId) {
    return Status::InvalidInput(path +
                                ": an SQLite database of another application (application_id " +
                                std::to_string(*app) + "), not a forage lineage store");
  }
  if (*version > CurrentSchemaVersion()) {
    return Status::InvalidInput(path + ": store schema version " + std::to_string(*version) +
                                " is newer than this forage supports (" +
                                std::to_string(CurrentSchemaVersion()) + "); use a newer forage");
  }
  const bool older = !empty && *version < CurrentSchemaVersion();
  // Stores of earlier forages could be left half-made by a kill during their creation: a
  // schema of an older version and no experiment. Nothing in one is lost by converting it.
  const bool half_created = older && writing && *version >= 1 && NoExperiment(*db);
  // The previous layout is still read as it is: its tables have the columns the compact
  // layout's views show.
  const bool readable_as_is = mode == Mode::kRead && *version >= kPreviousLayoutVersion;
  if (older && mode != Mode::kMigrate && !readable_as_is && !half_created) {
    return Status::InvalidInput(path + ": store schema version " + std::to_string(*version) +
                                " is older than this forage's (" +
                                std::to_string(CurrentSchemaVersion()) +
                                "); run 'forage migrate --db " + path + "' (it keeps a backup)");
  }
  if (writing && !empty) {
    if (Status s = QuickCheck(*db, path); !s.ok()) return s;
  }
  if (older && mode == Mode::kMigrate && !half_created) {
    if (Status s = CheckOldLayout(*db, path, *version); !s.ok()) return s;
    if (Status s = BackUp(*db, path + ".v" + std::to_string(*version) + ".bak"); !s.ok()) return s;
  }
  if (writing) {
    for (const char* pragma : {"PRAGMA journal_mode = WAL", "PRAGMA synchronous = FULL",
                               "PRAGMA foreign_keys = ON", "PRAGMA busy_timeout = 0"}) {
      if (Status s = db->Execute(pragma); !s.ok()) return s;
    }
    if (Status s = RegisterLayoutFunctions(*db); !s.ok()) return s;
    if (older) {
      if (Status s = Migrate(*db, CurrentSchemaVersion(),
                             [&](Database& d) {
                               return SealUnsealedCommits(d).WithContext(
                                   path + ": sealing the migrated store");
                             });
          !s.ok())
        return s;
    }
    db->CheckpointAfterCommit(true);
  }
  if (!writing) {
    // One snapshot for the reader's whole life: a writer committing meanwhile must never make
    // the rows a reader sees disagree with each other (a seal without its generation). The
    // wait covers the moments a writer resets the WAL, when a reader would get SQLITE_BUSY.
    sqlite3_busy_timeout(db->handle(), 10000);
    if (Status s = db->Execute("BEGIN"); !s.ok()) return s.WithContext(path);
    Result<int64_t> pinned = db->QueryInt("SELECT COUNT(*) FROM sqlite_master");
    if (!pinned.ok()) return pinned.status().WithContext(path);
  }
  const bool compact = *version >= kCompactLayoutVersion || (writing && (empty || older));
  lock_cleanup.remove = false;
  auto store = std::unique_ptr<LineageStore>(
      new LineageStore(std::move(lock), std::move(db).value(), path, compact));
  store->has_worlds_ = *version >= kOpenWorldVersion || (writing && (empty || older));
  return store;
}

Result<int64_t> LineageStore::CreateExperiment(const std::string& name,
                                               const std::string& config_text,
                                               const std::string& description_text,
                                               const std::vector<PluginUse>& plugins,
                                               const ExecutionStart* start, int64_t* execution,
                                               std::optional<int64_t> wanted_id) {
  Result<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  Result<Statement> s = db_.Prepare(
      "INSERT INTO experiments (name, config_text, config_hash, description_text, "
      "description_hash, engine_version, build, id) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  if (!s.ok()) return s.status();
  s->BindOptional(8, wanted_id);
  s->Bind(1, name)
      .Bind(2, config_text)
      .Bind(3, Xxh128Hex(config_text))
      .Bind(4, description_text)
      .Bind(5, Xxh128Hex(description_text))
      .Bind(6, int64_t{kEngineVersion})
      .Bind(7, BuildFingerprint());
  if (Status st = s->Run(); !st.ok()) return st;
  const int64_t id = sqlite3_last_insert_rowid(db_.handle());
  for (const PluginUse& p : plugins) {
    Result<Statement> add = db_.Prepare(
        "INSERT INTO experiment_plugins (experiment_id, name, version, file_hash, components) "
        "VALUES (?, ?, ?, ?, ?)");
    if (!add.ok()) return add.status();
    add->Bind(1, id).Bind(2, p.name).Bind(3, p.version).Bind(4, p.file_hash).Bind(5, p.components);
    if (Status st = add->Run(); !st.ok()) return st;
  }
  if (Status st = SealRecord(db_, "experiments", id); !st.ok()) return st;
  if (start != nullptr) {
    ExecutionStart with_experiment = *start;
    with_experiment.experiment_id = id;
    Result<int64_t> e = InsertExecutionStart(db_, with_experiment);
    if (!e.ok()) return e.status();
    if (execution != nullptr) *execution = *e;
  }
  if (Status st = txn->Commit(); !st.ok()) return st;
  return id;
}

Status LineageStore::InsertBirths(int64_t run_id, uint32_t generation,
                                  const std::vector<Birth>& births) {
  BirthGenomeBatcher genomes(Genomes(), true);
  for (const Birth& b : births) {
    const std::vector<uint8_t> bytes = EncodeBinary(*b.genome);
    if (Status s =
            genomes.Add(run_id, generation, static_cast<int64_t>(b.organism),
                        static_cast<int64_t>(b.parent1), static_cast<int64_t>(b.parent2),
                        std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
        !s.ok())
      return s;
  }
  if (Status s = genomes.Finish(); !s.ok()) return s;
  if (Status s = InsertRows(db_, OrganismRows(run_id, generation, births)); !s.ok()) return s;
  return InsertRows(db_, MutationRows(births));
}

Status LineageStore::InsertGeneration(int64_t run_id, uint32_t generation, uint64_t food_seed,
                                      const EvaluationSpec& spec,
                                      const std::vector<Member>& population) {
  if (Status s = InsertRows(db_, GenerationRows(run_id, generation, food_seed, spec)); !s.ok())
    return s;
  return InsertRows(db_, PopulationRows(run_id, generation, population));
}

Result<int64_t> LineageStore::CreateRun(int64_t run_id, int64_t experiment_id, uint32_t repeat,
                                        uint64_t seed, std::optional<int64_t> seed_organism,
                                        uint32_t generations, const std::vector<Birth>& births,
                                        const std::vector<RejectedDraw>& rejected,
                                        uint64_t food_seed, const EvaluationSpec& spec) {
  Result<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  Result<Statement> s = db_.Prepare(
      "INSERT INTO runs (id, experiment_id, repeat, seed, seed_organism, generations) VALUES "
      "(?,?,?,?,?,?)");
  if (!s.ok()) return s.status();
  s->Bind(1, run_id)
      .Bind(2, experiment_id)
      .Bind(3, int64_t{repeat})
      .Bind(4, static_cast<int64_t>(seed))
      .BindOptional(5, seed_organism)
      .Bind(6, int64_t{generations});
  if (Status st = s->Run(); !st.ok()) return st;
  if (Status st = SealRecord(db_, "runs", run_id); !st.ok()) return st;
  if (Status st = InsertBirths(run_id, 0, births); !st.ok()) return st;
  if (Status st = InsertRows(db_, RejectedDrawRows(run_id, rejected)); !st.ok()) return st;
  std::vector<Member> population;
  for (const Birth& b : births) population.push_back({b.organism, b.genome});
  if (Status st = InsertGeneration(run_id, 0, food_seed, spec, population); !st.ok()) return st;
  if (Status st = WriteSeal(db_, run_id, 0); !st.ok()) return st;
  if (Status st = txn->Commit(); !st.ok()) return st;
  return run_id;
}

Status LineageStore::AppendGeneration(int64_t run_id, const GenerationOutcome& o, bool last,
                                      uint64_t next_food_seed, const EvaluationSpec& spec) {
  Result<Transaction> txn = Transaction::Begin(db_);
  if (!txn.ok()) return txn.status();
  if (Status s = InsertRows(db_, EvaluationRows(run_id, o)); !s.ok()) return s;
  if (Status s = InsertRows(db_, SimulationRows(run_id, o)); !s.ok()) return s;
  if (last) {
    Result<Statement> end = db_.Prepare("INSERT INTO run_ends (run_id, generations) VALUES (?, ?)");
    if (!end.ok()) return end.status();
    end->Bind(1, run_id).Bind(2, int64_t{o.generation} + 1);
    if (Status s = end->Run(); !s.ok()) return s;
  } else {
    if (Status s = InsertRows(db_, SelectionRows(run_id, o)); !s.ok()) return s;
    if (Status s = InsertBirths(run_id, o.generation + 1, o.births); !s.ok()) return s;
    if (Status s = InsertRows(db_, RejectedDrawRows(run_id, o.rejected)); !s.ok()) return s;
    if (Status s =
            InsertGeneration(run_id, o.generation + 1, next_food_seed, spec, o.next_population);
        !s.ok())
      return s;
  }
  if (Status s = WriteSeal(db_, run_id, int64_t{o.generation} + 1); !s.ok()) return s;
  return txn->Commit();
}

Result<OrganismId> LineageStore::NextOrganismId() {
  Result<int64_t> max = db_.QueryInt("SELECT COALESCE(MAX(id), 0) FROM organisms");
  if (!max.ok()) return max.status();
  return OrganismId::Stored(*max + 1);
}

Result<bool> LineageStore::RunNumbersFree(int64_t run_id, OrganismId first, uint64_t count) {
  Result<Statement> s = db_.Prepare(
      "SELECT (SELECT COUNT(*) FROM runs WHERE id = ?) + "
      "(SELECT COUNT(*) FROM organisms WHERE id BETWEEN ? AND ?)");
  if (!s.ok()) return s.status();
  s->Bind(1, run_id).Bind(2, first).Bind(3, OrganismId(first.value() + count - 1));
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  return s->Int(0) == 0;
}

Result<int64_t> LineageStore::NextRunId() {
  Result<int64_t> max = db_.QueryInt("SELECT COALESCE(MAX(id), 0) FROM runs");
  if (!max.ok()) return max.status();
  return *max + 1;
}

Result<std::vector<RunInfo>> LineageStore::Runs() {
  Result<Statement> s = db_.Prepare(
      "SELECT r.id, r.experiment_id, r.repeat, r.seed, r.seed_organism, r.generations, "
      "EXISTS (SELECT 1 FROM run_ends e WHERE e.run_id = r.id), "
      "(SELECT MAX(generation) FROM generations g WHERE g.run_id = r.id), "
      "EXISTS (SELECT 1 FROM evaluations v WHERE v.run_id = r.id AND v.generation = "
      "  (SELECT MAX(generation) FROM generations g WHERE g.run_id = r.id)) "
      "FROM runs r" +
      std::string(has_worlds_ ? " WHERE r.id NOT IN (SELECT run_id FROM worlds)" : "") +
      " ORDER BY r.id");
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
    if (!s->IsNull(4)) r.seed_organism = OrganismId::Stored(s->Int(4));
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

Result<int> LineageStore::ExperimentEngineVersion(int64_t experiment_id) {
  Result<Statement> s = db_.Prepare("SELECT engine_version FROM experiments WHERE id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment_id);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no experiment " + std::to_string(experiment_id));
  return static_cast<int>(s->Int(0));
}

Result<ExperimentConfig> LineageStore::StoredExperimentConfig(int64_t experiment_id) {
  Result<std::string> text = ExperimentConfigText(experiment_id);
  if (!text.ok()) return text.status();
  Result<int> engine = ExperimentEngineVersion(experiment_id);
  if (!engine.ok()) return engine.status();
  // What simulates an organism checks for the experiment's plugins first (RequirePlugins);
  // reading the config needs none of them.
  Result<ExperimentConfig> config = ParseExperimentConfig(
      *text, path_ + ": stored config of experiment " + std::to_string(experiment_id),
      ComponentNames::kMayBeAbsent);
  if (!config.ok()) return config.status();
  ApplyLegacyProtocol(*config, *engine);
  return config;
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

Result<Genome> LineageStore::OrganismGenome(OrganismId organism) {
  Result<std::string> bytes = OrganismGenomeBytes(db_, Genomes(), organism.stored(), compact_);
  if (!bytes.ok()) {
    if (bytes.status().code() == Status::Code::kNotFound) {
      return Status::NotFound("no organism " + organism.text() + " in " + path_);
    }
    return bytes.status().WithContext(path_);
  }
  // A stored genome may name a plugin's controller: reading it needs no plugin.
  UnknownControllersAllowed reading;
  return DecodeBinary(*bytes, path_ + ": genome of organism " + organism.text());
}

LineageStore::LineageStore(std::optional<WriterLock> lock, Database db, std::string path,
                           bool compact)
    : lock_(std::move(lock)), db_(std::move(db)), path_(std::move(path)), compact_(compact) {}

LineageStore::~LineageStore() = default;

GenomeRows& LineageStore::Genomes() {
  if (!genomes_) genomes_ = std::make_unique<GenomeRows>(db_);
  return *genomes_;
}

std::string ContextHash(const PhysicsConfig& p, const std::string& description_text) {
  std::string text = "physics";
  for (double v : {p.dt, p.gravity, p.erp, p.cfm, p.friction, p.contact_erp, p.contact_cfm,
                   p.density, p.motor_strength, p.max_joint_speed, p.spawn_gap,
                   p.penetration_tolerance, p.contact_max_correcting_vel, p.max_motor_acceleration,
                   p.max_root_speed, p.max_ground_penetration, p.max_settle_energy_gain}) {
    text += " " + FormatDouble(v);
  }
  for (uint32_t v : {p.solver_iterations, p.max_contacts, p.brain_updates_per_step}) {
    text += " " + std::to_string(v);
  }
  return Xxh128Hex(text + "\ndescription " + Xxh128Hex(description_text));
}

std::string DefaultContextHash() {
  return ContextHash(PhysicsConfig{}, std::string(default_description_text()));
}

Status LineageStore::CheckOrganismSealed(OrganismId organism) {
  Status sealed = CheckBirthSealed(db_, organism.stored());
  return sealed.ok() || sealed.code() == Status::Code::kNotFound ? sealed
                                                                 : sealed.WithContext(path_);
}

Result<OrganismContext> LineageStore::Organism(OrganismId organism) {
  OrganismContext c;
  c.organism = organism;
  // What is read of one organism is checked against its birth's seal first (an organism that
  // is not there is reported below, as before).
  if (Status sealed = CheckBirthSealed(db_, organism.stored());
      !sealed.ok() && sealed.code() != Status::Code::kNotFound)
    return sealed.WithContext(path_);
  Result<Genome> genome = OrganismGenome(organism);
  if (!genome.ok()) return genome.status();
  c.genome = std::move(genome).value();
  Result<int64_t> experiment = ExperimentOf(organism);
  if (!experiment.ok()) return experiment.status();
  c.experiment_id = *experiment;
  Result<std::string> config_text = ExperimentConfigText(c.experiment_id);
  if (!config_text.ok()) return config_text.status();
  const std::string source =
      path_ + ": stored config of experiment " + std::to_string(c.experiment_id);
  // A world's organisms live under the world's physics, kept in its own config.
  Result<int64_t> world = has_worlds_ ? db_.QueryInt(
                                            "SELECT count(*) FROM worlds w JOIN runs r ON r.id = "
                                            "w.run_id WHERE r.experiment_id = " +
                                            std::to_string(c.experiment_id))
                                      : Result<int64_t>(int64_t{0});
  if (!world.ok()) return world.status();
  PhysicsConfig physics;
  if (*world > 0) {
    Result<WorldConfig> config = ParseWorldConfig(*config_text, source);
    if (!config.ok()) return config.status();
    physics = config->physics;
  } else {
    Result<ExperimentConfig> config =
        ParseExperimentConfig(*config_text, source, ComponentNames::kMayBeAbsent);
    if (!config.ok()) return config.status();
    physics = config->physics;
  }
  Result<std::string> description_text = ExperimentDescriptionText(c.experiment_id);
  if (!description_text.ok()) return description_text.status();
  UnknownControllersAllowed reading;  // a plugin's controller: reading needs no plugin
  Result<Description> description =
      ParseDescription(*description_text, path_ + ": stored description of experiment " +
                                              std::to_string(c.experiment_id));
  if (!description.ok()) return description.status();
  c.physics = physics;
  c.description = std::move(description).value();
  c.context_hash = ContextHash(c.physics, *description_text);
  return c;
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
      Result<Genome> g = OrganismGenome(OrganismId::Stored(id));
      if (!g.ok()) return g.status();
      it = cache.emplace(id, std::make_shared<const Genome>(std::move(g).value())).first;
    }
    members.push_back({static_cast<uint64_t>(id), it->second});
  }
  return members;
}

}  // namespace forage::store

namespace forage::store {
namespace {

// The first column of every row a query returns, as integers.
Result<std::vector<int64_t>> Ints(Database& db, const std::string& sql,
                                  const std::vector<int64_t>& params) {
  Result<Statement> s = db.Prepare(sql);
  if (!s.ok()) return s.status();
  for (size_t i = 0; i < params.size(); ++i) s->Bind(static_cast<int>(i + 1), params[i]);
  std::vector<int64_t> out;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) return out;
    out.push_back(s->Int(0));
  }
}

}  // namespace

Result<int64_t> LineageStore::NextExperimentId() {
  return db_.QueryInt("SELECT COALESCE(MAX(id), 0) + 1 FROM experiments");
}

Result<std::vector<int64_t>> LineageStore::ExperimentIds() {
  // By its text, so that a world's experiment killed before its run was stored is not one.
  return Ints(db_,
              "SELECT id FROM experiments WHERE substr(config_text, 1, 7) <> '[world]' ORDER BY id",
              {});
}

Result<std::string> LineageStore::ExperimentBuild(int64_t experiment_id) {
  Result<Statement> s = db_.Prepare("SELECT build FROM experiments WHERE id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment_id);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row)
    return Status::NotFound("no experiment " + std::to_string(experiment_id) + " in " + path_);
  return s->Text(0);
}

Result<std::vector<std::string>> LineageStore::Builds() {
  Result<Statement> s = db_.Prepare("SELECT DISTINCT build FROM experiments ORDER BY 1");
  if (!s.ok()) return s.status();
  std::vector<std::string> out;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) return out;
    out.push_back(s->Text(0));
  }
}

Result<std::optional<LineageStore::NamedExperiment>> LineageStore::ExperimentNamed(
    const std::string& name) {
  Result<Statement> s = db_.Prepare(
      "SELECT id, config_text, config_hash FROM experiments WHERE name = ? ORDER BY id LIMIT 1");
  if (!s.ok()) return s.status();
  s->Bind(1, name);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<NamedExperiment>();
  return std::optional<NamedExperiment>(NamedExperiment{s->Int(0), s->Text(1), s->Text(2)});
}

Result<OrganismId> LineageStore::FirstBornId(int64_t run_id, int64_t generation) {
  Result<std::vector<int64_t>> id = Ints(
      db_,
      "SELECT COALESCE(MIN(id), (SELECT COALESCE(MAX(id), 0) + 1 FROM organisms)) FROM organisms "
      "WHERE run_id = ? AND birth_generation = ?",
      {run_id, generation});
  if (!id.ok()) return id.status();
  return OrganismId::Stored(id->at(0));
}

Result<bool> LineageStore::HasOrganism(OrganismId organism) {
  Result<std::vector<int64_t>> found =
      Ints(db_, "SELECT 1 FROM organisms WHERE id = ?", {organism.stored()});
  if (!found.ok()) return found.status();
  return !found->empty();
}

Result<std::vector<LineageStore::EvaluationKey>> LineageStore::EvaluationKeys(
    OrganismId organism, std::optional<int64_t> generation) {
  Result<Statement> s = db_.Prepare(
      "SELECT run_id, generation, food_seed FROM evaluations WHERE organism_id = ? AND (? IS NULL "
      "OR generation = ?) ORDER BY generation");
  if (!s.ok()) return s.status();
  s->Bind(1, organism);
  if (generation) {
    s->Bind(2, *generation).Bind(3, *generation);
  } else {
    s->BindNull(2).BindNull(3);
  }
  std::vector<EvaluationKey> keys;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) return keys;
    keys.push_back({s->Int(0), s->Int(1), static_cast<uint64_t>(s->Int(2))});
  }
}

Result<std::vector<OrganismId>> LineageStore::ValidlyEvaluated(int64_t run_id, int64_t generation) {
  Result<std::vector<int64_t>> ids =
      Ints(db_,
           "SELECT organism_id FROM evaluations WHERE run_id = ? AND generation = ? AND valid = "
           "1 ORDER BY organism_id",
           {run_id, generation});
  if (!ids.ok()) return ids.status();
  std::vector<OrganismId> organisms;
  for (int64_t id : *ids) organisms.push_back(OrganismId::Stored(id));
  return organisms;
}

Result<int64_t> LineageStore::ExperimentOf(OrganismId organism) {
  Result<std::vector<int64_t>> e = Ints(
      db_, "SELECT r.experiment_id FROM organisms o JOIN runs r ON r.id = o.run_id WHERE o.id = ?",
      {organism.stored()});
  if (!e.ok()) return e.status();
  if (e->empty()) {
    return Status::InvalidInput(path_ + ": organism " + organism.text() +
                                " belongs to no stored run");
  }
  return e->front();
}

Result<int64_t> LineageStore::SchemaVersion() {
  return db_.QueryInt("PRAGMA user_version");
}

Result<bool> LineageStore::RenewSnapshot() {
  if (lock_) return true;
  Result<int64_t> before = SchemaVersion();
  if (!before.ok()) return before.status();
  if (Status s = db_.Execute("COMMIT"); !s.ok()) return s.WithContext(path_);
  if (Status s = db_.Execute("BEGIN"); !s.ok()) return s.WithContext(path_);
  Result<int64_t> now = SchemaVersion();  // the first read takes the snapshot
  if (!now.ok()) return now.status().WithContext(path_);
  return *now == *before;
}

Result<std::vector<PluginUse>> LineageStore::ExperimentPlugins(int64_t experiment_id) {
  Result<Statement> s = db_.Prepare(
      "SELECT name, version, file_hash, components FROM experiment_plugins WHERE experiment_id = "
      "? ORDER BY name");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment_id);
  std::vector<PluginUse> uses;
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) return uses;
    uses.push_back({s->Text(0), s->Text(1), s->Text(2), s->Text(3)});
  }
}

}  // namespace forage::store
