#include "cli/check_commands.h"

#include "cli/store_options.h"

#include <signal.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <thread>

#include "cli/arguments.h"
#include "cli/file_input.h"
#include "cli/interrupts.h"
#include "cli/organism_target.h"
#include "cli/output_file.h"
#include "cli/progress_line.h"
#include "cli/table_output.h"
#include "cli/world_commands.h"
#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/genome_summary.h"
#include "engine/genome/limits.h"
#include "engine/math/det_math.h"
#include "engine/util/number_format.h"
#include "engine/util/stop_request.h"
#include "engine/util/text_checks.h"
#include "run/evolution_driver.h"
#include "run/key_ranking.h"
#include "run/plugin_loader.h"
#include "run/replay.h"
#include "run/verify.h"
#include "store/executions.h"
#include "store/file_identity.h"
#include "store/file_placement.h"
#include "store/merge.h"
#include "store/seals.h"
#include "store/store_queries.h"
#include "store/writer_lock.h"

namespace forage::cli {
namespace {

using store_command::AddDb;
using store_command::OpenForReading;
using store_command::StoreOptions;

int PrintReplay(const Result<run::ReplayReport>& report) {
  if (!report.ok()) return Fail(report.status());
  if (!report->fingerprint_note.empty()) std::printf("%s\n", report->fingerprint_note.c_str());
  if (!report->engine_note.empty()) std::printf("%s\n", report->engine_note.c_str());
  for (const std::string& line : report->lines) std::printf("%s\n", EscapeControl(line).c_str());
  if (report->stopped && report->differences.empty()) {
    // Nothing differed in what was replayed; the verdict on the rest is not known.
    const int signal_number = StopRequested() > 0 ? StopRequested() : SIGINT;
    std::printf("stopped\n");
    return 128 + signal_number;
  }
  std::printf("%s\n", report->identical()                                 ? "identical"
                      : report->differences.empty() && report->incomplete ? "incomplete"
                                                                          : "differs");
  return report->identical() ? 0 : 1;
}

int RunReplay(const StoreOptions& o, const std::string& what) {
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  auto s = OpenForReading(o);
  if (!s.ok()) return Fail(s.status());
  if (what == "organism") {
    Result<OrganismId> id = OrganismId::Parse(o.id, "organism");
    if (!id.ok()) return Fail(id.status());
    std::optional<int64_t> generation;
    if (!o.generation.empty()) {
      Result<uint64_t> g = Integer("--generation", o.generation, 0, INT64_MAX);
      if (!g.ok()) return Fail(g.status());
      generation = static_cast<int64_t>(*g);
    }
    return PrintReplay(run::ReplayOrganism(**s, *id, generation, **evaluator));
  }
  Result<int64_t> run = PositiveId("run", o.run);
  if (!run.ok()) return Fail(run.status());
  if (what == "generation") {
    Result<uint64_t> g = Integer("--gen", o.generation, 0, INT64_MAX);
    if (!g.ok()) return Fail(g.status());
    return PrintReplay(run::ReplayGeneration(**s, *run, static_cast<int64_t>(*g), **evaluator));
  }
  StopSafelyOnSignals();
  return PrintReplay(run::ReplayRun(**s, *run, **evaluator, ProgressLine("replay", "generations")));
}

int RunVerify(const StoreOptions& o) {
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  Result<uint64_t> k = Integer("--replay", o.replay_count, 0, 1000000);
  if (!k.ok()) return Fail(k.status());
  Result<uint64_t> seed = Integer("--seed", o.verify_seed, 0, UINT64_MAX);
  if (!seed.ok()) return Fail(seed.status());
  auto s = OpenForReading(o);
  if (!s.ok()) return Fail(s.status());
  StopSafelyOnSignals();
  Result<run::VerifyReport> report =
      run::Verify(**s, static_cast<uint32_t>(*k), *seed, **evaluator);
  if (!report.ok()) return Fail(report.status());
  if (!report->fingerprint_note.empty()) std::printf("%s\n", report->fingerprint_note.c_str());
  for (const run::VerifyCheck& check : report->checks) {
    std::printf("%s: %s\n", EscapeControl(check.name).c_str(),
                check.problems.empty()
                    ? "ok"
                    : (std::to_string(check.problems.size()) + " PROBLEM(S)").c_str());
  }
  for (const run::VerifyCheck& check : report->checks) {
    for (const std::string& line : check.problems)
      std::printf("problem: %s\n", EscapeControl(line).c_str());
  }
  Result<std::string> content = store::EvolutionContentHash(**s);
  if (!content.ok()) return Fail(content.status());
  if (!content->empty()) {
    std::printf("content hash of the evolution (experiments and seal chains; docs/replay.md): %s\n",
                content->c_str());
  }
  if (report->stopped) {
    const int signal_number = StopRequested() > 0 ? StopRequested() : SIGINT;
    std::printf("%s\n",
                report->ok()
                    ? "stopped on request: no problem in the checks above; the re-simulations not "
                      "reached were not checked (verify again to check them all)"
                    : (std::to_string(report->problem_count()) +
                       " problem(s) in the checks above; stopped on request before the end")
                          .c_str());
    return report->ok() ? 128 + signal_number : 1;
  }
  std::printf("%s\n", report->ok()
                          ? "verified: no problem found"
                          : (std::to_string(report->problem_count()) + " problem(s)").c_str());
  return report->ok() ? 0 : 1;
}

int RunMerge(const StoreOptions& o) {
  for (const std::string& shard : o.shards) {
    if (store::ResolvedPath(shard) == store::ResolvedPath(o.db)) {
      return Fail(
          Status::InvalidInput(shard + ": is the output store itself; merge into another file"));
    }
  }
  StopSafelyOnSignals();
  // The output's name is held for the whole merge; a new output is written under a temporary
  // name and appears only once complete, so a kill never leaves half a merge at that name.
  const bool existed = store::IdentityOf(o.db).has_value();
  const std::string target = existed ? o.db : o.db + ".merging";
  std::optional<store::WriterLock> name;
  if (!existed) {
    Result<store::WriterLock> held = store::WriterLock::Acquire(o.db);
    if (!held.ok()) return Fail(held.status());
    name = std::move(held).value();
    if (Status s = store::RemoveLeftover(target); !s.ok()) return Fail(s);
  }
  const auto remove_target = [&] {
    for (const char* suffix : {"", "-wal", "-shm", ".lock"}) std::remove((target + suffix).c_str());
  };
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(target, store::LineageStore::Mode::kCreate);
  if (!s.ok()) return Fail(s.status());
  store::ExecutionStart start;
  start.command = "merge";
  start.evaluator = LocalEvaluator(1).Facts();
  Result<store::MergeReport> merged = store::MergeShards(**s, o.shards, start);
  s->reset();
  if (merged.ok() && !existed) {
    std::remove((target + ".lock").c_str());
    if (Status placed = store::PlaceWithoutReplacing(target, o.db); !placed.ok()) {
      remove_target();
      return Fail(placed);
    }
  }
  if (!merged.ok()) {
    if (!existed) {  // a refused merge leaves no new file behind
      remove_target();
      std::remove((o.db + ".lock").c_str());
    }
    return FailOrStopped(merged.status(), "the same forage merge command (" + ShellWord(o.db) +
                                              (existed ? " is as it was)" : " was not made)"));
  }
  std::printf("merged %u shard(s) of %s %lld into %s: %u %s, %llu organism(s)\n", merged->shards,
              merged->worlds ? "the world batch from experiment" : "experiment",
              static_cast<long long>(merged->experiment_id), EscapeControl(o.db).c_str(),
              merged->runs, merged->worlds ? "world(s)" : "run(s)",
              static_cast<unsigned long long>(merged->organisms));
  return 0;
}

int RunMigrate(const StoreOptions& o) {
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kMigrate);
  if (!s.ok()) return Fail(s.status());
  Result<int64_t> version = (*s)->SchemaVersion();
  if (!version.ok()) return Fail(version.status());
  std::printf("%s: schema version %lld\n", EscapeControl(o.db).c_str(),
              static_cast<long long>(*version));
  return 0;
}

}  // namespace

