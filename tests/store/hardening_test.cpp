// The store under careless and hostile use: which modes may create a store, the writer lock
// through another path, commits that survive a lost WAL, record seals, verify checks that
// cannot pass when their query fails, bounded SQL, and an evolution stopped on request that
// resumes to the store an uninterrupted run writes.
#include <gtest/gtest.h>

#include "store/scratch_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "engine/util/stop_request.h"
#include "run/evolution_driver.h"
#include "run/verify.h"
#include "store/lineage_store.h"
#include "store/store_access.h"
#include "store/store_queries.h"

namespace forage::store {
namespace {

// These tests drive the store through the run layer, as the commands do.
using namespace forage::run;

std::string TempPath(const std::string& name) {
  return test::ScratchPath("hardening", name);
}

ExperimentConfig Small(uint32_t generations = 3) {
  Result<ExperimentConfig> c = ParseExperimentConfig(
      "[experiment]\nname = \"small\"\nseed = 5\ngenerations = " + std::to_string(generations) +
          "\n[population]\nsize = 8\n"
          "[selection]\nelite = 2\nroulette = 2\ntournament = 0\n"
          "[evaluation]\ndirections = 1\ntimer = 1.0\nsettle_time = 0.5\n",
      "small.toml");
  EXPECT_TRUE(c.ok()) << c.status().message();
  return *c;
}

void EvolveInto(const std::string& path, const ExperimentConfig& config) {
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
  ASSERT_TRUE(s.ok()) << s.status().message();
  Result<int64_t> e =
      Evolve(**s, config, std::string(default_description_text()), LocalEvaluator(1), nullptr);
  ASSERT_TRUE(e.ok()) << e.status().message();
}

std::string Contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string Rows(const std::string& path, const std::string& sql) {
  Result<Table> t = ReadOnlySql(path, sql, 10);
  EXPECT_TRUE(t.ok()) << t.status().message();
  std::string out;
  if (!t.ok()) return out;
  for (const Row& row : t->rows) {
    for (const Value& v : row) out += Show(v) + "|";
    out += "\n";
  }
  return out;
}

TEST(StoreModes, OnlyCreateMakesAStoreAndOnlyWhereNothingIs) {
  const std::string missing = TempPath("missing.db");
  for (auto mode :
       {LineageStore::Mode::kRead, LineageStore::Mode::kAppend, LineageStore::Mode::kMigrate}) {
    EXPECT_FALSE(LineageStore::Open(missing, mode).ok());
    struct stat info {};
    EXPECT_NE(::stat(missing.c_str(), &info), 0) << "a store was created by a non-creating mode";
  }
  const std::string empty = TempPath("empty.db");
  std::ofstream(empty).close();
  for (auto mode : {LineageStore::Mode::kRead, LineageStore::Mode::kCreate,
                    LineageStore::Mode::kAppend, LineageStore::Mode::kMigrate}) {
    Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(empty, mode);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.status().message().find("an empty file, not a forage lineage store"),
              std::string::npos)
        << s.status().message();
  }
  EXPECT_EQ(Contents(empty), "");
  EXPECT_FALSE(LineageStore::Open("", LineageStore::Mode::kCreate).ok());
}

TEST(WriterLock, ASecondWriterThroughASymlinkOrHardLinkIsRefused) {
  const std::string path = TempPath("locked.db");
  EvolveInto(path, Small(1));
  Result<std::unique_ptr<LineageStore>> first =
      LineageStore::Open(path, LineageStore::Mode::kAppend);
  ASSERT_TRUE(first.ok()) << first.status().message();
  const std::string symlink = path + ".symlink";
  const std::string hardlink = path + ".hardlink";
  ASSERT_EQ(::symlink(path.c_str(), symlink.c_str()), 0);
  ASSERT_EQ(::link(path.c_str(), hardlink.c_str()), 0);
  Result<std::unique_ptr<LineageStore>> via_symlink =
      LineageStore::Open(symlink, LineageStore::Mode::kAppend);
  ASSERT_FALSE(via_symlink.ok());
  EXPECT_NE(via_symlink.status().message().find("(pid " + std::to_string(::getpid()) + ")"),
            std::string::npos)
      << via_symlink.status().message();
  EXPECT_FALSE(LineageStore::Open(hardlink, LineageStore::Mode::kAppend).ok());
  first->reset();
  EXPECT_TRUE(LineageStore::Open(symlink, LineageStore::Mode::kAppend).ok())
      << "the lock outlived its writer";
}

TEST(Checkpoint, TheMainFileHoldsEveryCommitWhileTheWriterIsStillOpen) {
  const std::string path = TempPath("checkpointed.db");
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_TRUE(
      Evolve(**s, Small(3), std::string(default_description_text()), LocalEvaluator(1), nullptr)
          .ok());
  // The store is still open, so its WAL is still there: copying the main file alone is what
  // a lost WAL leaves.
  const std::string copy = TempPath("main-file-only.db");
  std::ofstream(copy, std::ios::binary) << Contents(path);
  EXPECT_EQ(Rows(copy, "SELECT COUNT(*) FROM generations"), "3|\n");
  EXPECT_EQ(Rows(copy, "SELECT COUNT(*) FROM run_ends"), "1|\n");
}

TEST(ReadOnly, ReadingNeverWritesTheStore) {
  const std::string path = TempPath("read.db");
  EvolveInto(path, Small(2));
  const std::string before = Contents(path);
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kRead);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_FALSE(StoreAccess::Db(**s).Execute("CREATE TABLE x (y)").ok()) << "a reader could write";
  Result<VerifyReport> report = Verify(**s, 1, 1, LocalEvaluator(1));
  ASSERT_TRUE(report.ok()) << report.status().message();
  EXPECT_TRUE(report->ok());
  s->reset();
  EXPECT_EQ(Contents(path), before);
}

