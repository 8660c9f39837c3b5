#include "engine/evolve/experiment_config.h"

#include <gtest/gtest.h>

namespace forage {
namespace {

// docs/protocol.md section 6 keeps 20 % whatever the size: shares give the same proportion at any
// population, apportioned by largest remainder; counts stay counts.
TEST(ExperimentConfig, SurvivorSharesKeepTheirProportionAtAnySize) {
  ExperimentConfig c;  // elite 0.04, roulette 0.16
  auto slots = [&](uint32_t population) {
    c.population = population;
    const std::vector<SelectionStep> s = c.SurvivorSlots();
    return std::vector<uint32_t>{s[0].slots, s[1].slots, s[2].slots};
  };
  EXPECT_EQ(slots(200), (std::vector<uint32_t>{8, 32, 0}));
  EXPECT_EQ(slots(100), (std::vector<uint32_t>{4, 16, 0}));
  // 40: 1.6 elite and 6.4 roulette, 8 in all: floors 1 + 6, the larger remainder (elite) +1.
  EXPECT_EQ(slots(40), (std::vector<uint32_t>{2, 6, 0}));
  // 7: 0.28 and 1.12, 1.4 in all rounds to 1: floors 0 + 1 fill it.
  EXPECT_EQ(slots(7), (std::vector<uint32_t>{0, 1, 0}));
  Result<ExperimentConfig> counts = ParseExperimentConfig(
      "[population]\nsize = 100\n[selection]\nelite = 8\nroulette = 0.1\n", "mixed.toml");
  ASSERT_TRUE(counts.ok()) << counts.status().message();
  EXPECT_EQ(counts->SurvivorSlots()[0].slots, 8u);   // a count stays a count
  EXPECT_EQ(counts->SurvivorSlots()[1].slots, 10u);  // 10 % of 100
  // The canonical text keeps each kind, so it parses back to the same slots.
  Result<ExperimentConfig> again = ParseExperimentConfig(CanonicalConfigText(*counts), "again");
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(CanonicalConfigText(*again), CanonicalConfigText(*counts));
  again->population = 50;
  EXPECT_EQ(again->SurvivorSlots()[0].slots, 8u);
  EXPECT_EQ(again->SurvivorSlots()[1].slots, 5u);
}

TEST(ExperimentConfig, DefaultsAreThePapers) {
  const ExperimentConfig c;  // docs/protocol.md section 6
  EXPECT_EQ(c.population, 200u);
  EXPECT_EQ(c.survivors(), 40u);  // 20 %
  EXPECT_EQ(c.selection[0].method, SelectionMethod::kElite);
  EXPECT_EQ(c.SurvivorSlots()[0].slots, 8u);
  EXPECT_EQ(c.selection[1].method, SelectionMethod::kRoulette);
  EXPECT_EQ(c.SurvivorSlots()[1].slots, 32u);
  EXPECT_EQ(c.tournament_size, 5u);
  EXPECT_EQ(c.clone_probability, 0.3);
  EXPECT_EQ(c.physics.dt, 0.02);
  EXPECT_EQ(c.evaluation.absorption_radius, 2.0);
}

TEST(ExperimentConfig, BuiltInDefaultParses) {
  Result<ExperimentConfig> c = ParseExperimentConfig(default_config_text(), "<built-in>");
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->population, 80u);
  EXPECT_EQ(c->survivors(), 16u);
}

TEST(ExperimentConfig, CanonicalTextRoundTrips) {
  Result<ExperimentConfig> c = ParseExperimentConfig(
      "[selection]\norder = [\"tournament\", \"elite\", \"roulette\"]\nelite = 2\ntournament = "
      "3\nroulette = 1\n"
      "[evaluation]\nnoise = 0.05\nplacement = \"random\"\nfitness = \"b\"\n[physics]\ndt = 0.01\n",
      "x.toml");
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->selection[0].method, SelectionMethod::kTournament);
  EXPECT_EQ(c->selection[0].slots, 3u);
  const std::string canonical = CanonicalConfigText(*c);
  Result<ExperimentConfig> again = ParseExperimentConfig(canonical, "canonical");
  ASSERT_TRUE(again.ok()) << again.status().message() << "\n" << canonical;
  EXPECT_EQ(CanonicalConfigText(*again), canonical);
  EXPECT_EQ(again->physics.dt, 0.01);
  EXPECT_EQ(again->evaluation.placement, "random");
}

TEST(ExperimentConfig, SeedOrganismByIdRandomOrKeyOfAStage) {
  Result<ExperimentConfig> key =
      ParseExperimentConfig("[population]\nseed_organism = \"key of 3069\"\n", "k.toml");
  ASSERT_TRUE(key.ok()) << key.status().message();
  EXPECT_EQ(key->seed_key_of, "3069");
  Result<ExperimentConfig> again = ParseExperimentConfig(CanonicalConfigText(*key), "canonical");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->seed_key_of, "3069");
  Result<ExperimentConfig> id =
      ParseExperimentConfig("[population]\nseed_organism = 7513\n", "k.toml");
  ASSERT_TRUE(id.ok());
  EXPECT_EQ(id->seed_organism, 7513u);
  Result<ExperimentConfig> random =
      ParseExperimentConfig("[population]\nseed_organism = \"random\"\n", "k.toml");
  ASSERT_TRUE(random.ok());
  EXPECT_EQ(random->seed_organism, 0u);
  Result<ExperimentConfig> bad =
      ParseExperimentConfig("[population]\nseed_organism = \"best\"\n", "k.toml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("expected an organism id, \"random\" or \"key of STAGE\""),
            std::string::npos);
}

