#include "cli/eval_command.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>

#include "cli/arguments.h"
#include "cli/eval_spec_options.h"
#include "cli/file_input.h"
#include "cli/organism_target.h"
#include "cli/output_file.h"
#include "engine/fitness/fitness_function.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/limits.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/evaluation_json.h"
#include "engine/util/hex.h"
#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"
#include "run/stored_evaluation.h"
#include "store/lineage_store.h"

namespace forage::cli {
namespace {

struct EvalOptions {
  std::string genome_file;
  std::string db = "lineage.db";
  std::string organism;    // --organism: a stored organism instead of GENOME_FILE
  std::string generation;  // its evaluation in this generation (default: its latest)
  SpecOptions spec;
  bool json = false;
  bool no_food_sensors = false;
  std::string ablation;  // with --no-food-sensors: how; alone, it implies --no-food-sensors
  std::string trace_file;
};

// A trace value, empty where there is none: no food exists before the brain takes control.
std::string OrEmpty(double v) {
  return std::isfinite(v) ? FormatDouble(v) : std::string();
}

void PrintSummary(const EvaluationResult& r, const std::string& hash, const EvaluationSpec& spec) {
  std::printf("genome          %s\n", hash.c_str());
  if (!r.valid) {
    std::printf("valid           no: %s (fitness 0, not simulated)\n", r.invalid_reason.c_str());
    return;
  }
  std::printf("fitness (%s)     %s\n", spec.fitness.c_str(), FormatDouble(r.fitness).c_str());
  std::printf("trajectory      %s (engine version %d)\n", Hex64(r.trajectory_hash).c_str(),
              r.engine_version);
  // Directions in radians, as the store and the JSON hold them: one unit per quantity.
  std::printf("sim  dir (rad)  absorbed  steps        W_l          W_r            W  outcome\n");
  for (const SimulationResult& s : r.simulations) {
    char direction[32] = "random";
    if (std::isfinite(s.direction)) std::snprintf(direction, sizeof direction, "%.4f", s.direction);
    std::printf("%3u  %9s  %4u/%-3zu  %5u  %9.4g  %11.4g  %11.4g  %s\n", s.index, direction,
                s.foods_absorbed, s.foods.size(), s.steps, s.score.w_l, s.score.w_r, s.score.w,
                std::string(Name(s.outcome)).c_str());
    if (!s.end_reason.empty()) {
      std::printf("     ended at step %u: %s\n", s.diverged_at_step, s.end_reason.c_str());
    }
  }
}

// What is evaluated: a genome file under the options given, or a stored organism under its
// experiment's protocol (its evaluation's food seed) with the options given laid over it.
struct EvalTarget {
  Genome genome;
  EvaluationSpec spec;
  PhysicsConfig physics;
  GrowthOptions growth;
  std::optional<run::StoredEvaluation> stored;
  std::string changed;   // the options laid over a stored protocol
  std::string organism;  // its id, "best" resolved
};

Result<EvalTarget> LoadTarget(const EvalOptions& o, const CLI::App& command) {
  EvalTarget t;
  if (o.organism.empty()) {
    if (o.genome_file.empty())
      return Status::InvalidInput("eval: give GENOME_FILE, or --organism ID with --db");
    if (!o.generation.empty())
      return Status::InvalidInput("--generation applies to --organism, not a genome file");
    Result<EvaluationSpec> spec = BuildSpec(o.spec);
    if (!spec.ok()) return spec.status();
    Result<std::string> bytes = ReadInputFile(o.genome_file, limits::kMaxGenomeFileBytes);
    if (!bytes.ok()) return bytes.status();
    Result<Genome> genome = DecodeAny(*bytes, o.genome_file);
    if (!genome.ok()) return genome.status();
    Result<Description> description = LoadDescription(o.spec);
    if (!description.ok()) return description.status();
    t.genome = std::move(genome).value();
    t.spec = *spec;
    t.growth = GrowthOptions::FromDescription(*description);
    return t;
  }
  if (!o.genome_file.empty()) {
    return Status::InvalidInput("eval: " + o.genome_file + " and --organism " + o.organism +
                                " name two genomes; give one");
  }
  Result<std::string> target = ResolveOrganismTarget(o.organism, o.db);
  if (!target.ok()) return target.status();
  Result<OrganismId> id = OrganismId::Parse(*target, "--organism");
  t.organism = *target;
  if (!id.ok()) return id.status();
  Result<run::StoredEvaluation> e =
      StoredEvaluationUnder(o.db, *id, o.generation, command, o.spec, &t.changed);
  if (!e.ok()) return e.status();
  t.genome = e->genome;
  t.spec = e->spec;
  t.physics = e->physics;
  t.growth = e->growth;
  t.stored = std::move(e).value();
  return t;
}

// Which protocol a stored organism was evaluated under, and what the command line changed.
void PrintProtocol(const EvalTarget& t) {
  std::printf("organism        %s, its evaluation in generation %lld of run %lld\n",
              t.organism.c_str(), static_cast<long long>(t.stored->generation),
              static_cast<long long>(t.stored->run));
  std::printf("protocol        its experiment's: %s\n", DescribeProtocol(t.spec).c_str());
  if (!t.changed.empty())
    std::printf("changed         %s (not compared with the store)\n", t.changed.c_str());
}

int Run(const EvalOptions& o, const CLI::App& command) {
  Result<EvalTarget> target = LoadTarget(o, command);
  if (!target.ok()) return Fail(target.status());
  const EvaluationSpec& spec = target->spec;
  const Genome& genome = target->genome;
  if (!o.trace_file.empty()) {
    OutputGuard guard;
    if (target->stored) {
      guard.ProtectStore(o.db);
    } else {
      guard.ProtectInput(o.genome_file);
      guard.ProtectInput(o.spec.description_file);
    }
    if (Status s = guard.Check("--trace", o.trace_file); !s.ok()) return Fail(s);
  }
  // The trace is kept in memory and written whole once the evaluation succeeded, so a
  // failed run never leaves a partial trace behind.
  std::string trace_text;
  TraceSink sink;
  const TraceSink* trace = nullptr;
  if (!o.trace_file.empty()) {
    trace_text =
        "sim,step,t,phase,root_x,root_y,root_z,food_index,food_x,food_y,distance,"
        "absorbed,foods_absorbed\n";
    sink = [&](const TraceRow& row) {
      trace_text += std::to_string(row.sim) + ',' + std::to_string(row.step) + ',' +
                    FormatDouble(row.t) + ',' + (row.active ? "active" : "settle") + ',' +
                    FormatDouble(row.root_x) + ',' + FormatDouble(row.root_y) + ',' +
                    FormatDouble(row.root_z) + ',' + std::to_string(row.food_index) + ',' +
                    OrEmpty(row.food_x) + ',' + OrEmpty(row.food_y) + ',' + OrEmpty(row.distance) +
                    ',' + (row.absorbed ? "1" : "0") + ',' + std::to_string(row.foods_absorbed) +
                    '\n';
    };
    trace = &sink;
  }
  Result<std::optional<FoodAblation>> ablation = AblationOption(o.ablation);
  if (!ablation.ok()) return Fail(ablation.status());
  // The control of a foraging claim: decoy sensors unless told otherwise (docs/foraging.md).
  const bool blind = o.no_food_sensors || ablation->has_value();
  const Knockout food_blind{{}, true, ablation->value_or(kDefaultFoodAblation)};
  Result<EvaluationResult> result =
      Evaluate(genome, spec, target->physics, target->growth, trace, blind ? &food_blind : nullptr);
  if (result.ok() && trace != nullptr) {
    if (Status s = WriteOutputFile(o.trace_file, trace_text); !s.ok()) return Fail(s);
  }
  if (!result.ok()) return Fail(result.status());
  const std::string hash = ContentHash(genome);
  if (o.json) {
    std::printf("%s\n", EvaluationJson(*result, hash).c_str());
  } else {
    if (target->stored) PrintProtocol(*target);
    PrintSummary(*result, hash, spec);
  }
  if (target->stored && target->changed.empty() && !blind) {
    // Its experiment's protocol and seed, unchanged: the store's result, bit for bit.
    const std::string simulated = Hex64(result->trajectory_hash);
    if (simulated != target->stored->trajectory_hash) {
      std::fprintf(stderr,
                   "forage: error: the trajectory differs from the store (stored %s, simulated "
                   "%s); 'forage replay organism %s' says where\n",
                   target->stored->trajectory_hash.c_str(), simulated.c_str(),
                   target->organism.c_str());
      return 1;
    }
    if (!o.json) std::printf("matches the store: trajectory %s\n", simulated.c_str());
  }
  return 0;
}

}  // namespace

void AddEvalCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand("eval", "Evaluate one genome in ODE physics");
  eval->add_option("GENOME_FILE", o->genome_file, "Genome (text or binary; - for stdin)")
      ->check(NonEmptyPath());
  eval->add_option("--organism", o->organism,
                   "A stored organism instead (an id, or best), under its experiment's protocol "
                   "and food seed; the evaluation options given change them")
      ->check(NonEmptyPath());
  eval->add_option("--db", o->db, "Lineage store of --organism")
      ->check(NonEmptyPath())
      ->capture_default_str();
  eval->add_option("--generation", o->generation,
                   "--organism's evaluation in this generation (default: its latest)");
  AddSpecOptions(eval, o->spec);
  eval->add_flag("--json", o->json, "Print the result as one JSON object");
  eval->add_flag("--no-food-sensors", o->no_food_sensors,
                 "Ablate the food sensors (as --ablation says; decoy by default): the "
                 "food-blind control");
  eval->add_option("--ablation", o->ablation,
                   "How the food sensors are ablated: zero (read 0), frozen (hold their reading "
                   "when the brain took control) or decoy (track a decoy food); implies "
                   "--no-food-sensors");
  eval->add_option("--trace", o->trace_file, "Write one CSV row per simulated step to this file")
      ->check(NonEmptyPath());
  eval->callback([o, eval, exit_code] { *exit_code = Run(*o, *eval); });
}

}  // namespace forage::cli