TEST(Sql, EmptyStatementsAndHugeValuesAreErrorsNotCrashes) {
  const std::string path = TempPath("sql.db");
  EvolveInto(path, Small(1));
  for (const char* empty : {"", " ", ";", "-- comment", "/* x */ ;"}) {
    Result<Table> t = ReadOnlySql(path, empty, 5);
    ASSERT_FALSE(t.ok()) << "'" << empty << "'";
    EXPECT_NE(t.status().message().find("an empty statement"), std::string::npos);
  }
  for (const char* huge : {"SELECT printf('%.*c', 2000000000, 'x')", "SELECT zeroblob(1000000000)",
                           "SELECT format('%*d', 1000000000, 1)"}) {
    Result<Table> t = ReadOnlySql(path, huge, 5);
    ASSERT_FALSE(t.ok()) << huge;
    EXPECT_EQ(t.status().code(), Status::Code::kLimitExceeded) << t.status().message();
  }
  // Ordinary formatting still gives SQLite's own result.
  EXPECT_EQ(Rows(path, "SELECT printf('%5.2f|%d|%s|%05d', 3.14159, 42, 'ab', 7)"),
            "' 3.14|42|ab|00007'|\n");
}

TEST(Verify, ACheckWhoseQueryFailsIsAProblem) {
  const std::string path = TempPath("broken.db");
  EvolveInto(path, Small(1));
  {
    Result<Database> db = Database::Open(path, Database::Access::kReadWrite);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(db->Execute("DROP TRIGGER selections_append_only_update; DROP TRIGGER "
                            "selections_append_only_delete; DROP TABLE selections")
                    .ok());
  }
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kRead);
  ASSERT_TRUE(s.ok()) << s.status().message();
  Result<VerifyReport> report = Verify(**s, 0, 1, LocalEvaluator(1));
  ASSERT_TRUE(report.ok()) << report.status().message();
  EXPECT_FALSE(report->ok());
  bool could_not_run = false;
  for (const VerifyCheck& c : report->checks) {
    for (const std::string& p : c.problems) {
      could_not_run = could_not_run || p.find("the check could not run") != std::string::npos;
    }
  }
  EXPECT_TRUE(could_not_run);
}

