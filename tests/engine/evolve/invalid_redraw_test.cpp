// docs/protocol.md section 2: invalid births are discarded and drawn again, keyed, so that every
// population slot holds a valid organism and the draws are the same on any machine.
#include <gtest/gtest.h>

#include "engine/evolve/evolution.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"

namespace forage {
namespace {

ExperimentConfig Small() {
  ExperimentConfig c;
  c.population = 30;
  c.evaluation.directions = 1;
  return c;
}

const GrowthOptions& Growth() {
  static const GrowthOptions growth = GrowthOptions::FromDescription(DefaultDescription());
  return growth;
}

TEST(InvalidRedraw, EverySlotOfARandomPopulationIsValid) {
  std::vector<RejectedDraw> rejected;
  Result<std::vector<Birth>> births =
      InitialPopulation(Small(), DefaultDescription(), {7, 0}, 1, nullptr, 0, &rejected);
  ASSERT_TRUE(births.ok()) << births.status().message();
  ASSERT_EQ(births->size(), 30u);
  for (const Birth& b : *births) {
    Result<std::string> why =
        InvalidReason(*b.genome, Small().evaluation, Small().physics, Growth());
    ASSERT_TRUE(why.ok());
    EXPECT_EQ(*why, "") << "slot " << b.slot;
  }
  // Random genomes of the built-in description are invalid more often than not.
  EXPECT_GT(rejected.size(), 30u);
  for (const RejectedDraw& r : rejected) {
    EXPECT_EQ(r.generation, 0u);
    EXPECT_FALSE(r.reason.empty());
    EXPECT_EQ(r.op, Operator::kRandom);
  }
}

TEST(InvalidRedraw, TheDrawsAreKeyed) {
  std::vector<RejectedDraw> a_rejected, b_rejected;
  const auto a =
      InitialPopulation(Small(), DefaultDescription(), {7, 0}, 1, nullptr, 0, &a_rejected);
  const auto b =
      InitialPopulation(Small(), DefaultDescription(), {7, 0}, 1, nullptr, 0, &b_rejected);
  ASSERT_TRUE(a.ok() && b.ok());
  for (size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ(ContentHash(*(*a)[i].genome), ContentHash(*(*b)[i].genome)) << i;
    EXPECT_EQ((*a)[i].key.id2, (*b)[i].key.id2) << i;
  }
  ASSERT_EQ(a_rejected.size(), b_rejected.size());
  for (size_t i = 0; i < a_rejected.size(); ++i) {
    EXPECT_EQ(a_rejected[i].slot, b_rejected[i].slot);
    EXPECT_EQ(a_rejected[i].attempt, b_rejected[i].attempt);
    EXPECT_EQ(a_rejected[i].reason, b_rejected[i].reason);
  }
  // The slot's first draw keeps the key it had before redraws existed; a redraw's key names its
  // attempt above the slot's 32 bits.
  for (const Birth& birth : *a) {
    EXPECT_EQ(birth.key.id2 & 0xffffffffu, birth.slot);
    EXPECT_EQ(birth.key.id2, DrawId(birth.slot, static_cast<uint32_t>(birth.key.id2 >> 32)));
  }
}

TEST(InvalidRedraw, KeepingInvalidBirthsIsEngineFoursProtocol) {
  ExperimentConfig keep = Small();
  keep.invalid = InvalidPolicy::kKeep;
  std::vector<RejectedDraw> none;
  const auto kept = InitialPopulation(keep, DefaultDescription(), {7, 0}, 1, nullptr, 0, &none);
  std::vector<RejectedDraw> rejected;
  const auto drawn =
      InitialPopulation(Small(), DefaultDescription(), {7, 0}, 1, nullptr, 0, &rejected);
  ASSERT_TRUE(kept.ok() && drawn.ok());
  EXPECT_TRUE(none.empty());
  size_t invalid = 0;
  for (size_t i = 0; i < kept->size(); ++i) {
    const bool first_draw = ((*drawn)[i].key.id2 >> 32) == 0;
    if (first_draw) {
      EXPECT_EQ(ContentHash(*(*kept)[i].genome), ContentHash(*(*drawn)[i].genome)) << i;
    } else {
      ++invalid;
    }
  }
  EXPECT_GT(invalid, 0u);
}

TEST(InvalidRedraw, ADescriptionThatCannotProduceValidOrganismsIsAnError) {
  ExperimentConfig c = Small();
  c.max_redraws = 1;  // the first invalid slot fails
  Result<std::vector<Birth>> births =
      InitialPopulation(c, DefaultDescription(), {7, 0}, 1, nullptr, 0, nullptr);
  ASSERT_FALSE(births.ok());
  EXPECT_NE(births.status().message().find("generation 0, slot "), std::string::npos)
      << births.status().message();
  EXPECT_NE(births.status().message().find("1 draws, none valid"), std::string::npos);
  EXPECT_NE(births.status().message().find("reproduction.max_redraws"), std::string::npos);
}

TEST(InvalidRedraw, AnInvalidSeedOrganismIsAnError) {
  Genome one_block;
  one_block.nodes.resize(1);
  Result<std::vector<Birth>> births =
      InitialPopulation(Small(), DefaultDescription(), {7, 0}, 1, &one_block, 42, nullptr);
  ASSERT_FALSE(births.ok());
  EXPECT_NE(births.status().message().find("seed organism 42 is invalid"), std::string::npos)
      << births.status().message();
}

}  // namespace
}  // namespace forage
