// The lineage store: schema equals migrations, append-only, a small evolution's rows and
// references, thread-count independence, and refusal of foreign, corrupt, newer and locked stores.
#include <gtest/gtest.h>

#include "store/scratch_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <functional>
#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/util/number_format.h"
#include "run/evolution_driver.h"
#include "store/genome_rows.h"
#include "store/lineage_store.h"
#include "store/migrations.h"
#include "store/store_access.h"
#include "store/store_queries.h"
#include "store/table_catalogue.h"

namespace forage::store {
namespace {

using run::Evolve;

std::string TempPath(const std::string& name) {
  return test::ScratchPath("store_test", name);
}

std::string FormatDoubleForDump(double d) {
  return forage::FormatDouble(d);
}

std::string Dump(Database& db, const std::string& sql) {
  Result<Table> t = Collect(db, sql, {});
  EXPECT_TRUE(t.ok()) << t.status().message();
  if (!t.ok()) return "<error>";
  std::ostringstream out;
  for (const auto& row : t->rows) {
    for (const Value& v : row) {
      if (const auto* i = std::get_if<int64_t>(&v)) out << *i;
      if (const auto* d = std::get_if<double>(&v)) out << FormatDoubleForDump(*d);
      if (const auto* s = std::get_if<std::string>(&v)) out << *s;
      out << '|';
    }
    out << '\n';
  }
  return out.str();
}

ExperimentConfig Tiny() {
  Result<ExperimentConfig> c = ParseExperimentConfig(
      "[experiment]\nname = \"tiny\"\nseed = 7\ngenerations = 3\nrepeats = 2\n"
      "[population]\nsize = 12\n"
      "[selection]\nelite = 1\nroulette = 2\ntournament = 1\ntournament_size = 3\n"
      "[evaluation]\ndirections = 1\ntimer = 1.0\nsettle_time = 0.5\n",
      "tiny.toml");
  EXPECT_TRUE(c.ok()) << c.status().message();
  return *c;
}

const char* const kTables[] = {"experiments", "runs",        "genomes",    "organisms",
                               "mutations",   "generations", "population", "evaluations",
                               "simulations", "selections",  "run_ends",   "rejected_draws"};

std::string DumpAll(Database& db) {
  std::string all;
  for (const char* table : kTables)
    all += std::string(table) + "\n" +
           Dump(db, std::string("SELECT * FROM ") + table + " ORDER BY 1, 2");
  // What the views stand on, packed genomes included, bit for bit.
  for (const char* sql :
       {"SELECT id, hex(hash), size, reference1, reference2, reads, hex(data) FROM genome_rows "
        "ORDER BY id",
        "SELECT * FROM organism_rows ORDER BY id", "SELECT * FROM mutation_rows ORDER BY 1, 2",
        "SELECT * FROM mutation_sites ORDER BY 1, 2", "SELECT * FROM mutation_values ORDER BY 1, 2",
        "SELECT run_id, generation, organism_id, sim, hex(trajectory_hash), hex(checkpoints) "
        "FROM simulation_rows ORDER BY 1, 2, 3, 4"})
    all += std::string(sql) + "\n" + Dump(db, sql);
  return all;
}

std::string EvolveInto(const std::string& path, const ExperimentConfig& config, unsigned threads) {
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
  EXPECT_TRUE(s.ok()) << s.status().message();
  Result<int64_t> e = Evolve(**s, config, std::string(default_description_text()),
                             LocalEvaluator(threads), nullptr);
  EXPECT_TRUE(e.ok()) << e.status().message();
  return DumpAll(StoreAccess::Db(**s));
}

TEST(Schema, MigrationsProduceSchemaSql) {
  Result<Database> migrated = Database::Open(":memory:", Database::Access::kReadWriteCreate);
  ASSERT_TRUE(migrated.ok());
  ASSERT_TRUE(Migrate(*migrated).ok());
  std::ifstream in(std::string(FORAGE_SOURCE_DIR) + "/schema/schema.sql");
  std::stringstream schema;
  schema << in.rdbuf();
  Result<Database> direct = Database::Open(":memory:", Database::Access::kReadWriteCreate);
  ASSERT_TRUE(direct.ok());
  ASSERT_TRUE(direct->Execute(schema.str()).ok());
  const std::string query =
      "SELECT type, name, tbl_name, sql FROM sqlite_master ORDER BY type, name";
  EXPECT_EQ(Dump(*migrated, query), Dump(*direct, query));
  EXPECT_FALSE(Dump(*migrated, query).empty());
  EXPECT_EQ(*migrated->QueryInt("PRAGMA user_version"), CurrentSchemaVersion());
  EXPECT_EQ(*migrated->QueryInt("PRAGMA application_id"), kApplicationId);
}

TEST(Store, SmallEvolutionHasTheExpectedRowsAndEveryReferenceResolves) {
  const std::string path = TempPath("small.db");
  const ExperimentConfig c = Tiny();
  EvolveInto(path, c, 2);
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kRead);
  ASSERT_TRUE(s.ok()) << s.status().message();
  Database& db = StoreAccess::Db(**s);
  auto count = [&](const std::string& sql) { return *db.QueryInt(sql); };
  const int64_t runs = c.repeats, gens = c.generations, pop = c.population, kept = c.survivors();
  EXPECT_EQ(count("SELECT COUNT(*) FROM runs"), runs);
  EXPECT_EQ(count("SELECT COUNT(*) FROM generations"), runs * gens);
  EXPECT_EQ(count("SELECT COUNT(*) FROM population"), runs * gens * pop);
  EXPECT_EQ(count("SELECT COUNT(*) FROM organisms"), runs * (pop + (gens - 1) * (pop - kept)));
  EXPECT_EQ(count("SELECT COUNT(*) FROM selections"), runs * (gens - 1) * kept);
  EXPECT_EQ(count("SELECT COUNT(*) FROM run_ends"), runs);
  // Every slot's organism is evaluated exactly once per generation.
  EXPECT_EQ(
      count(
          "SELECT COUNT(*) FROM (SELECT DISTINCT run_id, generation, organism_id FROM population)"),
      count("SELECT COUNT(*) FROM evaluations"));
  // One simulation per valid evaluation (one direction); invalid organisms are never simulated.
  EXPECT_EQ(count("SELECT COUNT(*) FROM simulations"),
            count("SELECT COUNT(*) FROM evaluations WHERE valid = 1"));
  EXPECT_EQ(count("SELECT COUNT(*) FROM evaluations WHERE valid = 0 AND (fitness <> 0 OR "
                  "invalid_reason IS NULL)"),
            0);
  // Organism ids are one sequence per store, born exactly once.
  EXPECT_EQ(count("SELECT MAX(id) - MIN(id) + 1 FROM organisms"),
            count("SELECT COUNT(*) FROM organisms"));
  // References: foreign keys, parents, genomes.
  EXPECT_EQ(Dump(db, "PRAGMA foreign_key_check"), "");
  EXPECT_EQ(count("SELECT COUNT(*) FROM organisms o WHERE o.parent1 IS NOT NULL AND NOT EXISTS "
                  "(SELECT 1 FROM organisms p WHERE p.id = o.parent1 AND p.id < o.id)"),
            0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM organisms WHERE operator IN ('crossover', 'graft') AND "
                  "parent2 IS NULL"),
            0);
  EXPECT_EQ(
      count("SELECT COUNT(*) FROM organisms WHERE operator = 'random' AND birth_generation <> 0"),
      0);
  // Every genome unpacks to bytes that hash to what the genomes view shows.
  Result<Statement> st = db.Prepare("SELECT id, hash FROM genomes");
  ASSERT_TRUE(st.ok());
  GenomeRows genomes(db);
  int64_t unpacked = 0;
  while (*st->Step()) {
    Result<std::string> bytes = genomes.Bytes(st->Int(0));
    ASSERT_TRUE(bytes.ok()) << bytes.status().message();
    Result<Genome> g = DecodeBinary(*bytes, "store");
    ASSERT_TRUE(g.ok()) << g.status().message();
    EXPECT_EQ(ContentHash(*g), st->Text(1));
    ++unpacked;
  }
  EXPECT_EQ(unpacked, count("SELECT COUNT(DISTINCT genome_hash) FROM organisms"));
  // forage history computes what the fitness_history view does.
  for (int64_t run = 1; run <= runs; ++run) {
    Result<Table> history = HistoryOf(**s, run);
    ASSERT_TRUE(history.ok());
    Result<Table> view =
        Collect(db,
                "SELECT generation, best, mean, median, max_foods_absorbed, organisms "
                "FROM fitness_history WHERE run_id = ? ORDER BY generation",
                {run});
    ASSERT_TRUE(view.ok());
    ASSERT_EQ(history->rows.size(), view->rows.size());
    for (size_t r = 0; r < view->rows.size(); ++r) {
      for (size_t col = 0; col < view->rows[r].size(); ++col) {
        const Value& a = history->rows[r][col];
        const Value& b = view->rows[r][col];
        if (std::holds_alternative<double>(a) && std::holds_alternative<double>(b)) {
          EXPECT_NEAR(std::get<double>(a), std::get<double>(b),
                      1e-9 * (1 + std::fabs(std::get<double>(b))));
        } else {
          EXPECT_EQ(a, b) << r << "," << col;
        }
      }
    }
  }
  // Views answer.
  EXPECT_EQ(count("SELECT COUNT(*) FROM fitness_history"), runs * gens);
  EXPECT_EQ(count("SELECT COUNT(*) FROM organism_summary"),
            count("SELECT COUNT(*) FROM organisms"));
  const int64_t newest = count("SELECT MAX(id) FROM organisms");
  Result<Table> lineage = LineageOf(**s, OrganismId::Stored(newest));
  ASSERT_TRUE(lineage.ok());
  EXPECT_GE(lineage->rows.size(), 2u);
  EXPECT_EQ(std::get<int64_t>(lineage->rows.back()[0]), newest);
  EXPECT_EQ(std::get<std::string>(lineage->rows.front()[4]), "random");
  EXPECT_EQ(
      count("SELECT COUNT(*) FROM line_of_descent WHERE organism_id = " + std::to_string(newest)),
      static_cast<int64_t>(lineage->rows.size()));
  std::remove(path.c_str());
}

