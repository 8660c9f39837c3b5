// Every config shipped in experiments/ parses, and every staged experiment names configs that do.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/evolve/experiment_config.h"
#include "engine/world/world_config.h"

namespace forage {
namespace {

std::string Read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ShippedConfigs, EveryStageAndPlanParses) {
  int stages = 0, plans = 0, worlds = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::string(FORAGE_SOURCE_DIR) + "/experiments")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string text = Read(entry.path());
    if (entry.path().filename() == "stages.toml") {
      Result<StagePlan> plan = ParseStagePlan(text, entry.path().string());
      ASSERT_TRUE(plan.ok()) << plan.status().message();
      for (const StagePlan::Stage& s : plan->stages) {
        Result<ExperimentConfig> c =
            ParseExperimentConfig(Read(entry.path().parent_path() / s.config), s.config);
        ASSERT_TRUE(c.ok()) << c.status().message();
      }
      ++plans;
    } else if (entry.path().parent_path().filename() == "world") {
      Result<WorldConfig> c = ParseWorldConfig(text, entry.path().string());
      ASSERT_TRUE(c.ok()) << c.status().message();
      ++worlds;
    } else {
      Result<ExperimentConfig> c = ParseExperimentConfig(text, entry.path().string());
      ASSERT_TRUE(c.ok()) << c.status().message();
      ++stages;
    }
  }
  EXPECT_GE(plans, 2);
  EXPECT_GE(stages, 12);
  EXPECT_GE(worlds, 1);
}

TEST(ShippedConfigs, PaperStagesCarryThePapersParameters) {
  const std::string dir = std::string(FORAGE_SOURCE_DIR) + "/experiments/paper/";
  Result<ExperimentConfig> first = ParseExperimentConfig(Read(dir + "stage1-3069.toml"), "stage1");
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->population, 200u);
  EXPECT_EQ(first->repeats, 400u);
  EXPECT_EQ(first->evaluation.noise, 0.001);
  EXPECT_EQ(first->evaluation.directions, 4u);
  EXPECT_EQ(first->SurvivorSlots()[0].slots, 8u);  // 8 elites, then roulette
  EXPECT_EQ(first->SurvivorSlots()[1].slots, 32u);
  Result<ExperimentConfig> fourth = ParseExperimentConfig(Read(dir + "stage4-7046.toml"), "stage4");
  ASSERT_TRUE(fourth.ok());
  EXPECT_EQ(fourth->evaluation.fitness, "b");
  EXPECT_EQ(fourth->evaluation.placement, "random");
  EXPECT_EQ(fourth->SurvivorSlots()[2].slots, 32u);  // 8 elites, then tournaments of 5
  EXPECT_EQ(fourth->tournament_size, 5u);
  Result<ExperimentConfig> last = ParseExperimentConfig(Read(dir + "stage6-7513.toml"), "stage6");
  ASSERT_TRUE(last.ok());
  EXPECT_EQ(last->evaluation.fitness, "c");
  EXPECT_EQ(last->evaluation.directions, 6u);  // six evaluations of 3 food sources
}

}  // namespace
}  // namespace forage
