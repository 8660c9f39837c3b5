// A store is made whole or not at all, and converted whole or not at all: what a kill during
// creation or migration can leave behind, and what forage does with it on the next run.
#include <gtest/gtest.h>

#include "store/scratch_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "store/lineage_store.h"
#include "store/migrations.h"

namespace forage::store {
namespace {

std::string Path(const std::string& name) {
  return test::ScratchPath("store_creation", name);
}

bool Exists(const std::string& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int64_t Version(const std::string& path) {
  Result<Database> db = Database::Open(path, Database::Access::kReadOnly);
  EXPECT_TRUE(db.ok()) << db.status().message();
  if (!db.ok()) return -1;
  Result<int64_t> v = db->QueryInt("PRAGMA user_version");
  return v.ok() ? *v : -1;
}

// A store of the previous layout (version 9) with one experiment's rows.
std::string PreviousLayoutStore(const std::string& name) {
  const std::string path = Path(name);
  Result<Database> db = Database::Open(path, Database::Access::kReadWriteCreate);
  EXPECT_TRUE(db.ok());
  EXPECT_TRUE(
      db->Execute(ReadFile(std::string(FORAGE_SOURCE_DIR) + "/tests/data/engine3-store.sql")).ok());
  return path;
}

TEST(StoreCreation, ALeftoverOfAKilledCreationIsReplacedByAWholeStore) {
  const std::string path = Path("new.db");
  std::ofstream(path + ".creating", std::ios::binary) << "half a store";
  std::ofstream(path + ".creating-wal", std::ios::binary) << "half a WAL";
  {
    Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
    ASSERT_TRUE(s.ok()) << s.status().message();
  }
  EXPECT_EQ(Version(path), CurrentSchemaVersion());
  EXPECT_FALSE(Exists(path + ".creating"));
  EXPECT_FALSE(Exists(path + ".creating-wal"));
}

TEST(StoreCreation, ACreationThatCannotFinishLeavesNoFileAtThePath) {
  const std::string path = Path("blocked.db");
  ASSERT_EQ(::mkdir((path + ".creating").c_str(), 0755), 0);
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find(".creating: a directory where forage keeps a temporary file"),
            std::string::npos)
      << s.status().message();
  EXPECT_FALSE(Exists(path));
}

TEST(StoreCreation, AStoreHalfMadeByAnEarlierForageIsTakenUpByTheCreatingCommand) {
  const std::string path = Path("half.db");
  {
    Result<Database> db = Database::Open(path, Database::Access::kReadWriteCreate);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(Migrate(*db, 3).ok());  // killed after its third migration, no experiment yet
  }
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
  ASSERT_TRUE(s.ok()) << s.status().message();
  s->reset();
  EXPECT_EQ(Version(path), CurrentSchemaVersion());
  EXPECT_FALSE(Exists(path + ".v3.bak")) << "an empty store needs no backup";
}

TEST(Migration, AllStepsAndWhatFinishesThemAreOneTransaction) {
  const std::string path = PreviousLayoutStore("interrupted.db");
  const std::string before = ReadFile(path);
  {
    Result<Database> db = Database::Open(path, Database::Access::kReadWrite);
    ASSERT_TRUE(db.ok());
    Status failed = Migrate(*db, CurrentSchemaVersion(), [](Database&) {
      return Status::IoError("the sealing was interrupted");
    });
    EXPECT_FALSE(failed.ok());
  }
  EXPECT_EQ(Version(path), 9) << "a failure after the schema steps must undo them";
  EXPECT_EQ(ReadFile(path), before);
}

TEST(Migration, AnOldLayoutWithADroppedTableOrARenamedColumnIsRefusedUntouched) {
  for (const char* damage : {"DROP TABLE knockout_results",
                             "ALTER TABLE maps RENAME COLUMN resolution TO cells_across"}) {
    const std::string path = PreviousLayoutStore("damaged.db");
    {
      Result<Database> db = Database::Open(path, Database::Access::kReadWrite);
      ASSERT_TRUE(db.ok());
      ASSERT_TRUE(db->Execute(damage).ok()) << damage;
    }
    const std::string before = ReadFile(path);
    Result<std::unique_ptr<LineageStore>> s =
        LineageStore::Open(path, LineageStore::Mode::kMigrate);
    ASSERT_FALSE(s.ok()) << damage;
    EXPECT_NE(s.status().message().find("the layout is not that of a version-9 store"),
              std::string::npos)
        << s.status().message();
    EXPECT_EQ(Version(path), 9);
    EXPECT_EQ(ReadFile(path), before) << damage;
    EXPECT_FALSE(Exists(path + ".v9.bak")) << damage;
  }
}

TEST(Migration, ALeftoverPartialBackupIsReplacedAndTheBackupIsAWholeStore) {
  const std::string path = PreviousLayoutStore("backed-up.db");
  std::ofstream(path + ".v9.bak.partial", std::ios::binary) << "killed while copying";
  {
    Result<std::unique_ptr<LineageStore>> s =
        LineageStore::Open(path, LineageStore::Mode::kMigrate);
    ASSERT_TRUE(s.ok()) << s.status().message();
  }
  EXPECT_FALSE(Exists(path + ".v9.bak.partial"));
  EXPECT_EQ(Version(path + ".v9.bak"), 9);
  EXPECT_EQ(Version(path), CurrentSchemaVersion());
}

}  // namespace
}  // namespace forage::store
