#include "run/replay.h"

#include "engine/util/stop_request.h"

#include "engine/genome/description.h"
#include "engine/sim/evaluator.h"
#include "run/divergence.h"
#include "run/plugin_loader.h"
#include "run/stored_evaluation.h"
#include "store/seals.h"
#include "store/store_queries.h"
#include "store/store_rows.h"
#include "store/writer_lock.h"

namespace forage::run {
namespace {

// The rows replay rebuilds are the store's own builders' (store_rows.h), so that what is
// written and what is compared cannot drift apart.
using store::CheckpointWidth;
using store::EvaluationRows;
using store::GenerationRows;
using store::LineageStore;
using store::MutationRows;
using store::OrganismRows;
using store::PopulationRows;
using store::RejectedDrawRows;
using store::Row;
using store::RunInfo;
using store::SelectionRows;
using store::Show;
using store::SimulationRows;
using store::TableRows;
using store::Value;

// Everything a run's replay needs, loaded once.
struct RunContext {
  RunInfo run;
  ExperimentConfig config;
  Description description;
  RunIdentity identity;
};

Result<RunContext> LoadRun(LineageStore& store, int64_t run_id, ReplayReport& report) {
  Result<std::vector<RunInfo>> runs = store.Runs();
  if (!runs.ok()) return runs.status();
  RunContext ctx;
  bool found = false;
  for (const RunInfo& r : *runs) {
    if (r.id == run_id) {
      ctx.run = r;
      found = true;
    }
  }
  if (!found) return Status::NotFound("no run " + std::to_string(run_id) + " in " + store.path());
  if (Status s = RequirePlugins(store, ctx.run.experiment_id); !s.ok()) return s;
  Result<ExperimentConfig> config = store.StoredExperimentConfig(ctx.run.experiment_id);
  if (!config.ok()) return config.status();
  ctx.config = *config;
  Result<std::string> description = store.ExperimentDescriptionText(ctx.run.experiment_id);
  if (!description.ok()) return description.status();
  Result<Description> d = ParseDescription(*description, "stored description");
  if (!d.ok()) return d.status();
  ctx.description = *d;
  ctx.identity = RunIdentity{ctx.run.seed, ctx.run.repeat};
  if (Result<std::string> build = store.ExperimentBuild(ctx.run.experiment_id); build.ok())
    report.fingerprint_note = FingerprintNote(*build);
  return ctx;
}

Result<TableRows> Stored(LineageStore& store, const TableRows& shape, const std::string& where,
                         const std::vector<int64_t>& params) {
  return store::StoredRows(store, shape, where, params);
}

// The run's seal chain, so that a deleted generation, end or seal cannot replay as identical.
Status CheckSealed(LineageStore& store, const RunContext& ctx, ReplayReport& report) {
  std::vector<std::string> problems;
  const int64_t commits = ctx.run.last_generation + 1 + (ctx.run.ended ? 1 : 0);
  if (Status s = store::CheckSealChain(store, ctx.run.id, commits, problems); !s.ok()) return s;
  for (const std::string& p : problems) report.Differs(p);
  if (problems.empty()) {
    report.lines.push_back("run " + std::to_string(ctx.run.id) + ": seal chain over " +
                           std::to_string(commits) + " commit(s) holds");
  }
  return Status::Ok();
}

Status CheckGeneration(const RunContext& ctx, int64_t generation) {
  if (generation < 0 || generation > ctx.run.last_generation) {
    return Status::NotFound("run " + std::to_string(ctx.run.id) + " has no generation " +
                            std::to_string(generation) + " (it has generations 0.." +
                            std::to_string(ctx.run.last_generation) + ")");
  }
  return Status::Ok();
}

// Generation 0 as the seed makes it: births and population.
Status ReplayInitial(LineageStore& store, const RunContext& ctx, ReplayReport& report) {
  Result<OrganismId> first = store.FirstBornId(ctx.run.id, 0);
  if (!first.ok()) return first.status();
  std::optional<Genome> seed;
  if (ctx.run.seed_organism) {
    Result<Genome> g = store.OrganismGenome(*ctx.run.seed_organism);
    if (!g.ok()) return g.status();
    seed = std::move(g).value();
  }
  std::vector<RejectedDraw> rejected;
  Result<std::vector<Birth>> drawn = InitialPopulation(
      ctx.config, ctx.description, ctx.identity, first->value(), seed ? &*seed : nullptr,
      ctx.run.seed_organism ? ctx.run.seed_organism->value() : 0, &rejected);
  if (!drawn.ok()) return drawn.status();
  const std::vector<Birth>& births = *drawn;
  std::vector<Member> population;
  for (const Birth& b : births) population.push_back({b.organism, b.genome});
  const std::string where = "generation 0 of run " + std::to_string(ctx.run.id);
  if (ctx.config.invalid == InvalidPolicy::kRedraw) {
    TableRows rows = RejectedDrawRows(ctx.run.id, rejected);
    rows.SortByKey();
    Result<TableRows> stored =
        Stored(store, rows, "run_id = ? AND generation = ?", {ctx.run.id, 0});
    if (!stored.ok()) return stored.status();
    CompareRows(rows, *stored, where, report);
  }
  for (TableRows rows :
       {OrganismRows(ctx.run.id, 0, births), MutationRows(births),
        PopulationRows(ctx.run.id, 0, population),
        GenerationRows(ctx.run.id, 0, FoodSeed(ctx.identity, 0), ctx.config.evaluation)}) {
    rows.SortByKey();
    const std::string filter =
        rows.table == "organisms" ? "run_id = ? AND birth_generation = ?"
        : rows.table == "mutations"
            ? "organism_id IN (SELECT id FROM organisms WHERE run_id = ? AND birth_generation = ?)"
            : "run_id = ? AND generation = ?";
    Result<TableRows> stored = Stored(store, rows, filter, {ctx.run.id, 0});
    if (!stored.ok()) return stored.status();
    CompareRows(rows, *stored, where, report);
  }
  return Status::Ok();
}

// Generation g from its stored population: its evaluations and, unless it is the last, its
// selections and the births and population of generation g + 1.
Status ReplayStep(LineageStore& store, const RunContext& ctx, int64_t g, const Evaluator& evaluator,
                  bool with_offspring, ReplayReport& report) {
  Result<std::vector<Member>> population = store.Population(ctx.run.id, g);
  if (!population.ok()) return population.status();
  Result<OrganismId> next = store.FirstBornId(ctx.run.id, g + 1);
  if (!next.ok()) return next.status();
  Result<GenerationOutcome> out =
      RunGeneration(ctx.config, ctx.description, ctx.identity, static_cast<uint32_t>(g),
                    *population, next->value(), evaluator);
  if (!out.ok()) return out.status();
  const std::string where =
      "generation " + std::to_string(g) + " of run " + std::to_string(ctx.run.id);
  const bool evaluated = g < ctx.run.last_generation || ctx.run.ended;
  if (!evaluated) {
    report.lines.push_back(
        where + ": not evaluated in the store yet (an unfinished run); evaluations not compared");
  } else {
    for (TableRows rows : {EvaluationRows(ctx.run.id, *out),
                           SimulationRows(ctx.run.id, *out, CheckpointWidth::kFull)}) {
      rows.SortByKey();
      Result<TableRows> stored =
          Stored(store, rows, "run_id = ? AND generation = ?", {ctx.run.id, g});
      if (!stored.ok()) return stored.status();
      CompareRows(rows, *stored, where, report,
                  SettleSteps(ctx.config.evaluation, ctx.config.physics));
    }
  }
  const bool last = g + 1 >= ctx.config.generations;
  if (!with_offspring || last || g + 1 > ctx.run.last_generation) return Status::Ok();
  const std::string next_where =
      "generation " + std::to_string(g + 1) + " of run " + std::to_string(ctx.run.id);
  TableRows selections = SelectionRows(ctx.run.id, *out);
  Result<TableRows> stored =
      Stored(store, selections, "run_id = ? AND generation = ?", {ctx.run.id, g});
  if (!stored.ok()) return stored.status();
  CompareRows(selections, *stored, where, report);
  if (ctx.config.invalid == InvalidPolicy::kRedraw) {
    TableRows rows = RejectedDrawRows(ctx.run.id, out->rejected);
    rows.SortByKey();
    Result<TableRows> s = Stored(store, rows, "run_id = ? AND generation = ?", {ctx.run.id, g + 1});
    if (!s.ok()) return s.status();
    CompareRows(rows, *s, next_where, report);
  }
  for (TableRows rows :
       {OrganismRows(ctx.run.id, static_cast<uint32_t>(g + 1), out->births),
        MutationRows(out->births),
        PopulationRows(ctx.run.id, static_cast<uint32_t>(g + 1), out->next_population),
        GenerationRows(ctx.run.id, static_cast<uint32_t>(g + 1),
                       FoodSeed(ctx.identity, static_cast<uint32_t>(g + 1)),
                       ctx.config.evaluation)}) {
    rows.SortByKey();
    const std::string filter =
        rows.table == "organisms" ? "run_id = ? AND birth_generation = ?"
        : rows.table == "mutations"
            ? "organism_id IN (SELECT id FROM organisms WHERE run_id = ? AND birth_generation = ?)"
            : "run_id = ? AND generation = ?";
    Result<TableRows> s = Stored(store, rows, filter, {ctx.run.id, g + 1});
    if (!s.ok()) return s.status();
    CompareRows(rows, *s, next_where, report);
  }
  return Status::Ok();
}

std::string KeyOf(const TableRows& t, const Row& row) {
  std::string key;
  for (size_t c = 0; c < t.key && c < row.size(); ++c)
    key += (c ? ", " : "") + t.columns[c] + " " + Show(row[c]);
  return key;
}

}  // namespace

void CompareRows(const TableRows& replayed, const TableRows& stored, const std::string& where,
                 ReplayReport& report, uint32_t settle_steps) {
  const std::string head = where + ": " + replayed.table + ": ";
  const size_t n = std::min(replayed.rows.size(), stored.rows.size());
  for (size_t r = 0; r < n; ++r) {
    const Row& a = replayed.rows[r];
    const Row& b = stored.rows[r];
    for (size_t c = 0; c < a.size(); ++c) {
      if (a[c] == b[c]) continue;
      if (replayed.columns[c] == "checkpoints") {
        // Stores migrated from schema version 1 never recorded checkpoints; the others hold
        // the first 2 or all 8 bytes of each (replay rebuilds all 8).
        if (b[c] == Value(std::string("[]"))) continue;
        if (std::holds_alternative<std::string>(a[c]) &&
            std::holds_alternative<std::string>(b[c]) &&
            store::CheckpointsAgree(std::get<std::string>(a[c]), std::get<std::string>(b[c])))
          continue;
      }
      if (replayed.columns[c] == "engine_version") {
        if (report.engine_note.empty()) {
          const bool legacy = std::holds_alternative<int64_t>(b[c]) && std::get<int64_t>(b[c]) < 5;
          report.engine_note = "stored by engine version " + Show(b[c]) +
                               ", replayed by engine version " + Show(a[c]) +
                               (legacy ? " under the stored engine's protocol (first food placed "
                                         "at birth, a solver shuffle seed per simulation, invalid "
                                         "births kept)"
                                       : "") +
                               ": every other column compared bit for bit";
        }
        continue;
      }
      std::string line = head + "differs at (" + KeyOf(replayed, a) + "): " + replayed.columns[c] +
                         " stored " + Show(b[c]) + ", replayed " + Show(a[c]);
      if (replayed.table == "simulations")
        line += ExplainSimulationDifference(replayed, a, b, settle_steps);
      report.Differs(line);
      return;
    }
  }
  if (replayed.rows.size() != stored.rows.size()) {
    const Row& extra = replayed.rows.size() > n ? replayed.rows[n] : stored.rows[n];
    report.Differs(head + "differs: " + std::to_string(stored.rows.size()) + " row(s) stored, " +
                   std::to_string(replayed.rows.size()) + " replayed; first unmatched (" +
                   KeyOf(replayed, extra) + ") only " +
                   (replayed.rows.size() > n ? "replayed" : "stored"));
    return;
  }
  report.lines.push_back(head + std::to_string(n) + " row(s) identical");
}

Result<ReplayReport> ReplayOrganism(LineageStore& store, OrganismId organism,
                                    std::optional<int64_t> generation, const Evaluator& evaluator,
                                    bool check_seals) {
  ReplayReport report;
  Result<std::vector<LineageStore::EvaluationKey>> keys =
      StoredEvaluationKeys(store, organism, generation);
  if (!keys.ok()) return keys.status();
  const std::vector<LineageStore::EvaluationKey>& items = *keys;
  Result<Genome> genome = store.OrganismGenome(organism);
  if (!genome.ok()) return genome.status();
  Result<RunContext> ctx = LoadRun(store, items[0].run, report);
  if (!ctx.ok()) return ctx.status();
  std::vector<EvaluationJob> jobs;
  for (const LineageStore::EvaluationKey& item : items) {
    EvaluationSpec spec = ctx->config.evaluation;
    spec.food_seed = item.food_seed;
    jobs.push_back({&*genome, spec});
  }
  Result<std::vector<EvaluationResult>> results = evaluator.EvaluateAll(
      jobs, ctx->config.physics, GrowthOptions::FromDescription(ctx->description));
  if (!results.ok()) return results.status();
  for (size_t i = 0; i < items.size(); ++i) {
    GenerationOutcome out;
    out.generation = static_cast<uint32_t>(items[i].generation);
    out.food_seed = items[i].food_seed;
    out.evaluated = {organism.value()};
    out.evaluations = {(*results)[i]};
    const std::string where =
        "organism " + organism.text() + ", generation " + std::to_string(items[i].generation);
    for (TableRows rows : {EvaluationRows(items[i].run, out),
                           SimulationRows(items[i].run, out, CheckpointWidth::kFull)}) {
      rows.SortByKey();
      Result<TableRows> stored =
          Stored(store, rows, "run_id = ? AND generation = ? AND organism_id = ?",
                 {items[i].run, items[i].generation, organism.stored()});
      if (!stored.ok()) return stored.status();
      CompareRows(rows, *stored, where, report,
                  SettleSteps(ctx->config.evaluation, ctx->config.physics));
    }
  }
  if (check_seals) {
    if (Status st = CheckSealed(store, *ctx, report); !st.ok()) return st;
  }
  return report;
}

Result<ReplayReport> ReplayGeneration(LineageStore& store, int64_t run, int64_t generation,
                                      const Evaluator& evaluator) {
  ReplayReport report;
  Result<RunContext> ctx = LoadRun(store, run, report);
  if (!ctx.ok()) return ctx.status();
  if (Status s = CheckGeneration(*ctx, generation); !s.ok()) return s;
  if (generation == 0) {
    if (Status s = ReplayInitial(store, *ctx, report); !s.ok()) return s;
  } else {
    if (Status s = ReplayStep(store, *ctx, generation - 1, evaluator, true, report); !s.ok())
      return s;
  }
  if (Status s = ReplayStep(store, *ctx, generation, evaluator, false, report); !s.ok()) return s;
  if (Status s = CheckSealed(store, *ctx, report); !s.ok()) return s;
  return report;
}

Result<ReplayReport> ReplayRun(LineageStore& store, int64_t run, const Evaluator& evaluator,
                               const std::function<void(size_t done, size_t total)>& progress) {
  ReplayReport report;
  Result<RunContext> ctx = LoadRun(store, run, report);
  if (!ctx.ok()) return ctx.status();
  if (Status s = ReplayInitial(store, *ctx, report); !s.ok()) return s;
  const auto generations = static_cast<size_t>(ctx->run.last_generation + 1);
  for (int64_t g = 0; g <= ctx->run.last_generation; ++g) {
    const bool before = StopRequested() != 0;
    Status s = before ? Status::Interrupted("stopped on request")
                      : ReplayStep(store, *ctx, g, evaluator, true, report);
    if (s.code() == Status::Code::kInterrupted) {
      report.lines.push_back(
          "stopped on request " + std::string(before ? "before" : "during") + " generation " +
          std::to_string(g) + ": " +
          (g == 0 ? std::string("no generation") : "generations 0.." + std::to_string(g - 1)) +
          " of the " + std::to_string(generations) +
          " stored were replayed whole (any difference is shown above); replay the run again "
          "to check it all");
      report.stopped = true;
      return report;
    }
    if (!s.ok()) return s;
    if (progress) progress(static_cast<size_t>(g + 1), generations);
  }
  if (Status s = CheckSealed(store, *ctx, report); !s.ok()) return s;
  if (!ctx->run.ended) {
    const std::string stored = "generations 0.." + std::to_string(ctx->run.last_generation) +
                               " of " + std::to_string(ctx->config.generations);
    if (std::optional<std::string> writer = store::LiveWriterPid(store.path())) {
      // Read from one snapshot, so what was replayed is consistent; the rest is not there yet.
      report.lines.push_back("run " + std::to_string(run) + " is being written now (forage pid " +
                             *writer + "): " + stored +
                             " were committed when this replay began; replay it again once it "
                             "has finished to check the whole run");
      report.incomplete = true;
    } else if (store::RunEndedSinceSnapshot(store.path(), run)) {
      report.lines.push_back("run " + std::to_string(run) +
                             " finished while this replay read it: " + stored +
                             " were committed when it began; replay it again to check the "
                             "whole run");
      report.incomplete = true;
    } else {
      report.Differs("run " + std::to_string(run) + " is not complete: " + stored +
                     " stored and no end recorded ('forage resume' finishes it)");
    }
  }
  return report;
}

}  // namespace forage::run
