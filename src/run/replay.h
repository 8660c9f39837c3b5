// Replay: re-derive what the store holds from what it holds, and compare bit for bit. An
// organism's evaluations from its genome, seed and config; a generation from the stored
// state of the generation before it (selection, reproduction, mutation, evaluation); a run,
// generation by generation. docs/replay.md says what is guaranteed.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/sim/evaluator.h"
#include "store/lineage_store.h"
#include "store/store_rows.h"

namespace forage::run {

// Replay also checks what re-simulation alone cannot see: that the run's seal chain holds
// (no generation, end or seal deleted) and, for a whole run, that it is complete.
struct ReplayReport {
  std::vector<std::string> lines;        // what was checked, and every first difference
  std::vector<std::string> differences;  // only the differences and problems
  bool identical() const { return differences.empty() && !incomplete && !stopped; }
  // Nothing differed, but the store did not hold all of it (a run still being written).
  bool incomplete = false;
  // Stopped on request (a signal) before the end: `lines` say how far it got.
  bool stopped = false;
  std::string fingerprint_note;  // set when the store was written by another build
  // Set when rows were stored by another engine version: that column is then not compared as a
  // result (a later engine may reproduce an earlier one's results exactly), and this says so.
  std::string engine_note;
  void Differs(const std::string& line) {
    lines.push_back(line);
    differences.push_back(line);
  }
};

// `check_seals`: also check the run's seal chain (verify, which checks every chain once
// itself, replays many organisms without it).
Result<ReplayReport> ReplayOrganism(store::LineageStore& store, OrganismId organism,
                                    std::optional<int64_t> generation, const Evaluator& evaluator,
                                    bool check_seals = true);
Result<ReplayReport> ReplayGeneration(store::LineageStore& store, int64_t run, int64_t generation,
                                      const Evaluator& evaluator);
// Stops between generations when a stop is requested (stop_request.h), with what was replayed
// so far; `progress` hears of each generation replayed.
Result<ReplayReport> ReplayRun(store::LineageStore& store, int64_t run, const Evaluator& evaluator,
                               const std::function<void(size_t done, size_t total)>& progress = {});

// Compares rebuilt rows with stored ones; appends "identical" or the first difference to
// `report`, and for a simulation also where it first diverged (divergence.h), for which
// `settle_steps` is the spec's activation sequence in steps. Used by replay and verify.
void CompareRows(const store::TableRows& replayed, const store::TableRows& stored,
                 const std::string& where, ReplayReport& report, uint32_t settle_steps = 0);

}  // namespace forage::run
