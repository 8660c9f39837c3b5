#include "cli/watch_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/arguments.h"
#include "cli/eval_spec_options.h"
#include "cli/file_input.h"
#include "cli/organism_target.h"
#include "cli/output_file.h"
#include "cli/world_watch.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/growth.h"
#include "engine/genome/limits.h"
#include "engine/sim/creature.h"
#include "engine/sim/evaluation.h"
#include "engine/util/hex.h"
#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"
#include "run/stored_evaluation.h"
#include "viewer/evaluation_recording.h"
#include "viewer/watch_page.h"

namespace forage::cli {
namespace {

struct WatchOptions {
  std::string target;
  std::string db = "lineage.db";
  std::string generation;
  std::string sim;       // empty: the first simulation that absorbs food, else 0
  std::string ablation;  // the food-blind twin: zero, frozen or decoy
  std::string out;
  SpecOptions spec;
  bool world = false;  // --world: a stretch of a stored world (world_watch.h)
  std::string run, from, to;
};

// What is simulated, and what the store says of it when the target is a stored organism.
struct WatchTarget {
  Genome genome;
  EvaluationSpec spec;
  PhysicsConfig physics;
  GrowthOptions growth;
  std::string title;
  std::optional<run::StoredEvaluation> stored;
  std::string changed;  // the evaluation options laid over the stored protocol, if any
};

Result<WatchTarget> Load(const WatchOptions& o, const CLI::App& command) {
  WatchTarget t;
  if (std::optional<OrganismId> id = OrganismId::IfId(o.target)) {
    Result<run::StoredEvaluation> e =
        StoredEvaluationUnder(o.db, *id, o.generation, command, o.spec, &t.changed);
    if (!e.ok()) return e.status();
    t.genome = e->genome;
    t.spec = e->spec;
    t.physics = e->physics;
    t.growth = e->growth;
    t.title = "organism " + o.target + ", generation " + std::to_string(e->generation) +
              " of run " + std::to_string(e->run);
    if (!t.changed.empty()) t.title += ", protocol changed: " + t.changed;
    t.stored = std::move(e).value();
    return t;
  }
  if (!o.generation.empty())
    return Status::InvalidInput("--generation applies to a stored organism, not a genome file");
  Result<EvaluationSpec> spec = BuildSpec(o.spec);
  if (!spec.ok()) return spec.status();
  Result<Description> description = LoadDescription(o.spec);
  if (!description.ok()) return description.status();
  Result<std::string> bytes = ReadInputFile(o.target, limits::kMaxGenomeFileBytes);
  if (!bytes.ok()) return bytes.status();
  Result<Genome> genome = DecodeAny(*bytes, o.target);
  if (!genome.ok()) return genome.status();
  t.genome = std::move(genome).value();
  t.spec = *spec;
  t.growth = GrowthOptions::FromDescription(*description);
  t.title = "genome " + ContentHash(t.genome).substr(0, 12) + ", seed " + o.spec.seed;
  return t;
}

int Run(const WatchOptions& o, const CLI::App& command) {
  if (o.out.empty()) return Fail(Status::InvalidInput("--out FILE.html is required"));
  Result<WatchTarget> target = Load(o, command);
  if (!target.ok()) return Fail(target.status());
  OutputGuard guard;
  if (target->stored) {
    guard.ProtectStore(o.db);
  } else {
    guard.ProtectInput(o.target);
    guard.ProtectInput(o.spec.description_file);
  }
  if (Status s = guard.Check("--out", o.out); !s.ok()) return Fail(s);
  // No --sim: the page opens on the first simulation that absorbs food.
  Result<uint64_t> chosen =
      o.sim.empty() ? Result<uint64_t>(uint64_t{0}) : Integer("--sim", o.sim, 0, 1u << 20);
  if (!chosen.ok()) return Fail(chosen.status());

  Result<std::optional<FoodAblation>> ablation = AblationOption(o.ablation);
  if (!ablation.ok()) return Fail(ablation.status());
  const Knockout food_blind{{}, true, ablation->value_or(kDefaultFoodAblation)};
  Result<viewer::RecordedEvaluation> recorded = viewer::RecordEvaluation(
      target->genome, target->spec, target->physics, target->growth,
      ablation->has_value() ? &food_blind : nullptr,
      o.sim.empty() ? std::nullopt : std::optional<uint32_t>(static_cast<uint32_t>(*chosen)));
  if (!recorded.ok()) return Fail(recorded.status());
  const EvaluationResult& result = recorded->result;
  viewer::WatchRecording& recording = recorded->recording;
  recording.title =
      target->title +
      (o.ablation.empty() ? std::string() : ", food sensors ablated (" + o.ablation + ")");
  // A stored organism's page says whether its trajectory is the store's (watched as stored).
  const bool compared = target->stored && o.ablation.empty() && target->changed.empty();
  const std::string simulated = Hex64(result.trajectory_hash);
  const bool matches = !compared || viewer::CheckAgainstStore(
                                        recording, simulated, target->stored->trajectory_hash,
                                        "generation " + std::to_string(target->stored->generation) +
                                            " of run " + std::to_string(target->stored->run));
  if (target->stored && !compared)
    recording.check = std::string("not compared with the store: ") +
                      (o.ablation.empty() ? "its protocol changed" : "its food sensors ablated");
  if (Status s = WriteOutputFile(o.out, viewer::WatchPage(recording)); !s.ok()) return Fail(s);
  uint32_t frames = 0;
  for (const viewer::WatchSimulation& s : recording.simulations) frames += s.frames();
  std::printf(
      "wrote %s: %zu simulation(s), %u frames, fitness %s; it opens on sim %u (%u of %zu "
      "foods absorbed)\n",
      EscapeControl(o.out).c_str(), recording.simulations.size(), frames,
      FormatDouble(result.fitness).c_str(), recording.initial_simulation,
      result.simulations[recording.initial_simulation].foods_absorbed,
      result.simulations[recording.initial_simulation].foods.size());
  if (target->stored && !o.ablation.empty()) {
    std::printf("its food sensors ablated (%s): the food-blind twin, not compared with the store\n",
                o.ablation.c_str());
  } else if (target->stored && !target->changed.empty()) {
    std::printf(
        "re-simulated under the stored protocol changed by %s: not compared with the "
        "store\n",
        target->changed.c_str());
  } else if (target->stored && !matches) {
    std::fprintf(stderr,
                 "forage: error: the trajectory differs from the store (stored %s, simulated "
                 "%s); 'forage replay organism %s' says where\n",
                 target->stored->trajectory_hash.c_str(), simulated.c_str(), o.target.c_str());
    return 1;
  } else if (target->stored) {
    std::printf("trajectory %s matches the store (generation %lld of run %lld)\n",
                simulated.c_str(), static_cast<long long>(target->stored->generation),
                static_cast<long long>(target->stored->run));
  }
  return 0;
}

}  // namespace

void AddWatchCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<WatchOptions>();
  CLI::App* watch = app.add_subcommand(
      "watch", "Re-simulate an evaluation and write it as a self-contained web page");
  watch
      ->add_option("TARGET", o->target,
                   "Organism id in --db, best (the store's best organism), or a genome file (not "
                   "with --world)")
      ->check(NonEmptyPath());
  watch->add_flag("--world", o->world, "A stretch of a stored world instead (--from, --to, --run)");
  watch->add_option("--from", o->from, "--world: from this simulated second (default 0)")
      ->type_name("SECONDS");
  watch->add_option("--to", o->to, "--world: to this one (default: a minute on)")
      ->type_name("SECONDS");
  watch->add_option("--run", o->run, "--world: the world's run id (default: the newest)")
      ->type_name("INT");
  watch->add_option("--db", o->db, "Lineage store")->capture_default_str();
  watch->add_option("--generation", o->generation,
                    "A stored organism's evaluation in this generation (default: its latest)");
  watch->add_option("--sim", o->sim,
                    "The simulation the page shows first (default: the first that absorbs food, "
                    "else 0)");
  watch->add_option("--ablation", o->ablation,
                    "Watch the food-blind twin: the food sensors ablated (zero, frozen or decoy)");
  AddSpecOptions(watch, o->spec);
  watch->add_option("--out", o->out, "HTML file to write")->check(NonEmptyPath())->required();
  watch->callback([o, watch, exit_code] {
    if (o->world) {
      if (!o->target.empty()) {
        *exit_code = Fail(Status::InvalidInput("watch --world shows a stored world, not " +
                                               o->target + " (give --db and --run)"));
        return;
      }
      WorldWatchOptions w{o->db, o->run, o->from, o->to, o->out};
      *exit_code = RunWorldWatch(w);
      return;
    }
    if (o->target.empty()) {
      *exit_code = Fail(Status::InvalidInput(
          "watch: give TARGET (an organism id in --db, or a genome file), or --world"));
      return;
    }
    if (!o->run.empty() || !o->from.empty() || !o->to.empty()) {
      *exit_code = Fail(Status::InvalidInput("--run, --from and --to apply to watch --world"));
      return;
    }
    Result<std::string> target = ResolveOrganismTarget(o->target, o->db);
    if (!target.ok()) {
      *exit_code = Fail(target.status());
      return;
    }
    WatchOptions resolved = *o;
    resolved.target = std::move(target).value();
    *exit_code = Run(resolved, *watch);
  });
}

}  // namespace forage::cli
