#include "run/divergence.h"

#include <algorithm>
#include <vector>

#include "engine/sim/evaluation.h"

namespace forage::run {
namespace {

using store::Row;
using store::Show;
using store::TableRows;
using store::Value;

const Value* Column(const TableRows& rows, const Row& row, const std::string& name) {
  for (size_t c = 0; c < rows.columns.size() && c < row.size(); ++c)
    if (rows.columns[c] == name) return &row[c];
  return nullptr;
}

std::string Text(const Value* v) {
  return v != nullptr && std::holds_alternative<std::string>(*v) ? std::get<std::string>(*v) : "";
}

int64_t Integer(const Value* v) {
  return v != nullptr && std::holds_alternative<int64_t>(*v) ? std::get<int64_t>(*v) : 0;
}

// The innermost bracketed items of a JSON list as written by store_rows: "[[1, 2], [3, 4]]"
// gives "1, 2" and "3, 4"; "[\"ab\", \"cd\"]" gives "ab" and "cd". Equal text is equal bits,
// since every number is written in its shortest exact form.
std::vector<std::string> Items(const std::string& json) {
  std::vector<std::string> items;
  const bool quoted = json.find('"') != std::string::npos;
  const char open = quoted ? '"' : '[';
  const char close = quoted ? '"' : ']';
  size_t i = quoted ? json.find(open) : json.find(open, 1);
  while (i != std::string::npos) {
    const size_t end = json.find(close, i + 1);
    if (end == std::string::npos) break;
    items.push_back(json.substr(i + 1, end - i - 1));
    i = json.find(open, end + 1);
  }
  return items;
}

// Every step a simulation took, settle steps included: where it completed, or where it
// diverged or became implausible.
int64_t EndStep(const TableRows& rows, const Row& row, uint32_t settle_steps) {
  if (Text(Column(rows, row, "outcome")) != "completed")
    return Integer(Column(rows, row, "diverged_at_step"));
  return settle_steps + Integer(Column(rows, row, "steps"));
}

}  // namespace

std::string ExplainSimulationDifference(const TableRows& rows, const Row& replayed,
                                        const Row& stored, uint32_t settle_steps) {
  const std::string sim = "simulation " + std::to_string(Integer(Column(rows, replayed, "sim")));
  const Value* direction_a = Column(rows, replayed, "direction");
  const Value* direction_b = Column(rows, stored, "direction");
  if (direction_a != nullptr && direction_b != nullptr && *direction_a != *direction_b) {
    return "; the inputs of " + sim + " differ: direction stored " + Show(*direction_b) +
           ", replayed " + Show(*direction_a) + " (a changed spec), not a diverged trajectory";
  }
  const std::vector<std::string> foods_a = Items(Text(Column(rows, replayed, "foods")));
  const std::vector<std::string> foods_b = Items(Text(Column(rows, stored, "foods")));
  for (size_t i = 0; i < foods_a.size() && i < foods_b.size(); ++i) {
    if (foods_a[i] != foods_b[i]) {
      return "; the inputs of " + sim + " differ: food source " + std::to_string(i) + " is at (" +
             foods_b[i] + ") stored, (" + foods_a[i] +
             ") replayed (a changed food seed or placement), not a diverged trajectory";
    }
  }
  const std::string hash_a = Text(Column(rows, replayed, "trajectory_hash"));
  const std::string hash_b = Text(Column(rows, stored, "trajectory_hash"));
  if (hash_a == hash_b) return "; " + sim + "'s trajectory is identical (the same hash)";

  const std::vector<std::string> a = Items(Text(Column(rows, replayed, "checkpoints")));
  const std::vector<std::string> b = Items(Text(Column(rows, stored, "checkpoints")));
  if (b.empty()) return "; " + sim + "'s trajectory differs (the store holds no checkpoints)";
  size_t k = 0;
  // A stored checkpoint may hold only the first bytes of the replayed one (schema 14 on: 2 of
  // 8): two that agree there agree except with probability 2^-16, and then the divergence is
  // placed in a later window.
  while (k < a.size() && k < b.size() && a[k].compare(0, b[k].size(), b[k]) == 0) ++k;
  const int64_t lo = static_cast<int64_t>(k) * kCheckpointInterval;
  if (k < a.size() && k < b.size()) {
    return "; " + sim + " diverged between steps " + std::to_string(lo) + " and " +
           std::to_string(lo + kCheckpointInterval);
  }
  // One checkpoint list is a prefix of the other: the states agree at every checkpoint both
  // reached, and whatever differs lies after the last of them and before the shorter end.
  const int64_t end_a = EndStep(rows, replayed, settle_steps);
  const int64_t end_b = EndStep(rows, stored, settle_steps);
  const int64_t shorter = std::min(end_a, end_b);
  const std::string ends = " (stored ended at step " + std::to_string(end_b) + ", replayed at " +
                           std::to_string(end_a) + ")";
  if (shorter > lo) {
    return "; " + sim + " diverged between steps " + std::to_string(lo) + " and " +
           std::to_string(shorter) + (end_a != end_b ? ends : "");
  }
  if (end_a != end_b) {
    return "; " + sim + "'s states agree through step " + std::to_string(lo) +
           ", where one ended and the other went on" + ends;
  }
  return "; " + sim + "'s checkpoints agree through its end at step " + std::to_string(lo) +
         " but the trajectory hashes differ: the stored hash was altered";
}

}  // namespace forage::run
