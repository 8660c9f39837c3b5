// Many worlds at once: a batch numbers each world's organisms from its own block of ids, so
// that its worlds run one at a time, three at once or two at once on two threads each give
// the same store, row for row; a world whose next id another run took is refused.
#include <gtest/gtest.h>

#include "engine/genome/description.h"
#include "engine/genome/test_genomes.h"
#include "run/world_driver.h"
#include "store/scratch_folder.h"
#include "store/store_access.h"
#include "store/world_store.h"

namespace forage::run {
namespace {

using store::LineageStore;

WorldSetup BatchSetup() {
  WorldSetup s;
  s.description = DefaultDescription();
  s.growth = GrowthOptions::FromDescription(s.description);
  WorldConfig& c = s.config;
  c.seconds = 6;
  c.epoch = 2;
  c.census = 1;
  c.size = 10;
  c.founders = 4;
  c.cap = 12;
  c.food_rate = 3;
  c.food_max = 10;
  c.food_energy = 60;
  c.reproduce_at = 110;
  c.motor_cost = 0.0001;
  c.seed_organism = "";
  c.genome = "forager.genome";
  return s;
}

const std::vector<uint64_t> kSeeds = {7, 8, 9};

std::unique_ptr<LineageStore> Founded(const std::string& path, std::vector<int64_t>& runs) {
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
  EXPECT_TRUE(s.ok()) << s.status().message();
  const WorldSeed forager{std::make_shared<const Genome>(test::DemoForager())};
  Result<std::vector<int64_t>> founded = FoundStoredWorlds(
      **s, BatchSetup(), std::string(default_description_text()), forager, forager, {}, kSeeds);
  EXPECT_TRUE(founded.ok()) << founded.status().message();
  runs = *founded;
  return std::move(s).value();
}

std::vector<WorldGoal> Goals(LineageStore& store, const std::vector<int64_t>& runs) {
  std::vector<WorldGoal> goals;
  for (int64_t r : runs) {
    Result<store::WorldRecord> w = store::FindWorld(store, r);
    EXPECT_TRUE(w.ok());
    goals.push_back({*w, 3});
  }
  return goals;
}

// Every row of every table but executions, each table's rows in key order.
std::string Dump(LineageStore& store) {
  store::Database& db = store::StoreAccess::Db(store);
  std::string out;
  Result<store::Statement> tables = db.Prepare(
      "SELECT name FROM sqlite_master WHERE type = 'table' AND name <> 'executions' ORDER BY name");
  std::vector<std::string> names;
  while (*tables->Step()) names.push_back(tables->Text(0));
  for (const std::string& t : names) {
    Result<store::Statement> rows = db.Prepare("SELECT * FROM \"" + t + "\" ORDER BY 1, 2, 3");
    if (!rows.ok()) continue;
    while (*rows->Step()) {
      out += t + ":";
      for (int c = 0; c < rows->ColumnCount(); ++c) out += "|" + rows->Blob(c);
      out += "\n";
    }
  }
  return out;
}

std::string RunBatch(const std::string& name, unsigned worlds_at_once, unsigned threads) {
  std::vector<int64_t> runs;
  auto s = Founded(test::ScratchPath("world_batch", name), runs);
  LocalWorldRunner runner(worlds_at_once, threads);
  Status done = ContinueWorlds(*s, Goals(*s, runs), nullptr, runner);
  EXPECT_TRUE(done.ok()) << done.message();
  return Dump(*s);
}

TEST(WorldBatch, EachWorldNumbersFromItsOwnBlock) {
  std::vector<int64_t> runs;
  auto s = Founded(test::ScratchPath("world_batch", "blocks.db"), runs);
  ASSERT_EQ(runs, (std::vector<int64_t>{1, 2, 3}));
  for (size_t i = 0; i < runs.size(); ++i) {
    Result<store::WorldRecord> w = store::FindWorld(*s, runs[i]);
    ASSERT_TRUE(w.ok());
    EXPECT_EQ(w->seed, kSeeds[i]);
    Result<WorldState> state = store::StoredWorldState(*s, runs[i], 0);
    ASSERT_TRUE(state.ok());
    ASSERT_EQ(state->organisms.size(), 4u);
    const uint64_t first = 1 + i * kWorldIdBlock;  // the store was empty: its next id is 1
    EXPECT_EQ(state->organisms.front().id, first);
    EXPECT_EQ(state->next_organism, first + 4);
    // Where its births must stop: the next world's first founder, or nowhere for the last.
    Result<std::optional<uint64_t>> limit =
        store::FirstIdTakenFrom(*s, runs[i], state->next_organism);
    ASSERT_TRUE(limit.ok());
    if (i + 1 < runs.size()) {
      ASSERT_TRUE(limit->has_value());
      EXPECT_EQ(**limit, first + kWorldIdBlock);
    } else {
      EXPECT_FALSE(limit->has_value());
    }
  }
}

TEST(WorldBatch, SameStoreWhateverRunsTheWorldsAtOnce) {
  const std::string one = RunBatch("one.db", 1, 1);
  EXPECT_NE(one.find("world_births:"), std::string::npos);
  EXPECT_EQ(RunBatch("three.db", 3, 1), one);
  EXPECT_EQ(RunBatch("two-by-two.db", 2, 2), one);
}

TEST(WorldBatch, WorldWhoseNextIdWasTakenIsRefused) {
  std::vector<int64_t> runs;
  auto s = Founded(test::ScratchPath("world_batch", "taken.db"), runs);
  // A world founded after the batch numbers from the store's next id: the last world's next.
  const WorldSeed forager{std::make_shared<const Genome>(test::DemoForager())};
  Result<int64_t> later =
      FoundStoredWorld(*s, BatchSetup(), std::string(default_description_text()), forager, forager);
  ASSERT_TRUE(later.ok()) << later.status().message();
  std::vector<WorldGoal> goals = Goals(*s, runs);
  Status refused = ContinueWorld(*s, goals.back().world, 3, nullptr);
  EXPECT_EQ(refused.code(), Status::Code::kInvalidInput);
  EXPECT_NE(refused.message().find("its next organism id " +
                                   std::to_string(1 + 2 * kWorldIdBlock + 4) + " was taken"),
            std::string::npos)
      << refused.message();
  // The batch's other worlds have their blocks still free.
  EXPECT_TRUE(ContinueWorld(*s, goals.front().world, 3, nullptr).ok());
}

}  // namespace
}  // namespace forage::run
