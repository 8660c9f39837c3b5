// An epoch sent to another process and brought back: the job and the outcome decode to what
// was encoded, bit for bit (re-encoding gives the same bytes), an epoch run from a decoded job
// is the epoch run from the original, and bytes cut short or altered are refused.
#include "engine/world/world_epoch_codec.h"

#include <gtest/gtest.h>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"

namespace forage {
namespace {

// A world that feeds, gives birth (with mutations) and dies within its first epoch.
WorldSetup BusyWorld() {
  WorldSetup s;
  s.description = DefaultDescription();
  s.growth = GrowthOptions::FromDescription(s.description);
  WorldConfig& c = s.config;
  c.seed = 11;
  c.seconds = 8;
  c.epoch = 4;
  c.census = 1;
  c.size = 8;
  c.founders = 6;
  c.cap = 20;
  c.food_rate = 6;
  c.food_max = 16;
  c.food_energy = 80;
  c.initial_energy = 30;
  c.basal_cost = 3;
  c.reproduce_at = 60;
  c.max_age = 3;
  c.motor_cost = 0.0001;
  c.seed_organism = "";
  c.genome = "forager.genome";
  return s;
}

WorldEpochJob FirstJob(const WorldSetup& setup) {
  const WorldSeed forager{std::make_shared<const Genome>(test::DemoForager())};
  WorldEvents founders;
  Result<WorldState> start = FoundWorld(setup, forager, forager, 1, founders);
  EXPECT_TRUE(start.ok()) << start.status().message();
  return WorldEpochJob{CanonicalWorldText(setup.config), std::string(default_description_text()),
                       *start};
}

TEST(WorldEpochCodec, JobAndOutcomeRoundTripBitForBit) {
  const WorldEpochJob job = FirstJob(BusyWorld());
  const std::string job_bytes = EncodeWorldEpochJob(job);
  Result<WorldEpochJob> decoded = DecodeWorldEpochJob(job_bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  EXPECT_EQ(decoded->config_text, job.config_text);
  EXPECT_EQ(decoded->description_text, job.description_text);
  EXPECT_TRUE(decoded->start == job.start);
  ASSERT_EQ(decoded->start.organisms.size(), job.start.organisms.size());
  for (size_t i = 0; i < job.start.organisms.size(); ++i) {
    EXPECT_EQ(ContentHash(*decoded->start.organisms[i].genome),
              ContentHash(*job.start.organisms[i].genome));
  }
  EXPECT_EQ(EncodeWorldEpochJob(*decoded), job_bytes);

  Result<WorldEpochOutcome> here = RunWorldEpochJob(job);
  ASSERT_TRUE(here.ok()) << here.status().message();
  const WorldEvents& e = here->events;
  // The epoch must hold every kind of event, or the round trip would test little.
  ASSERT_GT(e.births.size(), 0u);
  ASSERT_GT(e.deaths.size(), 0u);
  ASSERT_GT(e.absorptions.size(), 0u);
  ASSERT_GT(e.appearances.size(), 0u);
  ASSERT_GT(e.censuses.size(), 0u);
  size_t mutations = 0;
  for (const WorldBirth& b : e.births) mutations += b.mutations.size();
  ASSERT_GT(mutations, 0u);

  const std::string outcome_bytes = EncodeWorldEpochOutcome(*here);
  Result<WorldEpochOutcome> back = DecodeWorldEpochOutcome(outcome_bytes);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(back->reached == here->reached);
  ASSERT_EQ(back->events.births.size(), e.births.size());
  for (size_t i = 0; i < e.births.size(); ++i) {
    const WorldBirth &a = e.births[i], &b = back->events.births[i];
    EXPECT_EQ(a.organism, b.organism);
    EXPECT_EQ(a.parent, b.parent);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.place, b.place);
    EXPECT_EQ(a.key.purpose, b.key.purpose);
    EXPECT_EQ(a.key.id0, b.key.id0);
    EXPECT_EQ(a.mutations, b.mutations);
    EXPECT_EQ(ContentHash(*a.genome), ContentHash(*b.genome));
  }
  EXPECT_EQ(EncodeWorldEpochOutcome(*back), outcome_bytes);

  // Run from the decoded job (fresh genome objects, as on another rank): the same epoch.
  Result<WorldEpochOutcome> there = RunWorldEpochJob(*decoded, 2);
  ASSERT_TRUE(there.ok()) << there.status().message();
  EXPECT_EQ(EncodeWorldEpochOutcome(*there), outcome_bytes);
}

TEST(WorldEpochCodec, RefusesBytesCutShortOrAltered) {
  const WorldEpochJob job = FirstJob(BusyWorld());
  const std::string job_bytes = EncodeWorldEpochJob(job);
  Result<WorldEpochOutcome> outcome = RunWorldEpochJob(job);
  ASSERT_TRUE(outcome.ok());
  const std::string outcome_bytes = EncodeWorldEpochOutcome(*outcome);
  for (size_t cut : {size_t{0}, size_t{3}, size_t{17}, job_bytes.size() / 2, job_bytes.size() - 1})
    EXPECT_FALSE(DecodeWorldEpochJob(job_bytes.substr(0, cut)).ok()) << "job cut at " << cut;
  for (size_t cut :
       {size_t{0}, size_t{5}, size_t{40}, outcome_bytes.size() / 3, outcome_bytes.size() - 1})
    EXPECT_FALSE(DecodeWorldEpochOutcome(outcome_bytes.substr(0, cut)).ok())
        << "outcome cut at " << cut;
  EXPECT_FALSE(DecodeWorldEpochJob(job_bytes + "x").ok());
  EXPECT_FALSE(DecodeWorldEpochOutcome(outcome_bytes + "x").ok());
  EXPECT_FALSE(DecodeWorldEpochJob(outcome_bytes).ok());  // the other kind: its magic differs
  EXPECT_FALSE(DecodeWorldEpochOutcome(job_bytes).ok());
  std::string huge_count = outcome_bytes;
  huge_count.replace(4, 4, std::string("\xff\xff\xff\x7f", 4));  // births: 2^31 - 1
  EXPECT_FALSE(DecodeWorldEpochOutcome(huge_count).ok());
}

}  // namespace
}  // namespace forage
