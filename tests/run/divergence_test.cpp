#include "run/divergence.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "run/replay.h"

namespace forage::run {
namespace {

using store::Row;
using store::SimulationRows;
using store::TableRows;
using store::Value;

// One simulations row, every column as SimulationRows writes it.
struct Sim {
  int64_t sim = 2;
  double direction = 0;
  std::string foods = "[[10, 0]]";
  int64_t steps = 1000;  // active steps
  std::string outcome = "completed";
  int64_t ended_at = 0;
  std::string hash = "00000000000000aa";
  std::vector<std::string> checkpoints;
  double w_l = 1.5;
};

// Checkpoint hashes "c0", "c1", ... with the one at `from` and after replaced by "x0", "x1".
std::vector<std::string> Checkpoints(size_t n, size_t from = SIZE_MAX) {
  std::vector<std::string> c;
  for (size_t i = 0; i < n; ++i) c.push_back((i < from ? "c" : "x") + std::to_string(i));
  return c;
}

TableRows Shape() {
  return SimulationRows(1, GenerationOutcome{});
}

Row MakeRow(const Sim& s) {
  std::string checkpoints = "[";
  for (size_t k = 0; k < s.checkpoints.size(); ++k)
    checkpoints += (k ? ", \"" : "\"") + s.checkpoints[k] + "\"";
  checkpoints += "]";
  const std::map<std::string, Value> values = {{"run_id", int64_t{1}},
                                               {"generation", int64_t{1}},
                                               {"organism_id", int64_t{1}},
                                               {"sim", s.sim},
                                               {"direction", s.direction},
                                               {"foods", s.foods},
                                               {"foods_absorbed", int64_t{0}},
                                               {"steps", s.steps},
                                               {"w_l", s.w_l},
                                               {"w_s", std::string("[1]")},
                                               {"outcome", s.outcome},
                                               {"diverged_at_step", s.ended_at},
                                               {"trajectory_hash", s.hash},
                                               {"checkpoints", checkpoints},
                                               {"end_reason", std::string()}};
  Row row;
  for (const std::string& c : Shape().columns) {
    auto found = values.find(c);
    row.push_back(found != values.end() ? found->second : Value(0.0));
  }
  return row;
}

constexpr uint32_t kSettle = 200;  // 2 s at 0.01 s

std::string Explain(const Sim& replayed, const Sim& stored) {
  return ExplainSimulationDifference(Shape(), MakeRow(replayed), MakeRow(stored), kSettle);
}

TEST(Divergence, NamesTheFirstDifferingCheckpointWindow) {
  Sim stored;
  stored.checkpoints = Checkpoints(24);  // 1200 steps: 200 settle + 1000 active
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Checkpoints(24, 7);  // checkpoint 7 is the state after step 400
  replayed.w_l = 1.25;                        // the first column to differ, as in a real replay
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2 diverged between steps 350 and 400");
}

TEST(Divergence, TheFirstCheckpointDiffering) {
  Sim stored;
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Checkpoints(24, 0);
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2 diverged between steps 0 and 50");
}

// Full-width checkpoints "0000aaaaaaaaaaaa", "0001aaaaaaaaaaaa", ...; from `from` on the low 48
// bits change, and from `high_from` on the first 16 bits too.
std::vector<std::string> Wide(size_t n, size_t from = SIZE_MAX, size_t high_from = SIZE_MAX) {
  std::vector<std::string> c;
  char item[17];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(item, sizeof item, "%04zx%s", i + (i >= high_from ? 0x100 : 0),
                  i >= from ? "bbbbbbbbbbbb" : "aaaaaaaaaaaa");
    c.push_back(item);
  }
  return c;
}

std::vector<std::string> FirstTwoBytes(const std::vector<std::string>& wide) {
  std::vector<std::string> c;
  for (const std::string& w : wide) c.push_back(w.substr(0, 4));
  return c;
}

TEST(Divergence, ShortStoredCheckpointsLocateTheWindow) {
  Sim stored;
  stored.checkpoints = FirstTwoBytes(Wide(24));  // as schema 14 stores them
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Wide(24, 7, 7);  // replay rebuilds all 8 bytes
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2 diverged between steps 350 and 400");
}

TEST(Divergence, ShortCheckpointsThatCollidePlaceTheDivergenceLater) {
  // The states differ from checkpoint 7 on, but its first 16 bits agree by chance (probability
  // 2^-16 per window): the first checkpoint whose short form differs is 9.
  Sim stored;
  stored.checkpoints = FirstTwoBytes(Wide(24));
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Wide(24, 7, 9);
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2 diverged between steps 450 and 500");
}

TEST(Divergence, FullStoredCheckpointsComparedInFull) {
  // A row stored before schema 14 holds every checkpoint's 8 bytes, and all of them count.
  Sim stored;
  stored.checkpoints = Wide(24);
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Wide(24, 7, 9);
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2 diverged between steps 350 and 400");
}

// Both ran 1220 steps; the last checkpoint is at 1200 and agrees, so the window ends at
// step 1220, not 1250.
TEST(Divergence, NeverAWindowPastTheEnd) {
  Sim stored;
  stored.steps = 1020;
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2 diverged between steps 1200 and 1220");
}

TEST(Divergence, AnEarlierEndBoundsTheWindow) {
  Sim stored;
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.outcome = "diverged";
  replayed.ended_at = 530;
  replayed.steps = 330;
  replayed.checkpoints = Checkpoints(10);  // agrees through step 500, then ended at 530
  EXPECT_EQ(Explain(replayed, stored),
            "; simulation 2 diverged between steps 500 and 530 (stored ended at step 1200, "
            "replayed at 530)");
}

TEST(Divergence, AnEndExactlyAtACheckpoint) {
  Sim stored;
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.outcome = "implausible";
  replayed.ended_at = 500;
  replayed.checkpoints = Checkpoints(10);
  EXPECT_EQ(Explain(replayed, stored),
            "; simulation 2's states agree through step 500, where one ended and the other went "
            "on (stored ended at step 1200, replayed at 500)");
}

TEST(Divergence, AFoodSourceThatDiffersIsAnInput) {
  Sim stored;
  stored.foods = "[[9.99, 0.01], [3, 4]]";
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.foods = "[[9.98, 0.02], [3, 4]]";
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Checkpoints(24, 0);
  EXPECT_EQ(Explain(replayed, stored),
            "; the inputs of simulation 2 differ: food source 0 is at (9.99, 0.01) stored, "
            "(9.98, 0.02) replayed (a changed food seed or placement), not a diverged trajectory");
}

// More foods appeared in one (the creature reached one more): not an input difference.
TEST(Divergence, MoreFoodsAppearingIsTheTrajectory) {
  Sim stored;
  stored.foods = "[[10, 0]]";
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.foods = "[[10, 0], [0, 10]]";
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Checkpoints(24, 12);
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2 diverged between steps 600 and 650");
}

TEST(Divergence, ADirectionThatDiffersIsAnInput) {
  Sim stored;
  Sim replayed = stored;
  replayed.direction = 1.5707963267948966;
  EXPECT_EQ(Explain(replayed, stored),
            "; the inputs of simulation 2 differ: direction stored 0, replayed "
            "1.5707963267948966 (a changed spec), not a diverged trajectory");
}

TEST(Divergence, AnIdenticalTrajectorySaysSo) {
  Sim stored;
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.w_l = 2;
  EXPECT_EQ(Explain(replayed, stored), "; simulation 2's trajectory is identical (the same hash)");
}

TEST(Divergence, AlteredHashWithAgreeingCheckpoints) {
  Sim stored;
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.hash = "00000000000000bb";
  replayed.steps = 1000;
  stored.steps = 1000;
  // Both ended at 1200, exactly the last checkpoint, and every checkpoint agrees.
  EXPECT_EQ(Explain(replayed, stored),
            "; simulation 2's checkpoints agree through its end at step 1200 but the trajectory "
            "hashes differ: the stored hash was altered");
}

// CompareRows attaches the window to whichever column differs first.
TEST(Divergence, CompareRowsReportsTheWindowWhateverColumnDiffersFirst) {
  Sim stored;
  stored.checkpoints = Checkpoints(24);
  Sim replayed = stored;
  replayed.w_l = 1.25;
  replayed.hash = "00000000000000bb";
  replayed.checkpoints = Checkpoints(24, 7);
  TableRows a = Shape(), b = Shape();
  a.rows.push_back(MakeRow(replayed));
  b.rows.push_back(MakeRow(stored));
  ReplayReport report;
  CompareRows(a, b, "generation 3 of run 1", report, kSettle);
  ASSERT_EQ(report.differences.size(), 1u);
  const std::string& line = report.differences[0];
  EXPECT_NE(line.find("w_l stored 1.5, replayed 1.25"), std::string::npos) << line;
  EXPECT_NE(line.find("simulation 2 diverged between steps 350 and 400"), std::string::npos)
      << line;
}

}  // namespace
}  // namespace forage::run
