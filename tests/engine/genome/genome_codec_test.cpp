#include <gtest/gtest.h>

#include <thread>

#include "engine/genome/description.h"
#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"
#include "engine/genome/variation.h"

namespace forage {
namespace {

std::string_view AsChars(const std::vector<uint8_t>& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

TEST(GenomeText, HandWrittenFileDecodesToTheHandBuiltGenome) {
  Result<Genome> g = DecodeText(test::TwoBlocksText(), "two.genome");
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(*g, test::TwoBlocks());
}

TEST(GenomeText, WriterIsCanonical) {
  const std::string text = EncodeText(test::TwoBlocks());
  // Comments, spacing and key order are free when reading; the writer has one form.
  EXPECT_EQ(text.substr(0, text.find("hash")),
            "forage-genome 1\n"
            "node 0 size 2 1 0.5 joint hinge dof0 -0.5 0.5 dof1 -0.5 0.5 recursion 1\n"
            "  connection 0 to 1 face px u 0 v 0 orientation 0 scale 1 reflect no terminal no\n"
            "  neuron 0 type Wave period 1.5 phase 0.25\n"
            "    input 0 kind sensor scope global branch 0 index 1 weight 0.5\n"
            "  effector 0 kind neuron scope self branch 0 index 0 weight 1\n"
            "  effector 1 kind constant scope self branch 0 index 0 weight 0\n"
            "node 1 size 1 0.5 0.5 joint hinge dof0 -1 1 dof1 -0.25 0.25 recursion 1\n"
            "  effector 0 kind neuron scope parent branch 0 index 0 weight -2\n"
            "  effector 1 kind sensor scope self branch 0 index 0 weight 0.125\n"
            "global\n");
}

TEST(GenomeText, KeysMayComeInAnyOrder) {
  std::string text = test::TwoBlocksText();
  const std::string from = "size 1 0.5 0.5 joint hinge dof0 -1 1 dof1 -0.25 0.25 recursion 1";
  text.replace(text.find(from), from.size(),
               "recursion 1 dof1 -0.25 0.25 joint hinge size 1 0.5 0.5 dof0 -1 1");
  Result<Genome> g = DecodeText(text, "shuffled.genome");
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(*g, test::TwoBlocks());
}

TEST(GenomeBinary, LayoutOfAHandGenome) {
  const std::vector<uint8_t> bytes = EncodeBinary(test::TwoBlocks());
  ASSERT_GE(bytes.size(), 9u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "FGNM");
  EXPECT_EQ(bytes[4], 1);  // format version
  EXPECT_EQ(bytes[5], 2);  // node count, little-endian u32
  EXPECT_EQ(bytes[6] | bytes[7] | bytes[8], 0);
  // Root size x = 2.0 = 0x4000000000000000, little-endian.
  EXPECT_EQ(bytes[9 + 7], 0x40);
  // 4+1 magic/version, 4 count; per node 24 size + 1 joint + 32 dofs + 4 recursion
  // + 4 + 39/connection + 4 + neurons + 2 x 18 effectors; 4 global count.
  const size_t wave = 1 + 1 + 16 + 4 + 18;
  const size_t root = 24 + 1 + 32 + 4 + 4 + 39 + 4 + wave + 36;
  const size_t leg = 24 + 1 + 32 + 4 + 4 + 4 + 36;
  EXPECT_EQ(bytes.size(), 9 + root + leg + 4);
}

TEST(GenomeHash, IsStableAndContentAddressed) {
  const Genome g = test::TwoBlocks();
  EXPECT_EQ(ContentHash(g).size(), 32u);
  EXPECT_EQ(ContentHash(g), ContentHash(test::TwoBlocks()));
  Genome changed = g;
  changed.nodes[1].size[2] = 0.5000000000000001;
  EXPECT_NE(ContentHash(changed), ContentHash(g));
  // Pinned: the hash of a genome is its identity in every store.
  EXPECT_EQ(ContentHash(g), "9c5da97b61dd8c2bf2f1c6a430fbdb86");
}

// Thousands of random genomes (and their mutants) survive both encodings bit for bit.
TEST(GenomeCodec, RoundTripsOverThousandsOfRandomGenomes) {
  const Description& d = DefaultDescription();
  for (uint64_t seed = 0; seed < 3000; ++seed) {
    RandomStream stream(seed, Purpose::kRandomGenome);
    Genome g = RandomGenome(d, stream);
    if (seed % 2 == 1) {
      RandomStream m(seed, Purpose::kMutation);
      Mutate(g, d, m);
    }
    const std::vector<uint8_t> bytes = EncodeBinary(g);
    Result<Genome> from_binary = DecodeBinary(AsChars(bytes), "mem");
    ASSERT_TRUE(from_binary.ok()) << seed << ": " << from_binary.status().message();
    ASSERT_EQ(EncodeBinary(*from_binary), bytes) << seed;

    const std::string text = EncodeText(g);
    Result<Genome> from_text = DecodeText(text, "mem");
    ASSERT_TRUE(from_text.ok()) << seed << ": " << from_text.status().message();
    ASSERT_EQ(EncodeText(*from_text), text) << seed;
    ASSERT_EQ(EncodeBinary(*from_text), bytes) << seed;
    ASSERT_EQ(*from_text, g);
  }
}

TEST(RandomGenome, SameSeedSameBytesDifferentSeedDifferentGenome) {
  const Description& d = DefaultDescription();
  RandomStream a(123, Purpose::kRandomGenome), b(123, Purpose::kRandomGenome),
      c(124, Purpose::kRandomGenome);
  const Genome ga = RandomGenome(d, a), gb = RandomGenome(d, b), gc = RandomGenome(d, c);
  EXPECT_EQ(EncodeBinary(ga), EncodeBinary(gb));
  EXPECT_NE(ContentHash(ga), ContentHash(gc));
}

// A golden genome: random genome generation is part of the stored format (a stage's initial
// population is regenerated from its seed), so its output may change only in a commit that
// says why.
TEST(RandomGenome, GoldenHash) {
  RandomStream stream(1, Purpose::kRandomGenome);
  EXPECT_EQ(ContentHash(RandomGenome(DefaultDescription(), stream)),
            "51d2f9e5a26ed8a97a71c6715742c878");
}

TEST(RandomGenome, SameBytesOnManyThreads) {
  const Description& d = DefaultDescription();
  auto make = [&](uint64_t slot) {
    RandomStream s(99, Purpose::kRandomGenome, 0, 0, slot);
    return ContentHash(RandomGenome(d, s));
  };
  std::vector<std::string> serial(64), parallel(64);
  for (uint64_t slot = 0; slot < 64; ++slot) serial[slot] = make(slot);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (uint64_t slot = static_cast<uint64_t>(t); slot < 64; slot += 4)
        parallel[slot] = make(slot);
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace forage
