// Worlds in the lineage store: every epoch's state reads back bit for bit with its genomes,
// births become organisms of the lineage, the seal chain holds and catches an altered event,
// and the same world written twice is the same store.
#include "store/world_store.h"

#include <gtest/gtest.h>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"
#include "run/world_driver.h"
#include "store/scratch_folder.h"
#include "store/seals.h"
#include "store/store_access.h"

namespace forage::store {
namespace {

WorldSetup Setup() {
  WorldSetup s;
  s.description = DefaultDescription();
  s.growth = GrowthOptions::FromDescription(s.description);
  WorldConfig& c = s.config;
  c.seed = 3;
  c.seconds = 6;
  c.epoch = 2;
  c.census = 1;
  c.size = 12;
  c.founders = 4;
  c.cap = 12;
  c.food_rate = 2;
  c.food_max = 10;
  c.food_energy = 60;
  c.reproduce_at = 120;
  c.motor_cost = 0.0001;
  c.seed_organism = "";
  c.genome = "forager.genome";
  return s;
}

// A store holding one world of Setup(), run to its end; its run id in `run`.
std::unique_ptr<LineageStore> WorldStore(const std::string& path, int64_t& run,
                                         const WorldSetup& setup = Setup()) {
  Result<std::unique_ptr<LineageStore>> s = LineageStore::Open(path, LineageStore::Mode::kCreate);
  EXPECT_TRUE(s.ok()) << s.status().message();
  const WorldSeed forager{std::make_shared<const Genome>(test::DemoForager())};
  Result<int64_t> id =
      run::FoundStoredWorld(**s, setup, std::string(default_description_text()), forager, forager);
  EXPECT_TRUE(id.ok()) << id.status().message();
  run = *id;
  Result<WorldRecord> world = FindWorld(**s, run);
  EXPECT_TRUE(world.ok());
  Status done = run::ContinueWorld(**s, *world, 3, nullptr);
  EXPECT_TRUE(done.ok()) << done.message();
  return std::move(s).value();
}

std::string Dump(Database& db) {
  std::string out;
  Result<Statement> tables = db.Prepare(
      "SELECT name FROM sqlite_master WHERE type = 'table' AND name <> 'executions' ORDER BY name");
  std::vector<std::string> names;
  while (*tables->Step()) names.push_back(tables->Text(0));
  for (const std::string& t : names) {
    Result<Statement> rows = db.Prepare("SELECT * FROM \"" + t + "\" ORDER BY 1, 2");
    if (!rows.ok()) continue;
    while (*rows->Step()) {
      out += t + ":";
      for (int c = 0; c < rows->ColumnCount(); ++c) out += "|" + rows->Blob(c);
      out += "\n";
    }
  }
  return out;
}

TEST(WorldStore, EpochStatesReadBackBitForBitWithTheirGenomes) {
  int64_t run = 0;
  auto store = WorldStore(test::ScratchPath("world_store", "a.db"), run);
  Result<WorldRecord> world = FindWorld(*store, run);
  ASSERT_TRUE(world.ok());
  EXPECT_EQ(world->last_epoch, 3);
  EXPECT_EQ(world->epoch_steps, 100u);
  EXPECT_EQ(world->ended_epoch, world->outcome == "completed" ? 3 : world->ended_epoch);
  // Epoch 2 re-run from the stored epoch 1 reaches the stored epoch 2 exactly.
  Result<run::WorldReplayReport> replay = run::ReplayWorldEpoch(*store, run, 1);
  ASSERT_TRUE(replay.ok()) << replay.status().message();
  EXPECT_TRUE(replay->identical) << replay->difference;
  Result<WorldState> state = StoredWorldState(*store, run, 2);
  ASSERT_TRUE(state.ok());
  EXPECT_EQ(state->step, 200u);
  for (const WorldOrganism& o : state->organisms) {
    ASSERT_NE(o.genome, nullptr);
    Result<Genome> stored = store->OrganismGenome(OrganismId(o.id));
    ASSERT_TRUE(stored.ok());
    EXPECT_EQ(ContentHash(*stored), ContentHash(*o.genome));
  }
}

TEST(WorldStore, BirthsAreOrganismsAndTheSealChainHolds) {
  int64_t run = 0;
  auto store = WorldStore(test::ScratchPath("world_store", "b.db"), run);
  Database& db = StoreAccess::Db(*store);
  const int64_t births = *db.QueryInt("SELECT count(*) FROM world_births");
  const int64_t organisms =
      *db.QueryInt("SELECT count(*) FROM organisms WHERE run_id = " + std::to_string(run));
  EXPECT_EQ(births, organisms);
  EXPECT_EQ(*db.QueryInt("SELECT count(*) FROM organisms WHERE operator = 'seeded'"), 4);
  EXPECT_EQ(*db.QueryInt("SELECT count(*) FROM organisms o JOIN world_births b ON b.organism_id "
                         "= o.id WHERE b.step > 0 AND (o.operator <> 'clone' OR o.parent1 IS "
                         "NULL)"),
            0);
  std::vector<std::string> problems;
  ASSERT_TRUE(CheckSealChain(db, run, 4, problems).ok());
  EXPECT_TRUE(problems.empty()) << problems.front();
  ASSERT_TRUE(db.Execute("DROP TRIGGER world_census_append_only_update").ok());
  ASSERT_TRUE(
      db.Execute("UPDATE world_census SET population = population + 1 WHERE step = 150").ok());
  ASSERT_TRUE(CheckSealChain(db, run, 4, problems).ok());
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("commit 2 (epoch 2)"), std::string::npos) << problems.front();
}

TEST(WorldStore, TheSameWorldTwiceIsTheSameStore) {
  int64_t run_a = 0, run_b = 0;
  auto a = WorldStore(test::ScratchPath("world_store", "c.db"), run_a);
  auto b = WorldStore(test::ScratchPath("world_store", "d.db"), run_b);
  const std::string dump = Dump(StoreAccess::Db(*a));
  EXPECT_NE(dump.find("world_epochs:"), std::string::npos);
  EXPECT_EQ(dump, Dump(StoreAccess::Db(*b)));
}

// The lines' counts worked out from the stored births and deaths agree, at every epoch, with
// the lines of the organisms the epoch's state holds: the event log is whole, and lines follow
// parents.
TEST(WorldStore, LineCountsFromBirthsAndDeathsMatchEveryEpochsLiving) {
  WorldSetup setup = store::Setup();  // not gtest's Test::Setup
  setup.config.founders = 3;
  setup.config.rival_founders = 3;
  setup.config.rival_control = WorldControl::kFoodBlind;
  setup.config.food_patches = 3;
  setup.config.patch_items = 3;
  setup.config.food_clearance = 2;
  setup.config.basal_cost = 8;  // some starve, some give birth, within 6 s
  int64_t run = 0;
  auto store = WorldStore(test::ScratchPath("world_store", "e.db"), run, setup);
  Result<WorldRecord> world = FindWorld(*store, run);
  ASSERT_TRUE(world.ok());
  Result<std::vector<LineageCensusRow>> lines = WorldLineageCensus(*store, *world);
  ASSERT_TRUE(lines.ok()) << lines.status().message();
  ASSERT_EQ(lines->size(), 6u);
  Database& db = StoreAccess::Db(*store);
  EXPECT_GT(*db.QueryInt("SELECT count(*) FROM world_births WHERE step > 0"), 0);
  EXPECT_GT(*db.QueryInt("SELECT count(*) FROM world_deaths"), 0);
  for (int64_t epoch = 1; epoch <= world->last_epoch; ++epoch) {
    Result<WorldState> state = StoredWorldState(*store, run, epoch);
    ASSERT_TRUE(state.ok()) << state.status().message();
    std::array<uint64_t, 2> alive{};
    for (const WorldOrganism& o : state->organisms) ++alive[o.lineage];
    bool found = false;
    for (const LineageCensusRow& r : *lines) {
      if (r.step != state->step) continue;
      found = true;
      EXPECT_EQ(r.alive, alive) << "epoch " << epoch;
    }
    EXPECT_TRUE(found) << "no census at epoch " << epoch;
  }
}

// Several organisms eating from one patch in the same step: the stored events must come back
// in the order they happened (by step, then organism id, then item), or replay calls the
// re-simulated epoch different.
TEST(WorldStore, EveryEpochOfAPatchyWorldReplaysIdentically) {
  WorldSetup setup = store::Setup();
  setup.config.founders = 8;
  setup.config.food_patches = 2;
  setup.config.patch_items = 8;
  setup.config.patch_radius = 3;
  setup.config.food_energy = 20;
  int64_t run = 0;
  auto store = WorldStore(test::ScratchPath("world_store", "f.db"), run, setup);
  Database& db = StoreAccess::Db(*store);
  EXPECT_GT(*db.QueryInt("SELECT count(*) FROM (SELECT step FROM world_absorptions GROUP BY step "
                         "HAVING count(DISTINCT organism_id) > 1)"),
            0);
  for (int64_t epoch = 0; epoch < 3; ++epoch) {
    Result<run::WorldReplayReport> r = run::ReplayWorldEpoch(*store, run, epoch);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_TRUE(r->identical) << "epoch " << epoch << ": " << r->difference;
  }
}

}  // namespace
}  // namespace forage::store