TEST(Store, SameRowsForAnyThreadCount) {
  const ExperimentConfig c = Tiny();
  const std::string one = EvolveInto(TempPath("t1.db"), c, 1);
  const std::string two = EvolveInto(TempPath("t2.db"), c, 2);
  const std::string four = EvolveInto(TempPath("t4.db"), c, 4);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, four);
  EXPECT_NE(one.find("evaluations"), std::string::npos);
}

// docs/protocol.md section 2: an invalid birth is drawn again, never a population member, and
// every rejected draw is on record with its reason.
TEST(Store, EveryPopulationSlotHoldsAValidOrganismAndRejectedDrawsAreStored) {
  const std::string path = TempPath("full.db");
  EvolveInto(path, Tiny(), 2);
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kRead);
  ASSERT_TRUE(s.ok()) << s.status().message();
  Database& db = StoreAccess::Db(**s);
  auto count = [&](const std::string& sql) { return *db.QueryInt(sql); };
  const ExperimentConfig c = Tiny();
  EXPECT_EQ(count("SELECT COUNT(*) FROM population"), c.repeats * c.generations * c.population);
  EXPECT_EQ(count("SELECT COUNT(*) FROM population p JOIN evaluations e ON e.run_id = p.run_id "
                  "AND e.generation = p.generation AND e.organism_id = p.organism_id "
                  "WHERE e.valid = 0"),
            0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM evaluations WHERE valid = 0"), 0);
  // Random genomes of the built-in description are mostly invalid: generation 0 rejects many.
  EXPECT_GT(count("SELECT COUNT(*) FROM rejected_draws WHERE generation = 0"), c.population);
  EXPECT_EQ(count("SELECT COUNT(*) FROM rejected_draws WHERE reason = ''"), 0);
  // A slot's draws are numbered from 0 without a gap, and its organism is the draw after them.
  EXPECT_EQ(count("SELECT COUNT(*) FROM (SELECT run_id, generation, slot, COUNT(*) AS n, "
                  "MAX(attempt) AS last FROM rejected_draws GROUP BY 1, 2, 3) WHERE last + 1 != n"),
            0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM rejected_draws r JOIN organisms o ON o.run_id = r.run_id "
                  "AND o.birth_generation = r.generation AND o.birth_slot = r.slot "
                  "WHERE o.rng_slot >> 32 <= r.attempt"),
            0);
}

