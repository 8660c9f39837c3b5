#include "engine/rng/philox_stream.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace forage {
namespace {

// Known-answer vectors published with Random123 (kat_vectors, philox4x64 10 rounds): an
// independent check that the generator underneath is the real Philox.
TEST(Philox4x64, MatchesRandom123KnownAnswers) {
  EXPECT_EQ(Philox4x64Block({0, 0, 0, 0}, {0, 0}),
            (std::array<uint64_t, 4>{0x16554d9eca36314cULL, 0xdb20fe9d672d0fdcULL,
                                     0xd7e772cee186176bULL, 0x7e68b68aec7ba23bULL}));
  const uint64_t ones = ~uint64_t{0};
  EXPECT_EQ(Philox4x64Block({ones, ones, ones, ones}, {ones, ones}),
            (std::array<uint64_t, 4>{0x87b092c3013fe90bULL, 0x438c3c67be8d0224ULL,
                                     0x9cc7d7c69cd777b6ULL, 0xa09caebf594f0ba0ULL}));
  EXPECT_EQ(Philox4x64Block({0x243f6a8885a308d3ULL, 0x13198a2e03707344ULL, 0xa4093822299f31d0ULL,
                             0x082efa98ec4e6c89ULL},
                            {0x452821e638d01377ULL, 0xbe5466cf34e90c6cULL}),
            (std::array<uint64_t, 4>{0xa528f45403e61d95ULL, 0x38c72dbd566e9788ULL,
                                     0xa5a1610e72fd18b5ULL, 0x57bd43b5e52b7fe6ULL}));
}

// The stream layout is part of the stored format: word n of stream (seed, purpose, ids) is
// word n % 4 of Philox(counter = {id0, id1, id2, n / 4}, key = {seed, purpose}).
TEST(RandomStream, LaysWordsOutAsDocumented) {
  RandomStream stream(42, Purpose::kMutation, 3, 7, 11);
  const auto block0 = Philox4x64Block({3, 7, 11, 0}, {42, 2});
  const auto block1 = Philox4x64Block({3, 7, 11, 1}, {42, 2});
  for (int i = 0; i < 4; ++i) EXPECT_EQ(stream.NextU64(), block0[i]);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(stream.NextU64(), block1[i]);
  EXPECT_EQ(stream.words_drawn(), 8u);
}

TEST(RandomStream, PinnedValues) {
  RandomStream stream(1, Purpose::kRandomGenome);
  EXPECT_EQ(stream.NextU64(), Philox4x64Block({0, 0, 0, 0}, {1, 1})[0]);
  // Purposes are stored numbers: renumbering one would change every stored experiment.
  EXPECT_EQ(static_cast<uint64_t>(Purpose::kRandomGenome), 1u);
  EXPECT_EQ(static_cast<uint64_t>(Purpose::kMutation), 2u);
  EXPECT_EQ(static_cast<uint64_t>(Purpose::kCrossover), 3u);
  EXPECT_EQ(static_cast<uint64_t>(Purpose::kGraft), 4u);
  EXPECT_EQ(static_cast<uint64_t>(Purpose::kSelection), 6u);
  EXPECT_EQ(static_cast<uint64_t>(Purpose::kFoodPlacement), 7u);
}

TEST(RandomStream, DrawsDependOnlyOnTheNameNotOnInterleaving) {
  std::vector<uint64_t> alone_a, alone_b;
  {
    RandomStream a(9, Purpose::kSelection, 1, 2, 3);
    for (int i = 0; i < 37; ++i) alone_a.push_back(a.NextU64());
    RandomStream b(9, Purpose::kSelection, 1, 2, 4);
    for (int i = 0; i < 37; ++i) alone_b.push_back(b.NextU64());
  }
  RandomStream a(9, Purpose::kSelection, 1, 2, 3);
  RandomStream b(9, Purpose::kSelection, 1, 2, 4);
  for (int i = 0; i < 37; ++i) {
    EXPECT_EQ(b.NextU64(), alone_b[i]);
    EXPECT_EQ(a.NextU64(), alone_a[i]);
  }
}

TEST(RandomStream, EveryNameComponentSeparatesStreams) {
  const uint64_t base = RandomStream(5, Purpose::kMutation, 1, 2, 3).NextU64();
  EXPECT_NE(base, RandomStream(6, Purpose::kMutation, 1, 2, 3).NextU64());
  EXPECT_NE(base, RandomStream(5, Purpose::kCrossover, 1, 2, 3).NextU64());
  EXPECT_NE(base, RandomStream(5, Purpose::kMutation, 0, 2, 3).NextU64());
  EXPECT_NE(base, RandomStream(5, Purpose::kMutation, 1, 0, 3).NextU64());
  EXPECT_NE(base, RandomStream(5, Purpose::kMutation, 1, 2, 0).NextU64());
}

TEST(RandomStream, SameOnManyThreads) {
  auto draw = [](uint64_t slot) {
    RandomStream s(77, Purpose::kReproduction, 0, 5, slot);
    uint64_t x = 0;
    for (int i = 0; i < 1000; ++i) x ^= s.NextU64() * (i + 1);
    return x;
  };
  std::vector<uint64_t> serial(64), parallel(64);
  for (uint64_t slot = 0; slot < 64; ++slot) serial[slot] = draw(slot);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (uint64_t slot = static_cast<uint64_t>(t); slot < 64; slot += 4)
        parallel[slot] = draw(slot);
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace forage
