#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "engine/genome/description.h"
#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/growth.h"
#include "engine/genome/test_genomes.h"
#include "engine/genome/variation.h"
#include "engine/util/number_format.h"

namespace forage {
namespace {

const Description& D() {
  return DefaultDescription();
}

Genome Random(uint64_t seed, const Description& d = DefaultDescription()) {
  RandomStream s(seed, Purpose::kRandomGenome);
  return RandomGenome(d, s);
}

// A description with every rate raised, so that structural edits happen all the time.
Description Stormy() {
  std::string text(default_description_text());
  auto replace_all = [&](const std::string& from, const std::string& to) {
    for (size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
  };
  replace_all("rate 0.01 ", "rate 0.3 ");
  replace_all("add 0.02", "add 0.4");
  replace_all("add 0.01", "add 0.4");
  replace_all("remove 0.01", "remove 0.3");
  Result<Description> d = ParseDescription(text, "stormy.desc");
  EXPECT_TRUE(d.ok()) << d.status().message();
  return *d;
}

TEST(RandomGenome, IsValidWithinTheDescriptionAndWhole) {
  int multi_block = 0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    const Genome g = Random(seed);
    ASSERT_TRUE(CheckGenomeAgainst(g, D()).ok())
        << seed << ": " << CheckGenomeAgainst(g, D()).message();
    ASSERT_GE(g.nodes.size(), 2u);  // count 2..4, and every node is connected
    const Phenotype p = Grow(g, GrowthOptions::FromDescription(D()));
    multi_block += p.blocks.size() >= 2 ? 1 : 0;
  }
  // A terminal-only or recursion-limited root connection can leave a one-block organism,
  // which the validity test of docs/protocol.md section 2 rejects; it must stay rare.
  EXPECT_GE(multi_block, 1900);
}

// docs/protocol.md section 6: 1 % per site, about 1 to 10 events per genome.
TEST(Mutation, PerSiteRateAndEventsPerGenome) {
  uint64_t sites = 0, hits = 0, events = 0;
  const int genomes = 3000;
  for (int i = 0; i < genomes; ++i) {
    Genome g = Random(static_cast<uint64_t>(i));
    RandomStream s(1, Purpose::kMutation, 0, 0, static_cast<uint64_t>(i));
    const MutationResult r = Mutate(g, D(), s);
    sites += r.sites;
    hits += r.sites_hit;
    events += r.events.size();
  }
  const double rate = static_cast<double>(hits) / static_cast<double>(sites);
  const double sigma = std::sqrt(0.01 * 0.99 / static_cast<double>(sites));
  EXPECT_NEAR(rate, 0.01, 5 * sigma);
  const double per_genome = static_cast<double>(events) / genomes;
  EXPECT_GE(per_genome, 1.0);
  EXPECT_LE(per_genome, 10.0);
}

TEST(Mutation, ZeroRatesChangeNothing) {
  std::string text(default_description_text());
  for (const char* key : {"rate 0.01 ", "add 0.02", "add 0.01", "remove 0.01"}) {
    const std::string k(key);
    const std::string zero = k.substr(0, k.find(' ')) + " 0" + (k.back() == ' ' ? " " : "");
    for (size_t at = text.find(k); at != std::string::npos; at = text.find(k, at + 1))
      text.replace(at, k.size(), zero);
  }
  Result<Description> d = ParseDescription(text, "still.desc");
  ASSERT_TRUE(d.ok()) << d.status().message();
  for (uint64_t seed = 0; seed < 200; ++seed) {
    Genome g = Random(seed);
    const Genome before = g;
    RandomStream s(seed, Purpose::kMutation);
    const MutationResult r = Mutate(g, *d, s);
    EXPECT_TRUE(r.events.empty());
    EXPECT_EQ(r.sites_hit, 0u);
    EXPECT_EQ(g, before);
  }
}

TEST(Mutation, SameStreamSameChildAndEvents) {
  for (uint64_t seed = 0; seed < 100; ++seed) {
    Genome a = Random(seed), b = Random(seed);
    RandomStream sa(seed, Purpose::kMutation, 4, 5, 6), sb(seed, Purpose::kMutation, 4, 5, 6);
    const MutationResult ra = Mutate(a, D(), sa), rb = Mutate(b, D(), sb);
    EXPECT_EQ(EncodeBinary(a), EncodeBinary(b));
    EXPECT_EQ(ra.events, rb.events);
  }
}

// Chains of mutations at high rates exercise every structural edit; every genome along the
// way stays valid within the description, and every event kind shows up.
TEST(Mutation, LongChainsAtHighRatesStayValid) {
  const Description stormy = Stormy();
  std::map<EventKind, int> kinds;
  for (uint64_t lineage = 0; lineage < 60; ++lineage) {
    Genome g = Random(lineage, stormy);
    for (uint64_t generation = 0; generation < 40; ++generation) {
      RandomStream s(lineage, Purpose::kMutation, generation);
      const MutationResult r = Mutate(g, stormy, s);
      for (const MutationEvent& e : r.events) {
        ++kinds[e.kind];
        ASSERT_FALSE(e.site.empty());
        if (e.kind == EventKind::kGauss || e.kind == EventKind::kResample ||
            e.kind == EventKind::kStep) {
          ASSERT_NE(e.old_value, e.new_value) << e.site;
        }
      }
      const Status valid = CheckGenomeAgainst(g, stormy);
      ASSERT_TRUE(valid.ok()) << lineage << "/" << generation << ": " << valid.message();
    }
  }
  for (EventKind k : {EventKind::kGauss, EventKind::kResample, EventKind::kStep, EventKind::kAdd,
                      EventKind::kRemove, EventKind::kCollect, EventKind::kRepair}) {
    EXPECT_GT(kinds[k], 0) << Name(k);
  }
}

TEST(Mutation, FieldEventsNameTheSiteAndTheValues) {
  // Find a gauss event on a node size and check it against the two genomes.
  for (uint64_t seed = 0; seed < 500; ++seed) {
    Genome g = Random(seed);
    const Genome parent = g;
    RandomStream s(seed, Purpose::kMutation);
    const MutationResult r = Mutate(g, D(), s);
    for (const MutationEvent& e : r.events) {
      if (e.kind != EventKind::kGauss || e.site.find(".size_x") == std::string::npos ||
          e.site.find("connection") != std::string::npos) {
        continue;
      }
      const size_t node = std::stoul(e.site.substr(5));
      EXPECT_EQ(e.site, "node[" + std::to_string(node) + "].size_x");
      bool structural = false;
      for (const MutationEvent& other : r.events) structural |= other.kind >= EventKind::kAdd;
      if (structural) continue;  // indices may have moved
      EXPECT_EQ(e.old_value, FormatDouble(parent.nodes[node].size[0]));
      EXPECT_EQ(e.new_value, FormatDouble(g.nodes[node].size[0]));
      return;
    }
  }
  FAIL() << "no size_x gauss event in 500 mutations";
}

// Three nodes in a chain 0 -> 1 -> 2, each node's size marking which parent it came from.
Genome Chain(double mark) {
  Genome g;
  for (uint32_t n = 0; n < 3; ++n) {
    BlockNode node;
    node.size = {0.2 + 0.1 * n, mark, 0.3};
    node.dof_min = {-0.5, -0.5};
    node.dof_max = {0.5, 0.5};
    if (n < 2) node.connections.push_back(test::Attach(n + 1, Face::kNegZ));
    g.nodes.push_back(node);
  }
  return g;
}

TEST(Crossover, TakesAPrefixOfTheFirstAndTheRestOfTheSecond) {
  const Genome a = Chain(0.4), b = Chain(0.8);
  std::set<size_t> cuts;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    RandomStream s(seed, Purpose::kCrossover);
    const RecombinationResult r = Crossover(a, b, D(), s);
    ASSERT_EQ(r.child.nodes.size(), 3u);
    size_t cut = 0;
    while (cut < 3 && r.child.nodes[cut] == a.nodes[cut]) ++cut;
    ASSERT_GE(cut, 1u);  // the root always comes from the first parent
    for (size_t i = cut; i < 3; ++i) ASSERT_EQ(r.child.nodes[i], b.nodes[i]) << seed;
    cuts.insert(cut);
    EXPECT_TRUE(r.events.empty());  // aligned chains need no repair
  }
  EXPECT_EQ(cuts, (std::set<size_t>{1, 2, 3}));
}

TEST(Graft, RedirectsOneConnectionIntoTheSecondParent) {
  const Genome a = Chain(0.4), b = Chain(0.8);
  for (uint64_t seed = 0; seed < 100; ++seed) {
    RandomStream s(seed, Purpose::kGraft);
    const RecombinationResult r = Graft(a, b, D(), s);
    ASSERT_TRUE(CheckGenomeAgainst(r.child, D()).ok());
    EXPECT_EQ(r.child.nodes[0].size, a.nodes[0].size);
    bool has_second = false;
    for (const BlockNode& node : r.child.nodes) has_second |= node.size[1] == 0.8;
    EXPECT_TRUE(has_second) << seed;
    ASSERT_FALSE(r.events.empty());
    EXPECT_EQ(r.events[0].kind, EventKind::kResample);  // the redirected connection
  }
}

TEST(Recombination, ChildrenOfRandomParentsAreValid) {
  const Description stormy = Stormy();
  for (const Description* d : {&D(), &stormy}) {
    for (uint64_t seed = 0; seed < 1500; ++seed) {
      const Genome a = Random(2 * seed, *d), b = Random(2 * seed + 1, *d);
      RandomStream sc(seed, Purpose::kCrossover), sg(seed, Purpose::kGraft);
      const RecombinationResult c = Crossover(a, b, *d, sc);
      const RecombinationResult g = Graft(a, b, *d, sg);
      ASSERT_TRUE(CheckGenomeAgainst(c.child, *d).ok())
          << seed << CheckGenomeAgainst(c.child, *d).message();
      ASSERT_TRUE(CheckGenomeAgainst(g.child, *d).ok())
          << seed << CheckGenomeAgainst(g.child, *d).message();
    }
  }
}

// Offspring are the same bits whichever thread makes them and in whatever order.
TEST(Variation, SameBitsOnManyThreads) {
  auto offspring = [](uint64_t slot) {
    const Genome a = Random(1000 + slot), b = Random(2000 + slot);
    RandomStream sc(5, Purpose::kCrossover, 0, 1, slot);
    RecombinationResult r = Crossover(a, b, D(), sc);
    RandomStream sm(5, Purpose::kMutation, 0, 1, slot);
    const MutationResult m = Mutate(r.child, D(), sm);
    return ContentHash(r.child) + ":" + std::to_string(m.events.size());
  };
  std::vector<std::string> serial(96), parallel(96);
  for (uint64_t slot = 0; slot < 96; ++slot) serial[slot] = offspring(slot);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      // Reverse order on odd threads: order must not matter either.
      for (uint64_t k = 0; k < 24; ++k) {
        const uint64_t slot =
            t % 2 == 0 ? static_cast<uint64_t>(t) + 4 * k : static_cast<uint64_t>(t) + 4 * (23 - k);
        parallel[slot] = offspring(slot);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace forage