struct Bad {
  const char* name;
  const char* text;
  const char* expected;
};

class ExperimentConfigErrors : public ::testing::TestWithParam<Bad> {};

void PrintTo(const Bad& b, std::ostream* os) {
  *os << b.name;
}

TEST_P(ExperimentConfigErrors, NameTheKey) {
  Result<ExperimentConfig> c = ParseExperimentConfig(GetParam().text, "stage.toml");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find(GetParam().expected), std::string::npos)
      << c.status().message();
  EXPECT_EQ(c.status().message().rfind("stage.toml", 0), 0u) << c.status().message();
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, ExperimentConfigErrors,
    ::testing::Values(
        Bad{"UnknownKey", "[population]\nsise = 10\n",
            "stage.toml:2: key 'population.sise': unknown key (expected one of: size, "
            "seed_organism)"},
        Bad{"UnknownSection", "[populations]\nsize = 10\n", "unknown section"},
        Bad{"WrongType", "[population]\nsize = \"ten\"\n",
            "key 'population.size': expected an integer, found a string"},
        Bad{"PopulationZero", "[population]\nsize = 0\n",
            "key 'population.size': 0 is outside [1, 1000000]"},
        Bad{"SurvivorsAbovePopulation",
            "[population]\nsize = 10\n[selection]\nelite = 8\nroulette = 32\n",
            "survivors 40 (elite + roulette + tournament) exceed the population 10"},
        Bad{"SharesAboveOne", "[selection]\nelite = 0.6\nroulette = 0.6\n",
            "selection shares add up to 1.2, more than the whole population"},
        Bad{"ShareAboveOne", "[selection]\nelite = 1.5\n",
            "key 'selection.elite': 1.5 is outside [0, 1] (a share of the population"},
        Bad{"RateAboveOne", "[reproduction]\nclone_probability = 1.5\n",
            "key 'reproduction.clone_probability': 1.5 is outside [0, 1]"},
        Bad{"DtZero", "[physics]\ndt = 0.0\n", "key 'physics.dt': 0 is outside (0, 1]"},
        Bad{"DirectionsThree", "[evaluation]\ndirections = 3\n",
            "directions 3 is not one of 1, 2, 4, 8"},
        Bad{"NegativeNoise", "[evaluation]\nnoise = -0.1\n",
            "key 'evaluation.noise': -0.1 is outside [0, 10]"},
        Bad{"TimerZero", "[evaluation]\ntimer = 0\n",
            "key 'evaluation.timer': 0 is outside (0, 3600]"},
        Bad{"SeedBeyond64Bits", "[experiment]\nseed = 18446744073709551616\n", "stage.toml:2"},
        Bad{"NegativeSeed", "[experiment]\nseed = -1\n", "key 'experiment.seed': -1 is outside"},
        Bad{"UnknownMethod", "[selection]\norder = [\"elite\", \"roulette\", \"lottery\"]\n",
            "unknown method 'lottery'"},
        Bad{"DuplicateKey", "[population]\nsize = 10\nsize = 20\n", "stage.toml:3"},
        Bad{"NotToml", "this is not toml", "stage.toml:1"},
        Bad{"UnknownFitness", "[evaluation]\nfitness = \"d\"\n",
            "unknown fitness function 'd' (expected a, b or c, or a plugin's"},
        Bad{"UnknownSensorSet", "[evaluation]\nsensors = \"eyes\"\n",
            "stage.toml:2: key 'evaluation.sensors': unknown sensor set 'eyes' (expected paper)"}),
    [](const ::testing::TestParamInfo<Bad>& param) { return param.param.name; });

}  // namespace
}  // namespace forage

namespace forage {
namespace {

// The key table is the parser's: a config that sets every listed key to its listed default
// parses, and to the default config.
TEST(ConfigKeys, EveryListedKeyParsesAtItsListedDefault) {
  std::string text, section;
  for (const ConfigKeyInfo& k : ConfigKeys()) {
    const std::string s = k.name.substr(0, k.name.find('.'));
    if (s != section) {
      text += "[" + s + "]\n";
      section = s;
    }
    text += k.name.substr(k.name.find('.') + 1) + " = " + k.default_value + "\n";
    EXPECT_FALSE(k.type.empty()) << k.name;
    EXPECT_FALSE(k.range.empty()) << k.name;
    EXPECT_FALSE(k.doc.empty()) << k.name;
  }
  Result<ExperimentConfig> c = ParseExperimentConfig(text, "all-keys.toml");
  ASSERT_TRUE(c.ok()) << c.status().message() << "\n" << text;
  EXPECT_EQ(CanonicalConfigText(*c), CanonicalConfigText(ExperimentConfig{}));
}

}  // namespace
}  // namespace forage

namespace forage {
namespace {

// evaluation.sensors came after stores existed: at its default it is not part of the canonical
// text, so every earlier experiment's text and hash stay as they were.
TEST(ExperimentConfig, TheSensorSetIsWrittenOnlyWhenNotTheDefault) {
  Result<ExperimentConfig> plain = ParseExperimentConfig("[evaluation]\nfoods = 2\n", "a.toml");
  Result<ExperimentConfig> explicit_default =
      ParseExperimentConfig("[evaluation]\nfoods = 2\nsensors = \"paper\"\n", "b.toml");
  ASSERT_TRUE(plain.ok() && explicit_default.ok());
  EXPECT_EQ(CanonicalConfigText(*plain), CanonicalConfigText(*explicit_default));
  EXPECT_EQ(CanonicalConfigText(*plain).find("sensors"), std::string::npos);
  EXPECT_EQ(plain->evaluation.sensors, "paper");
}

}  // namespace
}  // namespace forage