TEST(Store, LogTablesAreAppendOnly) {
  const std::string path = TempPath("append.db");
  ExperimentConfig c = Tiny();
  c.repeats = 1;
  c.generations = 2;
  EvolveInto(path, c, 1);
  Result<Database> db = Database::Open(path, Database::Access::kReadWrite);
  ASSERT_TRUE(db.ok());
  // Every append-only table of the catalogue that a small evolution fills, through the table
  // users read and the table behind it (Catalogued.EveryAppendOnlyTableRefusesUpdatesAndDeletes-
  // OfARow covers the others with rows of their own).
  size_t tested = 0;
  for (const StoredTable& t : Catalogue()) {
    if (!t.append_only) continue;
    Result<int64_t> rows = db->QueryInt("SELECT count(*) FROM " + std::string(t.stored_in()));
    ASSERT_TRUE(rows.ok());
    if (*rows == 0) continue;
    ++tested;
    std::vector<std::pair<std::string, std::string>> objects = {
        {std::string(t.name), std::string(t.columns.back().name)}};
    if (!t.rows_table.empty()) {
      const std::string last(t.rows_columns.substr(t.rows_columns.rfind(", ") + 2));
      objects.emplace_back(std::string(t.rows_table), last.substr(0, last.find(' ')));
    }
    for (const auto& [table, column] : objects) {
      for (const std::string& sql :
           {"UPDATE " + table + " SET " + column + " = " + column, "DELETE FROM " + table}) {
        const Status s = db->Execute(sql);
        EXPECT_FALSE(s.ok()) << sql;
        EXPECT_NE(s.message().find("append-only"), std::string::npos) << sql << ": " << s.message();
      }
    }
  }
  EXPECT_GE(tested, 15u);  // experiments, runs, genomes, organisms, ... seals, executions
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Store, RefusesWhatIsNotAForageStoreAndLeavesItAlone) {
  struct Case {
    const char* name;
    std::function<void(const std::string&)> make;
    LineageStore::Mode mode;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"text", [](const std::string& p) { WriteFile(p, "hello, I am a text file\n"); },
       LineageStore::Mode::kCreate, "not a forage lineage store (not an SQLite database)"},
      {"random bytes",
       [](const std::string& p) { WriteFile(p, std::string("\x13\x37\x00\xff garbage", 13)); },
       LineageStore::Mode::kRead, "not an SQLite database"},
      {"zero length", [](const std::string& p) { WriteFile(p, ""); }, LineageStore::Mode::kRead,
       "an empty file"},
      {"another application",
       [](const std::string& p) {
         Result<Database> db = Database::Open(p, Database::Access::kReadWriteCreate);
         (void)db->Execute("CREATE TABLE accounts (id INTEGER); PRAGMA application_id = 1234");
       },
       LineageStore::Mode::kCreate, "another application (application_id 1234)"},
      {"newer schema",
       [](const std::string& p) {
         Result<Database> db = Database::Open(p, Database::Access::kReadWriteCreate);
         (void)Migrate(*db);
         (void)db->Execute("PRAGMA user_version = 99");
       },
       LineageStore::Mode::kCreate,
       "schema version 99 is newer than this forage supports (" +
           std::to_string(CurrentSchemaVersion()) + ")"},
  };
  for (const Case& c : cases) {
    const std::string path = TempPath("bad.db");
    c.make(path);
    const std::string before = ReadFile(path);
    Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, c.mode);
    ASSERT_FALSE(s.ok()) << c.name;
    EXPECT_NE(s.status().message().find(c.expected), std::string::npos)
        << c.name << ": " << s.status().message();
    EXPECT_EQ(s.status().message().rfind(path, 0), 0u) << c.name;  // names the file
    EXPECT_EQ(ReadFile(path), before) << c.name;
  }
}

