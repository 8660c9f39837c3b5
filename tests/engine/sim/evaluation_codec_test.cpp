#include "engine/sim/evaluation_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"
#include "engine/genome/variation.h"
#include "engine/rng/philox_stream.h"

namespace forage {
namespace {

EvaluationSpec Spec() {
  EvaluationSpec spec;
  spec.directions = 2;
  spec.timer = 2.0;
  spec.settle_time = 0.5;
  spec.food_seed = 77;
  return spec;
}

// A result decoded from its bytes is the same result: re-encoding it gives the same bytes,
// and every field a store or a fitness reads is bit-identical.
TEST(EvaluationCodec, ResultsSurviveTheWireBitForBit) {
  for (uint64_t seed : {0u, 1u, 2u, 3u}) {
    RandomStream stream(seed, Purpose::kRandomGenome);
    const Genome g =
        seed == 0 ? test::ReferenceWalker() : RandomGenome(DefaultDescription(), stream);
    Result<EvaluationResult> r = Evaluate(g, Spec(), PhysicsConfig{}, GrowthOptions{});
    ASSERT_TRUE(r.ok());
    const std::string bytes = EncodeResult(*r);
    Result<EvaluationResult> back = DecodeResult(bytes);
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(EncodeResult(*back), bytes);
    EXPECT_EQ(back->valid, r->valid);
    EXPECT_EQ(back->invalid_reason, r->invalid_reason);
    EXPECT_EQ(std::bit_cast<uint64_t>(back->fitness), std::bit_cast<uint64_t>(r->fitness));
    EXPECT_EQ(back->trajectory_hash, r->trajectory_hash);
    ASSERT_EQ(back->simulations.size(), r->simulations.size());
    for (size_t i = 0; i < r->simulations.size(); ++i) {
      const SimulationResult &a = r->simulations[i], &b = back->simulations[i];
      EXPECT_EQ(b.checkpoints, a.checkpoints);
      EXPECT_EQ(b.foods, a.foods);
      EXPECT_EQ(b.log_w_s, a.log_w_s);
      EXPECT_EQ(b.score.w_s, a.score.w_s);
      EXPECT_EQ(std::bit_cast<uint64_t>(b.score.log_w), std::bit_cast<uint64_t>(a.score.log_w));
      EXPECT_EQ(b.episodes.size(), a.episodes.size());
      EXPECT_EQ(b.outcome, a.outcome);
      EXPECT_EQ(b.end_reason, a.end_reason);
    }
  }
}

TEST(EvaluationCodec, JobsCarryEverythingTheyPointTo) {
  const Genome g = test::ReferenceWalker();
  Knockout k{{0, 2}, true};
  EvaluationSpec spec = Spec();
  spec.placement = "fixed";
  spec.directions = 1;
  spec.foods_per_simulation = 1;
  spec.fixed_foods = {{3.0, -0.0}};
  PhysicsConfig physics;
  physics.friction = 0.7;
  GrowthOptions growth;
  growth.block_cap = 9;
  uint64_t sent_hash = 0;
  const std::string bytes = EncodeJob(42, EvaluationJob{&g, spec, &k}, physics, growth, &sent_hash);
  Result<OwnedJob> job = DecodeJob(bytes);
  ASSERT_TRUE(job.ok()) << job.status().message();
  EXPECT_EQ(job->id, 42u);
  EXPECT_EQ(job->genome, g);
  EXPECT_EQ(job->spec.placement, "fixed");
  EXPECT_TRUE(std::signbit(job->spec.fixed_foods[0][1]));  // -0.0 stays -0.0
  ASSERT_TRUE(job->knockout.has_value());
  EXPECT_EQ(job->knockout->neurons, (std::vector<uint32_t>{0, 2}));
  EXPECT_TRUE(job->knockout->food_sensors);
  EXPECT_EQ(job->physics.friction, 0.7);
  EXPECT_EQ(job->growth.block_cap, 9u);
  EXPECT_EQ(SpecHash64(job->spec, job->physics, job->growth), SpecHash64(spec, physics, growth));
  EXPECT_EQ(GenomeHash64(job->genome), GenomeHash64(g));
  EXPECT_EQ(job->genome_hash, GenomeHash64(g));
  EXPECT_EQ(sent_hash, GenomeHash64(g));
  // Any change of spec, physics or growth changes the spec hash.
  EvaluationSpec other = spec;
  other.food_seed ^= 1;
  EXPECT_NE(SpecHash64(other, physics, growth), SpecHash64(spec, physics, growth));
  PhysicsConfig stiffer = physics;
  stiffer.erp = 0.3;
  EXPECT_NE(SpecHash64(spec, stiffer, growth), SpecHash64(spec, physics, growth));
}

TEST(EvaluationCodec, TruncatedOrPaddedBytesAreRefused) {
  const Genome g = test::ReferenceWalker();
  const std::string job =
      EncodeJob(1, EvaluationJob{&g, Spec(), nullptr}, PhysicsConfig{}, GrowthOptions{});
  Result<EvaluationResult> r = Evaluate(g, Spec(), PhysicsConfig{}, GrowthOptions{});
  const std::string result = EncodeResult(*r);
  for (size_t cut : {size_t{0}, size_t{3}, size_t{11}, job.size() / 2, job.size() - 1}) {
    EXPECT_FALSE(DecodeJob(job.substr(0, cut)).ok()) << cut;
  }
  EXPECT_FALSE(DecodeJob(job + "x").ok());
  for (size_t cut : {size_t{0}, size_t{5}, result.size() / 2, result.size() - 1}) {
    EXPECT_FALSE(DecodeResult(result.substr(0, cut)).ok()) << cut;
  }
  std::string huge = result;
  // A simulation count no message could hold is refused before anything is allocated.
  huge[4 + 1 + 4 + r->invalid_reason.size() + 8 + 8 + 4 + 3] = '\x7f';  // the count's top byte
  EXPECT_FALSE(DecodeResult(huge).ok());
}

}  // namespace
}  // namespace forage
