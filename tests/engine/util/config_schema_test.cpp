// The one config schema that stage and world configs share: typed keys, their messages, the
// canonical text, and a part's keys lifted into a whole.
#include "engine/util/config_schema.h"

#include <gtest/gtest.h>

#include "engine/evolve/experiment_config.h"
#include "engine/sim/physics_keys.h"
#include "engine/world/world_config.h"

namespace forage {
namespace {

struct Inner {
  double rate = 0.5;
};

#define TEST_COLOURS(X) X(kRed, "red") X(kGreen, "green") X(kBlue, "blue")
FORAGE_NAMED_ENUM(Colour, uint8_t, TEST_COLOURS)

struct Toy {
  std::string label = "toy";
  uint32_t count = 3;
  bool on = false;
  Colour colour = Colour::kRed;
  double late = 0;  // set from `count` when read last
  Inner inner;
};

ConfigSchema<Toy> ToySchema() {
  using namespace config_keys;
  ConfigSchema<Toy> keys{
      Text<Toy>("a.label", &Toy::label, 8, 1),
      Integer<Toy>("a.count", 1, 10, &Toy::count),
      UnlessDefault(Boolean<Toy>("a.on", &Toy::on)),
      Enumerated<Toy>("b.colour", "colour", &Toy::colour),
      {"b.late",
       [](const toml::node& n, Toy& t, const std::string& where) -> Status {
         if (!n.value_exact<bool>()) return toml_text::TypeError(where, "true or false", n);
         t.late = t.count * 10.0;
         return Status::Ok();
       }},
  };
  keys.back().write = [](const Toy&) -> std::optional<std::string> { return std::nullopt; };
  for (auto& k :
       Lift(ConfigSchema<Inner>{Number<Inner>("c.rate", 0, 1, &Inner::rate, true)}, &Toy::inner))
    keys.push_back(std::move(k));
  return keys;
}

Status Read(const std::string& text, Toy& toy, const ConfigReading& reading = {}) {
  return ReadConfig(ToySchema(), text, "toy.toml", toy, reading);
}

TEST(ConfigSchema, ReadsEveryTypeIntoItsField) {
  Toy toy;
  ASSERT_TRUE(Read("[a]\nlabel = \"x\"\ncount = 7\non = true\n[b]\ncolour = \"blue\"\n"
                   "[c]\nrate = 0.25\n",
                   toy)
                  .ok());
  EXPECT_EQ(toy.label, "x");
  EXPECT_EQ(toy.count, 7u);
  EXPECT_TRUE(toy.on);
  EXPECT_EQ(toy.colour, Colour::kBlue);
  EXPECT_EQ(toy.inner.rate, 0.25);
}

TEST(ConfigSchema, MessagesNameFileLineKeyAndWhatWasExpected) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[a]\n\ncount = 11\n", "toy.toml:3: key 'a.count': 11 is outside [1, 10]"},
      {"[a]\ncount = 2.5\n", "toy.toml:2: key 'a.count': expected an integer, found a float"},
      {"[a]\nlabel = \"\"\n", "key 'a.label': must be 1 to 8 characters"},
      {"[a]\nlabel = \"a\\u0007\"\n", "control character"},
      {"[b]\ncolour = \"pink\"\n", "unknown colour 'pink' (expected red, green or blue)"},
      {"[c]\nrate = 0\n", "key 'c.rate': 0 is outside (0, 1]"},
      {"[c]\nrate = nan\n", "key 'c.rate': nan is outside (0, 1]"},
      {"[d]\nx = 1\n", "key 'd': unknown section (expected a, b or c)"},
      {"[a]\ncolour = 1\n", "key 'a.colour': unknown key (expected one of: label, count, on)"},
      {"a = 1\n", "key 'a': expected a [section] table, found an integer"},
      {std::string("[a]\ncount = 1\0", 14), "holds a NUL byte"},
  };
  for (const auto& [text, expected] : cases) {
    Toy toy;
    const Status s = Read(text, toy);
    EXPECT_FALSE(s.ok()) << text;
    EXPECT_NE(s.message().find(expected), std::string::npos) << text << "\n" << s.message();
  }
}