// A reader holds one snapshot (rows that agree with each other) until it renews it; then it
// sees what a writer committed meanwhile (forage serve renews per page).
TEST(Store, ReaderSeesCommitsOnlyOnceItRenewsItsSnapshot) {
  const std::string path = TempPath("renew.db");
  ExperimentConfig c = Tiny();
  c.repeats = 1;
  EvolveInto(path, c, 1);
  Result<std::unique_ptr<LineageStore>> reader =
      LineageStore::Open(path, LineageStore::Mode::kRead);
  ASSERT_TRUE(reader.ok()) << reader.status().message();
  Database& db = StoreAccess::Db(**reader);
  const int64_t runs = *db.QueryInt("SELECT COUNT(*) FROM runs");
  {
    Result<std::unique_ptr<LineageStore>> writer =
        LineageStore::Open(path, LineageStore::Mode::kAppend);
    ASSERT_TRUE(writer.ok()) << writer.status().message();
    Result<int64_t> e =
        Evolve(**writer, c, std::string(default_description_text()), LocalEvaluator(1), nullptr);
    ASSERT_TRUE(e.ok()) << e.status().message();
  }
  EXPECT_EQ(*db.QueryInt("SELECT COUNT(*) FROM runs"), runs);  // still its own snapshot
  Result<bool> same_layout = (*reader)->RenewSnapshot();
  ASSERT_TRUE(same_layout.ok()) << same_layout.status().message();
  EXPECT_TRUE(*same_layout);
  EXPECT_EQ(*db.QueryInt("SELECT COUNT(*) FROM runs"), runs + 1);
}

