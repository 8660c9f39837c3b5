#include "engine/evolve/selection.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace forage {
namespace {

std::vector<Candidate> Ten() {
  std::vector<Candidate> c;
  for (uint64_t i = 1; i <= 10; ++i)
    c.push_back({i, static_cast<double>(i)});  // organism i has fitness i
  return c;
}

TEST(Selection, EliteTakesTheBestInOrder) {
  RandomStream s(1, Purpose::kSelection);
  const auto picks = SelectSurvivors(Ten(), {{SelectionMethod::kElite, 3}}, 5, s);
  ASSERT_EQ(picks.size(), 3u);
  EXPECT_EQ(picks[0].organism, 10u);
  EXPECT_EQ(picks[1].organism, 9u);
  EXPECT_EQ(picks[2].organism, 8u);
}

TEST(Selection, EliteTiesGoToTheEarlierCandidate) {
  RandomStream s(1, Purpose::kSelection);
  const std::vector<Candidate> tied{{5, 1.0}, {6, 2.0}, {7, 2.0}};
  const auto picks = SelectSurvivors(tied, {{SelectionMethod::kElite, 1}}, 5, s);
  EXPECT_EQ(picks[0].organism, 6u);
}

TEST(Selection, NoReselectionAcrossMethodsRepeatsWithin) {
  for (uint64_t seed = 0; seed < 200; ++seed) {
    RandomStream s(seed, Purpose::kSelection);
    const auto picks = SelectSurvivors(Ten(),
                                       {{SelectionMethod::kElite, 2},
                                        {SelectionMethod::kRoulette, 6},
                                        {SelectionMethod::kTournament, 4}},
                                       3, s);
    ASSERT_EQ(picks.size(), 12u);
    std::map<uint64_t, std::set<SelectionMethod>> methods;
    for (const Pick& p : picks) methods[p.organism].insert(p.method);
    for (const auto& [organism, used] : methods) ASSERT_EQ(used.size(), 1u) << organism;
    EXPECT_EQ(picks[0].organism, 10u);
    EXPECT_EQ(picks[1].organism, 9u);
    for (size_t i = 2; i < picks.size(); ++i) ASSERT_LE(picks[i].organism, 8u);
  }
}

TEST(Selection, RouletteIsFitnessProportional) {
  RandomStream s(3, Purpose::kSelection);
  const std::vector<Candidate> c{{1, 1.0}, {2, 3.0}, {3, 0.0}};
  const auto picks = SelectSurvivors(c, {{SelectionMethod::kRoulette, 40000}}, 5, s);
  std::map<uint64_t, int> count;
  for (const Pick& p : picks) ++count[p.organism];
  EXPECT_EQ(count[3], 0);
  EXPECT_NEAR(count[2] / 40000.0, 0.75, 0.01);
}

TEST(Selection, RouletteWithNoFitnessIsUniform) {
  RandomStream s(4, Purpose::kSelection);
  const std::vector<Candidate> c{{1, 0.0}, {2, 0.0}};
  const auto picks = SelectSurvivors(c, {{SelectionMethod::kRoulette, 10000}}, 5, s);
  int first = 0;
  for (const Pick& p : picks) first += p.organism == 1;
  EXPECT_NEAR(first / 10000.0, 0.5, 0.03);
}

TEST(Selection, TournamentFavoursTheFitAndNeverPicksTheWorstWithLargeTournaments) {
  RandomStream s(5, Purpose::kSelection);
  const auto picks = SelectSurvivors(Ten(), {{SelectionMethod::kTournament, 2000}}, 5, s);
  std::map<uint64_t, int> count;
  for (const Pick& p : picks) ++count[p.organism];
  // P(best of 5 draws with replacement is organism 10) = 1 - 0.9^5.
  EXPECT_NEAR(count[10] / 2000.0, 1 - 0.59049, 0.04);
  EXPECT_LT(count[1], 5);  // only when all five draws are organism 1: 1e-5
}

TEST(Selection, SameStreamSamePicks) {
  RandomStream a(9, Purpose::kSelection, 1, 2), b(9, Purpose::kSelection, 1, 2);
  const std::vector<SelectionStep> steps{{SelectionMethod::kRoulette, 5},
                                         {SelectionMethod::kTournament, 5}};
  const auto pa = SelectSurvivors(Ten(), steps, 3, a), pb = SelectSurvivors(Ten(), steps, 3, b);
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i].organism, pb[i].organism);
}

}  // namespace
}  // namespace forage
