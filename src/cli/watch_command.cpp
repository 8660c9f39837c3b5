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
#include "cli/watch_page.h"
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

namespace forage::cli {
namespace {

// 16 M floats: 64 MB of poses, an 85 MB page; the paper's longest protocol (6 simulations of
// 3 foods, 60 s timers) of a 20-block creature needs 7.6 M.
constexpr uint64_t kMaxPageFloats = 16'000'000;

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

std::string SimulationLabel(const SimulationResult& s) {
  std::string label = "sim " + std::to_string(s.index);
  if (std::isfinite(s.direction)) {
    char direction[32];
    std::snprintf(direction, sizeof direction, ": %.4f rad", s.direction);
    label += direction;
  }
  return label + ", " + std::to_string(s.foods_absorbed) + " absorbed";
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
  // No --sim: the page opens on the first simulation that absorbs food (decided below).
  Result<uint64_t> chosen =
      o.sim.empty() ? Result<uint64_t>(uint64_t{0}) : Integer("--sim", o.sim, 0, 1u << 20);
  if (!chosen.ok()) return Fail(chosen.status());
  if (*chosen >= target->spec.simulations()) {
    return Fail(Status::InvalidInput("--sim " + o.sim + ": the evaluation has simulations 0.." +
                                     std::to_string(target->spec.simulations() - 1)));
  }

  // Every frame is kept in memory and in the page: refuse, before simulating, an evaluation
  // whose longest possible run would make a page no browser opens.
  const uint64_t longest = uint64_t{target->spec.simulations()} *
                           (SettleSteps(target->spec, target->physics) +
                            uint64_t{target->spec.foods_per_simulation} *
                                static_cast<uint64_t>(std::max(
                                    1.0, std::round(target->spec.timer / target->physics.dt))));
  const uint64_t blocks = Grow(target->genome, target->growth).blocks.size();
  if (longest * blocks * 7 > kMaxPageFloats) {
    return Fail(Status::LimitExceeded(
        "the page could hold up to " + std::to_string(longest) + " frames of " +
        std::to_string(blocks) + " blocks, more than a page can carry (" +
        std::to_string(kMaxPageFloats / 7) +
        " block-frames); choose fewer --directions or --foods, or a shorter --timer"));
  }

  WatchRecording recording;
  recording.title =
      target->title +
      (o.ablation.empty() ? std::string() : ", food sensors ablated (" + o.ablation + ")");
  recording.dt = target->physics.dt;
  recording.absorption_radius = target->spec.absorption_radius;
  recording.initial_simulation = static_cast<uint32_t>(*chosen);
  std::vector<WatchSimulation> sims(target->spec.simulations());
  std::vector<std::vector<uint32_t>> absorbed_at(sims.size());
  const TraceSink sink = [&](const TraceRow& row) {
    WatchSimulation& s = sims[row.sim];
    const Creature& c = *row.creature;
    if (s.blocks == 0) {
      s.blocks = c.block_count();
      if (recording.block_sizes.empty()) {
        for (size_t b = 0; b < c.block_count(); ++b)
          recording.block_sizes.push_back(c.BlockSize(b));
      }
    }
    for (size_t b = 0; b < c.block_count(); ++b) {
      for (double v : c.Pose(b)) s.poses.push_back(static_cast<float>(v));
    }
    if (!row.active) s.settle_steps = row.step;
    if (row.absorbed) absorbed_at[row.sim].push_back(row.step);
  };
  Result<std::optional<FoodAblation>> ablation = AblationOption(o.ablation);
  if (!ablation.ok()) return Fail(ablation.status());
  const Knockout food_blind{{}, true, ablation->value_or(kDefaultFoodAblation)};
  Result<EvaluationResult> result =
      Evaluate(target->genome, target->spec, target->physics, target->growth, &sink,
               ablation->has_value() ? &food_blind : nullptr);
  if (!result.ok()) return Fail(result.status());
  if (!result->valid) {
    return Fail(Status::InvalidInput("the organism is invalid and was never simulated: " +
                                     result->invalid_reason));
  }
  recording.fitness = result->fitness;
  if (o.sim.empty()) {
    for (size_t k = 0; k < result->simulations.size(); ++k) {
      if (result->simulations[k].foods_absorbed > 0) {
        recording.initial_simulation = static_cast<uint32_t>(k);
        break;
      }
    }
  }
  for (size_t k = 0; k < sims.size(); ++k) {
    const SimulationResult& r = result->simulations[k];
    WatchSimulation& s = sims[k];
    s.label = SimulationLabel(r);
    s.score = r.score.w;
    for (size_t f = 0; f < r.foods.size(); ++f) {
      WatchFood food;
      food.x = r.foods[f][0];
      food.y = r.foods[f][1];
      food.appear_step = f == 0 ? s.settle_steps + 1 : absorbed_at[k][f - 1];  // at activation
      if (f < absorbed_at[k].size()) food.absorbed_at = absorbed_at[k][f];
      s.foods.push_back(food);
    }
  }
  recording.simulations = std::move(sims);
  if (Status s = WriteOutputFile(o.out, WatchPage(recording)); !s.ok()) return Fail(s);
  uint32_t frames = 0;
  for (const WatchSimulation& s : recording.simulations) frames += s.frames();
  std::printf(
      "wrote %s: %zu simulation(s), %u frames, fitness %s; it opens on sim %u (%u of %zu "
      "foods absorbed)\n",
      EscapeControl(o.out).c_str(), recording.simulations.size(), frames,
      FormatDouble(result->fitness).c_str(), recording.initial_simulation,
      result->simulations[recording.initial_simulation].foods_absorbed,
      result->simulations[recording.initial_simulation].foods.size());
  if (target->stored && !o.ablation.empty()) {
    std::printf("its food sensors ablated (%s): the food-blind twin, not compared with the store\n",
                o.ablation.c_str());
  } else if (target->stored && !target->changed.empty()) {
    std::printf(
        "re-simulated under the stored protocol changed by %s: not compared with the "
        "store\n",
        target->changed.c_str());
  } else if (target->stored) {
    const std::string simulated = Hex64(result->trajectory_hash);
    if (simulated != target->stored->trajectory_hash) {
      std::fprintf(stderr,
                   "forage: error: the trajectory differs from the store (stored %s, simulated "
                   "%s); 'forage replay organism %s' says where\n",
                   target->stored->trajectory_hash.c_str(), simulated.c_str(), o.target.c_str());
      return 1;
    }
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
