#include "engine/plugin/registry.h"

#include <gtest/gtest.h>

#include "engine/brain/controller.h"
#include "engine/fitness/fitness_function.h"
#include "engine/sim/evaluator.h"
#include "engine/sim/food_placement.h"
#include "engine/sim/sensor_set.h"

namespace forage {
namespace {

struct Thing {
  int id = 0;
};

Registry<Thing>::Entry Make(const std::string& name, const std::string& origin, int id) {
  const bool builtin = origin == kBuiltinOrigin;
  return {name, "test", origin, builtin, std::make_shared<Thing>(Thing{id}), "", "", ""};
}

TEST(Registry, BuiltinsFirstThenPluginsInLoadOrder) {
  Registry<Thing> r;
  ASSERT_TRUE(r.Register(Make("walk", "plugin p1 1 (p1.so)", 1)).ok());
  ASSERT_TRUE(r.Register(Make("walk", std::string(kBuiltinOrigin), 2)).ok());
  ASSERT_TRUE(r.Register(Make("walk", "plugin p2 1 (p2.so)", 3)).ok());
  ASSERT_TRUE(r.Register(Make("swim", "plugin p2 1 (p2.so)", 4)).ok());
  ASSERT_TRUE(r.Register(Make("swim", "plugin p3 1 (p3.so)", 5)).ok());
  EXPECT_EQ(r.Find("walk")->component->id, 2);  // the built-in, though registered later
  EXPECT_EQ(r.Find("swim")->component->id, 4);  // the first plugin loaded
  EXPECT_EQ(r.Find("fly"), nullptr);
  r.PreferPlugins(true);  // what `[plugins] first = true` asks
  EXPECT_EQ(r.Find("walk")->component->id, 1);
  EXPECT_EQ(r.Find("swim")->component->id, 4);
  EXPECT_EQ(r.Names(), "walk or swim");
}

TEST(Registry, RefusesTwiceFromOneOriginAndBadNames) {
  Registry<Thing> r;
  ASSERT_TRUE(r.Register(Make("walk", "plugin p1 1 (p1.so)", 1)).ok());
  const Status twice = r.Register(Make("walk", "plugin p1 1 (p1.so)", 2));
  EXPECT_FALSE(twice.ok());
  EXPECT_NE(twice.message().find("'walk' is registered twice by plugin p1"), std::string::npos);
  for (const char* bad : {"", "Walk", "1walk", "walk!", "a b", "x\ny"}) {
    EXPECT_FALSE(r.Register(Make(bad, "plugin p1 1 (p1.so)", 3)).ok()) << bad;
  }
  EXPECT_FALSE(r.Register(Make(std::string(41, 'a'), "plugin p1 1 (p1.so)", 3)).ok());
}

TEST(Registry, TheBuiltinFitnessFunctionsAreRegisteredLikeAnyOther) {
  for (const char* name : {"a", "b", "c"}) {
    const Registry<FitnessFunction>::Entry* e = FitnessFunctions().Find(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_EQ(e->origin, kBuiltinOrigin);
    EXPECT_TRUE(e->builtin);
    EXPECT_FALSE(e->description.empty());
    EXPECT_EQ(FindFitnessFunction(name), e->component.get());
  }
  EXPECT_EQ(FindFitnessFunction("displacement"), nullptr);  // a plugin's, not loaded here
}

}  // namespace
}  // namespace forage

namespace forage {
namespace {

TEST(Registry, TheBuiltinFoodPlacementsAreRegisteredLikeAnyOther) {
  for (const char* name : {"directional", "random", "fixed"}) {
    const Registry<FoodPlacement>::Entry* e = FoodPlacements().Find(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_EQ(e->origin, kBuiltinOrigin);
    EXPECT_EQ(FindFoodPlacement(name), e->component.get());
  }
  EXPECT_EQ(FindFoodPlacement("ring"), nullptr);
  EvaluationSpec spec;
  spec.placement = "ring";
  const Status s = Validate(spec);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("unknown food placement 'ring' (expected directional, random or "
                             "fixed, or a plugin's"),
            std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace forage

namespace forage {
namespace {

// Every controller a genome may name has a registered built-in, and the other kinds of
// component resolve through Registry in the same way.
TEST(Registry, ControllersSensorSetsAndEvaluatorsAreRegisteredLikeAnyOther) {
  for (const std::string& name : ControllerNames()) {
    if (NeuronFamily(name) != name) continue;  // a plugin's, added by another test
    const Registry<ControllerFactory>::Entry* e = Controllers().Find(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_EQ(e->origin, kBuiltinOrigin);
  }
  EXPECT_EQ(Controllers().Names(), "sims or ctrnn");
  ASSERT_NE(FindSensorSet("paper"), nullptr);
  EXPECT_EQ(SensorSets().Find("paper")->origin, kBuiltinOrigin);
  EvaluationSpec spec;
  spec.sensors = "eyes";
  EXPECT_NE(Validate(spec).message().find("unknown sensor set 'eyes' (expected paper)"),
            std::string::npos)
      << Validate(spec).message();

  Result<std::unique_ptr<Evaluator>> local = MakeEvaluator("local", EvaluatorOptions{3});
  ASSERT_TRUE(local.ok());
  EXPECT_EQ((*local)->Describe(), "3 threads");
  Result<std::unique_ptr<Evaluator>> missing = MakeEvaluator("mpi", EvaluatorOptions{});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("unknown evaluator 'mpi' (expected local)"),
            std::string::npos);
}

}  // namespace
}  // namespace forage