// A writer opened and closed in a process that also reads the store (forage serve measuring
// from a page) must leave the readers' SQLite locks in place: closing any descriptor of the
// store file drops every POSIX lock the process holds on it, and a reader without its lock
// lets another process's last close delete the WAL index under it, after which the reader
// never sees a commit again.
TEST(Store, AWriterClosedBesideAReaderLeavesTheReaderSeeingNewCommits) {
  const std::string path = TempPath("beside.db");
  ExperimentConfig c = Tiny();
  c.repeats = 1;
  EvolveInto(path, c, 1);
  Result<std::unique_ptr<LineageStore>> reader =
      LineageStore::Open(path, LineageStore::Mode::kRead);
  ASSERT_TRUE(reader.ok()) << reader.status().message();
  auto write_here = [&] {
    Result<std::unique_ptr<LineageStore>> writer =
        LineageStore::Open(path, LineageStore::Mode::kAppend);
    ASSERT_TRUE(writer.ok()) << writer.status().message();
    Result<int64_t> e =
        Evolve(**writer, c, std::string(default_description_text()), LocalEvaluator(1), nullptr);
    ASSERT_TRUE(e.ok()) << e.status().message();
  };
  write_here();
  // Another process opens the store and closes it: with the reader's lock in place, it is not
  // the last connection and leaves the WAL index alone.
  ASSERT_EQ(std::system(("sqlite3 '" + path + "' 'SELECT COUNT(*) FROM runs' >/dev/null").c_str()),
            0);
  struct stat index {};
  EXPECT_EQ(::stat((path + "-shm").c_str(), &index), 0) << "the WAL index was deleted";
  write_here();
  Result<bool> renewed = (*reader)->RenewSnapshot();
  ASSERT_TRUE(renewed.ok()) << renewed.status().message();
  EXPECT_EQ(*StoreAccess::Db(**reader).QueryInt("SELECT COUNT(*) FROM runs"), 3);
}

TEST(Store, SecondWriterIsRefusedAtOnce) {
  const std::string path = TempPath("locked.db");
  Result<std::unique_ptr<LineageStore>> first =
      LineageStore::Open(path, LineageStore::Mode::kCreate);
  ASSERT_TRUE(first.ok());
  Result<std::unique_ptr<LineageStore>> second =
      LineageStore::Open(path, LineageStore::Mode::kCreate);
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.status().message().find("another forage process (pid " +
                                           std::to_string(::getpid()) + ")"),
            std::string::npos)
      << second.status().message();
  // Readers are welcome meanwhile.
  EXPECT_TRUE(LineageStore::Open(path, LineageStore::Mode::kRead).ok());
  first->reset();
  EXPECT_TRUE(LineageStore::Open(path, LineageStore::Mode::kCreate).ok());
}

TEST(Sql, ReadOnlyAndOneStatement) {
  const std::string path = TempPath("sql.db");
  ExperimentConfig c = Tiny();
  c.repeats = 1;
  c.generations = 2;
  EvolveInto(path, c, 2);
  const std::string before = ReadFile(path);
  Result<Table> ok = ReadOnlySql(path, "SELECT COUNT(*) AS n FROM organisms", 5);
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_EQ(ok->columns[0], "n");
  EXPECT_EQ(std::get<int64_t>(ok->rows[0][0]), 12 + 8);
  const std::pair<const char*, const char*> refused[] = {
      {"DELETE FROM organisms", "refused"},
      {"INSERT INTO genomes (hash) VALUES ('x')", "refused"},
      {"INSERT INTO genome_rows (hash) VALUES (x'00')", "refused"},
      {"UPDATE runs SET seed = 0", "refused"},
      {"DROP TABLE runs", "refused"},
      {"ATTACH DATABASE 'other.db' AS other", "refused"},
      {"PRAGMA writable_schema = 1", "refused"},
      {"SELECT load_extension('x')", "refused"},
      {"SELECT 1; DELETE FROM organisms", "one statement only"},
      {"SELECT 1; SELECT 2", "one statement only"},
      {"WITH RECURSIVE r(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM r) SELECT COUNT(*) FROM r",
       "time limit"},
      {"SELEC 1", "sql:"},
  };
  for (const auto& [sql, expected] : refused) {
    Result<Table> t = ReadOnlySql(path, sql, 0.5);
    ASSERT_FALSE(t.ok()) << sql;
    EXPECT_NE(t.status().message().find(expected), std::string::npos)
        << sql << ": " << t.status().message();
  }
  EXPECT_EQ(ReadFile(path), before);
}

}  // namespace
}  // namespace forage::store
