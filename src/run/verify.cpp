#include "run/verify.h"

#include "run/world_driver.h"
#include "store/world_store.h"

#include "engine/rng/distributions.h"
#include "engine/sim/build_fingerprint.h"
#include "engine/util/stop_request.h"
#include "run/plugin_loader.h"
#include "run/replay.h"

namespace forage::run {
namespace {

using store::LineageStore;
using store::RunInfo;

// K valid evaluations per generation, chosen by the seed; an invalid organism was never
// simulated, so re-deriving its zero would prove nothing.
Status ReplaySample(LineageStore& store, const RunInfo& run, uint32_t k, uint64_t seed,
                    const Evaluator& evaluator, std::vector<std::string>& problems,
                    size_t& replayed, bool& stopped) {
  for (int64_t g = 0; g <= run.last_generation; ++g) {
    Result<std::vector<OrganismId>> evaluated = store.ValidlyEvaluated(run.id, g);
    if (!evaluated.ok()) return evaluated.status();
    std::vector<OrganismId> ids = std::move(evaluated).value();
    RandomStream pick(seed, Purpose::kValidation, static_cast<uint64_t>(run.id),
                      static_cast<uint64_t>(g));
    for (uint32_t i = 0; i < k && !ids.empty(); ++i) {
      const auto at =
          static_cast<size_t>(UniformInt(pick, 0, static_cast<int64_t>(ids.size()) - 1));
      Result<ReplayReport> r = StopRequested() != 0
                                   ? Result<ReplayReport>(Status::Interrupted("stopped"))
                                   : ReplayOrganism(store, ids[at], g, evaluator, false);
      if (!r.ok() && r.status().code() == Status::Code::kInterrupted) {
        stopped = true;
        return Status::Ok();
      }
      if (!r.ok()) {
        problems.push_back("run " + std::to_string(run.id) + ", generation " + std::to_string(g) +
                           ", organism " + ids[at].text() + ": " + r.status().message());
      } else {
        for (const std::string& d : r->differences) problems.push_back(d);
      }
      ids.erase(ids.begin() + static_cast<long>(at));
      ++replayed;
    }
  }
  return Status::Ok();
}

}  // namespace

size_t VerifyReport::problem_count() const {
  size_t n = 0;
  for (const VerifyCheck& c : checks) n += c.problems.size();
  return n;
}

Result<VerifyReport> Verify(LineageStore& store, uint32_t replay_per_generation, uint64_t seed,
                            const Evaluator& evaluator) {
  VerifyReport report;
  // Re-simulation and the config checks need every component the store was evolved with.
  Result<std::vector<int64_t>> experiments = store.ExperimentIds();
  if (!experiments.ok()) return experiments.status();
  for (int64_t e : *experiments) {
    if (Status s = RequirePlugins(store, e); !s.ok()) return s;
  }
  report.checks = store::CheckStore(store);
  Result<std::vector<RunInfo>> runs = store.Runs();
  if (!runs.ok()) {
    report.checks.push_back({"runs", {"the runs could not be read: " + runs.status().message()}});
    return report;
  }
  for (const RunInfo& run : *runs) {
    for (VerifyCheck& c : store::CheckRun(store, run)) report.checks.push_back(std::move(c));
    if (replay_per_generation == 0 || report.stopped) continue;
    const std::string name = "run " + std::to_string(run.id);
    size_t replayed = 0;
    report.checks.push_back(store::RunCheck(
        name + ": valid evaluations re-simulated bit for bit", [&](std::vector<std::string>& p) {
          return ReplaySample(store, run, replay_per_generation, seed, evaluator, p, replayed,
                              report.stopped);
        }));
    report.checks.back().name = name + ": " + std::to_string(replayed) +
                                " valid evaluation(s) re-simulated bit for bit" +
                                (report.stopped ? " (then stopped on request)" : "");
  }
  Result<std::vector<store::WorldRecord>> worlds = store::Worlds(store);
  if (!worlds.ok()) {
    report.checks.push_back(
        {"worlds", {"the worlds could not be read: " + worlds.status().message()}});
  } else {
    for (const store::WorldRecord& w : *worlds) {
      for (VerifyCheck& c : store::CheckWorld(store, w)) report.checks.push_back(std::move(c));
      if (replay_per_generation == 0 || w.last_epoch < 1 || report.stopped) continue;
      // --replay K: K epochs of each world, chosen by the seed, each against the next.
      size_t replayed = 0;
      report.checks.push_back(store::RunCheck(
          "world " + std::to_string(w.run_id), [&](std::vector<std::string>& p) -> Status {
            std::vector<int64_t> epochs;
            for (int64_t e = 0; e < w.last_epoch; ++e) epochs.push_back(e);
            RandomStream pick(seed, Purpose::kValidation, static_cast<uint64_t>(w.run_id));
            for (uint32_t i = 0; i < replay_per_generation && !epochs.empty(); ++i) {
              if (StopRequested() != 0) {
                report.stopped = true;
                return Status::Ok();
              }
              const auto at =
                  static_cast<size_t>(UniformInt(pick, 0, static_cast<int64_t>(epochs.size()) - 1));
              Result<WorldReplayReport> r = ReplayWorldEpoch(store, w.run_id, epochs[at], false);
              if (!r.ok() && r.status().code() == Status::Code::kInterrupted) {
                report.stopped = true;
                return Status::Ok();
              }
              if (!r.ok()) return r.status();
              if (!r->identical) {
                p.push_back("world " + std::to_string(w.run_id) + ", epoch " +
                            std::to_string(epochs[at]) + ": " + r->difference);
              }
              epochs.erase(epochs.begin() + static_cast<long>(at));
              ++replayed;
            }
            return Status::Ok();
          }));
      report.checks.back().name = "world " + std::to_string(w.run_id) + ": " +
                                  std::to_string(replayed) + " epoch(s) re-simulated bit for bit" +
                                  (report.stopped ? " (then stopped on request)" : "");
    }
  }
  if (Result<std::vector<std::string>> builds = store.Builds(); builds.ok()) {
    for (const std::string& build : *builds) {
      const std::string note = FingerprintNote(build);
      if (note.empty()) continue;
      report.fingerprint_note += (report.fingerprint_note.empty() ? "" : "\n") + note;
    }
  }
  return report;
}

}  // namespace forage::run