void AddCheckCommands(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<StoreOptions>();
  CLI::App* replay =
      app.add_subcommand("replay", "Re-simulate what a store holds and compare bit for bit");
  replay->require_subcommand(1);
  CLI::App* r_org = replay->add_subcommand("organism", "Every stored evaluation of an organism");
  r_org->add_option("ID", o->id, "Organism id")->required();
  r_org->add_option("--generation", o->generation, "Only the evaluation of this generation");
  CLI::App* r_gen = replay->add_subcommand(
      "generation", "A generation, rebuilt from the stored generation before it");
  r_gen->add_option("--run", o->run, "Run id")->required();
  r_gen->add_option("--gen", o->generation, "Generation")->required();
  CLI::App* r_run = replay->add_subcommand("run", "Every generation of a run");
  r_run->add_option("RUN", o->run, "Run id")->required();
  for (CLI::App* cmd : {r_org, r_gen, r_run}) {
    AddDb(cmd, *o);
    cmd->add_option("--threads", o->threads, "Evaluation threads (0: every core)")
        ->capture_default_str();
  }
  r_org->callback([o, exit_code] { *exit_code = RunReplay(*o, "organism"); });
  r_gen->callback([o, exit_code] { *exit_code = RunReplay(*o, "generation"); });
  r_run->callback([o, exit_code] { *exit_code = RunReplay(*o, "run"); });

  CLI::App* verify =
      app.add_subcommand("verify", "Check a store's integrity, invariants and seals");
  AddDb(verify, *o);
  verify->add_option("--replay", o->replay_count, "Re-simulate this many organisms per generation")
      ->capture_default_str();
  verify->add_option("--seed", o->verify_seed, "Seed choosing the organisms to re-simulate")
      ->capture_default_str();
  verify->add_option("--threads", o->threads, "Evaluation threads (0: every core)")
      ->capture_default_str();
  verify->callback([o, exit_code] { *exit_code = RunVerify(*o); });

  CLI::App* merge = app.add_subcommand(
      "merge",
      "Append the finished shards of a job array (evolve --shard, world --seeds --shard) into "
      "one store");
  AddDb(merge, *o);
  merge->add_option("shards", o->shards, "Shard stores, in any order")
      ->required()
      ->check(NonEmptyPath());
  merge->callback([o, exit_code] { *exit_code = RunMerge(*o); });

  CLI::App* migrate = app.add_subcommand(
      "migrate", "Bring an older store to this forage's schema (keeps a backup)");
  AddDb(migrate, *o);
  migrate->callback([o, exit_code] { *exit_code = RunMigrate(*o); });
}

}  // namespace forage::cli
