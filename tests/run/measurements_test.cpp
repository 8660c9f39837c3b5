// The measurements of an organism through the run layer: a stored organism's map is computed
// and stored, then found with the same bits and nothing simulated; a control (ablated) and a
// genome file's map are computed and not stored; the bits do not depend on the thread count.
#include "run/measurements.h"

#include <gtest/gtest.h>

#include <cstring>

#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "engine/sim/evaluator.h"
#include "run/evolution_driver.h"
#include "store/foraging_store.h"
#include "store/scratch_folder.h"

namespace forage::run {
namespace {

ExperimentConfig Tiny() {
  Result<ExperimentConfig> c = ParseExperimentConfig(
      "[experiment]\nseed = 11\ngenerations = 1\n[population]\nsize = 6\n"
      "[selection]\nelite = 1\nroulette = 2\ntournament = 1\n"
      "[evaluation]\ndirections = 1\ntimer = 1.0\nsettle_time = 0.5\n",
      "tiny.toml");
  EXPECT_TRUE(c.ok()) << c.status().message();
  return *c;
}

MapSettings SmallMap() {
  MapSettings s;
  s.resolution = 3;
  s.timer = 1.0;
  s.settle_time = 0.5;
  return s;
}

bool SameBits(const ForagingMap& a, const ForagingMap& b) {
  if (a.cells.size() != b.cells.size()) return false;
  for (size_t i = 0; i < a.cells.size(); ++i) {
    if (std::memcmp(&a.cells[i].speed, &b.cells[i].speed, sizeof(double)) != 0 ||
        a.cells[i].trajectory_hash != b.cells[i].trajectory_hash)
      return false;
  }
  return true;
}

class Measurements : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = test::ScratchPath("measurements_test", "s.db");
    Result<std::unique_ptr<store::LineageStore>> s =
        store::LineageStore::Open(path, store::LineageStore::Mode::kCreate);
    ASSERT_TRUE(s.ok()) << s.status().message();
    store_ = std::move(s).value();
    ASSERT_TRUE(
        Evolve(*store_, Tiny(), std::string(default_description_text()), LocalEvaluator(2), nullptr)
            .ok());
    Result<store::OrganismContext> o = store_->Organism(OrganismId(1));
    ASSERT_TRUE(o.ok()) << o.status().message();
    subject_.genome = o->genome;
    subject_.physics = o->physics;
    subject_.description = o->description;
    subject_.label = "organism 1";
    subject_.organism = std::move(o).value();
    subject_.store = store_.get();
  }

  std::unique_ptr<store::LineageStore> store_;
  Subject subject_;
};

TEST_F(Measurements, AStoredOrganismsMapIsStoredThenFoundWithTheSameBits) {
  MeasurementReport first;
  Result<ForagingMap> computed =
      MeasureMap(subject_, SmallMap(), true, LocalEvaluator(2), {}, first);
  ASSERT_TRUE(computed.ok()) << computed.status().message();
  EXPECT_FALSE(first.found);
  EXPECT_TRUE(first.stored);
  EXPECT_EQ(first.resumed, 0u);

  size_t simulated = 0;
  MeasurementHooks counting{[&](size_t, size_t) { ++simulated; }, nullptr};
  MeasurementReport second;
  Result<ForagingMap> found =
      MeasureMap(subject_, SmallMap(), true, LocalEvaluator(1), counting, second);
  ASSERT_TRUE(found.ok());
  EXPECT_TRUE(second.found);
  EXPECT_FALSE(second.stored);
  EXPECT_EQ(simulated, 0u);
  EXPECT_TRUE(SameBits(*computed, *found));
}

TEST_F(Measurements, AControlAndAGenomeFilesMapAreNotStored) {
  MapSettings ablated = SmallMap();
  ablated.ablation = FoodAblation::kDecoy;
  MeasurementReport control;
  ASSERT_TRUE(MeasureMap(subject_, ablated, false, LocalEvaluator(2), {}, control).ok());
  EXPECT_FALSE(control.stored);
  EXPECT_FALSE(control.found);

  Subject file = subject_;
  file.store = nullptr;
  file.organism.reset();
  MeasurementReport loose;
  Result<ForagingMap> one = MeasureMap(file, SmallMap(), true, LocalEvaluator(1), {}, loose);
  ASSERT_TRUE(one.ok());
  EXPECT_FALSE(loose.stored);
  EXPECT_NE(loose.not_kept_because.find("genome file"), std::string::npos);
  // Nothing was stored by either: the store's map is still to be computed.
  Result<std::optional<ForagingMap>> none = store::FindMap(*store_, *subject_.organism, SmallMap());
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  // The same map on one thread and on two: the same bits.
  MeasurementReport two;
  Result<ForagingMap> other = MeasureMap(file, SmallMap(), true, LocalEvaluator(2), {}, two);
  ASSERT_TRUE(other.ok());
  EXPECT_TRUE(SameBits(*one, *other));
}

}  // namespace
}  // namespace forage::run