TEST(ConfigSchema, RefusesAConfigOverOneMebibyte) {
  Toy toy;
  const Status s = Read(std::string((1u << 20) + 1, '#'), toy);
  EXPECT_EQ(s.code(), Status::Code::kLimitExceeded);
}

TEST(ConfigSchema, KeysReadLastSeeTheOthersWhereverTheyStand) {
  Toy toy;
  ASSERT_TRUE(Read("[b]\nlate = true\n[a]\ncount = 4\n", toy, {.read_last = {"b.late"}}).ok());
  EXPECT_EQ(toy.late, 40);
}

TEST(ConfigSchema, ListsTheKeysTheTextSet) {
  Toy toy;
  std::set<std::string> set;
  ASSERT_TRUE(
      Read("[a]\ncount = 4\n[c]\nrate = 1\n", toy, {.read_last = {}, .keys_set = &set}).ok());
  EXPECT_EQ(set, (std::set<std::string>{"a.count", "c.rate"}));
}

TEST(ConfigSchema, CanonicalTextIsEveryWrittenKeyInOrderAndParsesBack) {
  Toy toy;
  toy.count = 9;
  toy.colour = Colour::kGreen;
  const std::string text = CanonicalText(ToySchema(), toy);
  // a.on is at its default and added later: not written; b.late writes nothing.
  EXPECT_EQ(text,
            "[a]\nlabel = \"toy\"\ncount = 9\n\n[b]\ncolour = \"green\"\n\n[c]\nrate = 0.5\n");
  toy.on = true;
  Toy again;
  ASSERT_TRUE(Read(CanonicalText(ToySchema(), toy), again).ok());
  EXPECT_EQ(CanonicalText(ToySchema(), again), CanonicalText(ToySchema(), toy));
  EXPECT_TRUE(again.on);
}

TEST(ConfigSchema, CopySetsOneFieldOnly) {
  Toy from, to;
  from.inner.rate = 0.75;
  from.count = 8;
  const ConfigSchema<Toy> schema = ToySchema();
  schema.back().copy(from, to);  // c.rate
  EXPECT_EQ(to.inner.rate, 0.75);
  EXPECT_EQ(to.count, 3u);
}

// A world's [physics] keys are a stage's, read and written by the same list.
TEST(ConfigSchema, WorldAndStagePhysicsAreOneList) {
  ExperimentConfig stage;
  stage.physics.friction = 0.7;
  stage.physics.solver_iterations = 33;
  WorldConfig world;
  world.physics = stage.physics;
  const std::string stage_text = CanonicalConfigText(stage);
  const std::string world_text = CanonicalWorldText(world);
  const std::string physics = stage_text.substr(stage_text.find("[physics]\n"));
  EXPECT_EQ(world_text.substr(world_text.find("[physics]\n")), physics);
  EXPECT_EQ(physics, CanonicalText(PhysicsKeys(), stage.physics));
  for (const ConfigKey<PhysicsConfig>& k : PhysicsKeys()) {
    EXPECT_EQ(k.name.rfind("physics.", 0), 0u) << k.name;
    EXPECT_FALSE(k.doc.empty()) << k.name;
    EXPECT_TRUE(k.copy) << k.name;
  }
}

TEST(ConfigSchema, AWorldPhysicsErrorReadsAsAStageOne) {
  const std::string text = "[world]\nname = \"w\"\n\n[physics]\nfriction = -1\n";
  Result<WorldConfig> world = ParseWorldConfig(text, "w.toml");
  Result<ExperimentConfig> stage = ParseExperimentConfig(text.substr(text.find("\n\n")), "w.toml");
  ASSERT_FALSE(world.ok());
  ASSERT_FALSE(stage.ok());
  EXPECT_EQ(world.status().message(), "w.toml:5: key 'physics.friction': -1 is outside [0, 1e+09]");
  // The same words; the stage text is the world text from its second line on.
  EXPECT_EQ(stage.status().message(), "w.toml:4: key 'physics.friction': -1 is outside [0, 1e+09]");
}

}  // namespace
}  // namespace forage