// A small evolution of `generations`, `tamper` executed on it, then verify's every problem.
Result<VerifyReport> VerifyTampered(const char* tamper, uint32_t generations) {
  const std::string path = TempPath("tampered.db");
  EvolveInto(path, Small(generations));
  {
    Result<Database> db = Database::Open(path, Database::Access::kReadWrite);
    if (!db.ok()) return db.status();
    if (Status s = db->Execute(tamper); !s.ok()) return s;
  }
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kRead);
  if (!s.ok()) return s.status();
  return Verify(**s, 0, 1, LocalEvaluator(1));
}

TEST(Verify, RecordSealsCatchAChangedExperimentOrRun) {
  for (const char* tamper :
       {"DROP TRIGGER experiments_append_only_update; UPDATE experiments SET build = 'forged'",
        "DROP TRIGGER experiments_append_only_update; UPDATE experiments SET name = 'other'",
        "DROP TRIGGER runs_append_only_update; UPDATE runs SET seed = 6"}) {
    Result<VerifyReport> report = VerifyTampered(tamper, 1);
    ASSERT_TRUE(report.ok()) << report.status().message();
    EXPECT_FALSE(report->ok()) << tamper;
  }
}

TEST(Verify, ATamperedRejectedDrawOrAnInvalidMemberIsCaught) {
  // Each tamper names what verify must say; the seal chain catches every one as well.
  const std::pair<const char*, const char*> cases[] = {
      {"DROP TRIGGER rejected_draws_append_only_update; UPDATE rejected_draws SET attempt = "
       "attempt + 1000 WHERE generation = 0",
       "is not before organism"},
      {"DROP TRIGGER rejected_draws_append_only_delete; DELETE FROM rejected_draws WHERE "
       "generation = 0",
       "seal"},
      {"DROP TRIGGER evaluation_rows_append_only_update; UPDATE evaluation_rows SET valid = 0 "
       "WHERE generation = 0",
       "is invalid, but this experiment draws invalid births again"}};
  const std::string path = TempPath("untampered.db");
  EvolveInto(path, Small(2));
  ASSERT_NE(Rows(path, "SELECT COUNT(*) FROM rejected_draws WHERE generation = 0"), "0|\n");
  for (const auto& [tamper, expected] : cases) {
    Result<VerifyReport> report = VerifyTampered(tamper, 2);
    ASSERT_TRUE(report.ok()) << report.status().message();
    EXPECT_FALSE(report->ok()) << tamper;
    std::string all;
    for (const VerifyCheck& c : report->checks)
      for (const std::string& p : c.problems) all += p + "\n";
    EXPECT_NE(all.find(expected), std::string::npos) << tamper << "\n" << all;
  }
}

TEST(Stop, AStopRequestLeavesWholeGenerationsAndResumeGivesTheUninterruptedStore) {
  const ExperimentConfig config = Small(4);
  const std::string whole = TempPath("whole.db");
  EvolveInto(whole, config);
  const std::string stopped = TempPath("stopped.db");
  {
    Result<std::unique_ptr<LineageStore>> s =
        LineageStore::Open(stopped, LineageStore::Mode::kCreate);
    ASSERT_TRUE(s.ok());
    int generations_seen = 0;
    Result<int64_t> e = Evolve(**s, config, std::string(default_description_text()),
                               LocalEvaluator(2), [&](const Progress&) {
                                 if (++generations_seen == 2) RequestStop(2);
                               });
    ClearStopRequest();
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.status().code(), Status::Code::kInterrupted) << e.status().message();
  }
  EXPECT_EQ(Rows(stopped, "SELECT COUNT(*) FROM run_ends"), "0|\n");
  {
    Result<std::unique_ptr<LineageStore>> s =
        LineageStore::Open(stopped, LineageStore::Mode::kAppend);
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(Resume(**s, LocalEvaluator(1), nullptr).ok());
  }
  for (const char* table : {"organisms", "evaluations", "simulations", "population", "seals",
                            "selections", "run_ends", "record_seals"}) {
    const std::string sql = std::string("SELECT * FROM ") + table + " ORDER BY 1, 2";
    EXPECT_EQ(Rows(stopped, sql), Rows(whole, sql)) << table;
  }
}

}  // namespace
}  // namespace forage::store
