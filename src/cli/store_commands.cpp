#include "cli/store_commands.h"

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
using store_command::ParseShard;
using store_command::StoreOptions;

// A config's [plugins] are loaded before it is parsed, since its keys may name their
// components; files are found relative to the config's folder.
Status LoadConfigPlugins(const std::string& text, const std::string& source) {
  Result<PluginRequest> request = ParsePluginRequest(text, source);
  if (!request.ok()) return request.status();
  return run::LoadRequested(*request, store::FolderOf(source));
}

void ShowProgress(const run::Progress& p) {
  std::string flight;
  if (p.in_flight > 1) flight = "  " + std::to_string(p.in_flight) + " repeats in flight";
  std::fprintf(stderr,
               "run %lld (repeat %u of %u)  generation %u/%u  best %.6g  mean %.6g  %s  "
               "%.1f evaluations/s%s  %.0f s left\n",
               static_cast<long long>(p.run_id), p.repeat + 1, p.repeats, p.generation + 1,
               p.generations, p.best, p.mean, p.evaluator.c_str(), p.evaluations_per_second,
               flight.c_str(), p.seconds_left);
}

int RunEvolve(const StoreOptions& o) {
  StopSafelyOnSignals();
  Result<run::Shard> shard = ParseShard(o.shard);
  if (!shard.ok()) return Fail(shard.status());
  std::string text(default_config_text());
  std::string source = "<built-in config>";
  if (!o.config_file.empty()) {
    Result<std::string> file = ReadInputFile(o.config_file, 1u << 20);
    if (!file.ok()) return Fail(file.status());
    text = *file;
    source = o.config_file;
    if (Status st = LoadConfigPlugins(text, source); !st.ok()) return Fail(st);
  }
  Result<ExperimentConfig> config = ParseExperimentConfig(text, source);
  if (!config.ok()) return Fail(config.status());
  if (!o.seed.empty()) {
    Result<uint64_t> v = Integer("--seed", o.seed, 0, INT64_MAX);
    if (!v.ok()) return Fail(v.status());
    config->seed = *v;
  }
  if (!o.repeats.empty()) {
    Result<uint64_t> v = Integer("--repeats", o.repeats, 1, 100000);
    if (!v.ok()) return Fail(v.status());
    config->repeats = static_cast<uint32_t>(*v);
  }
  if (!o.generations.empty()) {
    Result<uint64_t> v = Integer("--generations", o.generations, 1, 1000000);
    if (!v.ok()) return Fail(v.status());
    config->generations = static_cast<uint32_t>(*v);
  }
  if (!o.population.empty()) {
    Result<uint64_t> v = Integer("--population", o.population, 1, 1000000);
    if (!v.ok()) return Fail(v.status());
    config->population = static_cast<uint32_t>(*v);
  }
  if (Status s = ValidateConfig(*config); !s.ok())
    return Fail(s.WithContext("after the command-line overrides"));
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  std::string description_text(default_description_text());
  if (config->description != "built-in") {
    Result<std::string> d = ReadInputFile(config->description, limits::kMaxDescriptionBytes);
    if (!d.ok()) return Fail(d.status().WithContext("experiment.description"));
    Result<Description> parsed = ParseDescription(*d, config->description);
    if (!parsed.ok()) return Fail(parsed.status());
    description_text = *d;
  }
  const bool existed = store::IdentityOf(o.db).has_value();
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kCreate);
  if (!s.ok()) return Fail(s.status());
  if (existed) {
    // Appending is what evolve does to a store that exists; it must never be a surprise.
    Result<std::vector<int64_t>> held = (*s)->ExperimentIds();
    if (!held.ok()) return Fail(held.status());
    if (!held->empty()) {
      std::fprintf(stderr, "forage: appending experiment %zu to %s, which holds %zu already\n",
                   static_cast<size_t>(held->back() + 1), EscapeControl(o.db).c_str(),
                   held->size());
    }
  }
  if (Status st = run::ResolveSeedKey(**s, *config); !st.ok()) return Fail(st);
  Result<int64_t> experiment =
      run::Evolve(**s, *config, description_text, **evaluator, ShowProgress, *shard);
  if (!experiment.ok())
    return FailOrStopped(experiment.status(), "forage resume --db " + ShellWord(o.db), s->get());
  Result<store::Table> best = store::BestOfExperiment(**s, *experiment);
  if (!best.ok()) return Fail(best.status());
  std::printf("experiment %lld stored in %s\n", static_cast<long long>(*experiment),
              EscapeControl(o.db).c_str());
  if (!best->rows.empty()) {
    const auto id = std::get<int64_t>(best->rows[0][0]);
    std::printf("best of the last generation: organism %lld (fitness %s)\n\n",
                static_cast<long long>(id),
                FormatDouble(std::get<double>(best->rows[0][3])).c_str());
    Result<store::Table> lineage = store::LineageOf(**s, OrganismId::Stored(id));
    if (!lineage.ok()) return Fail(lineage.status());
    std::printf("line of descent of organism %lld (forage lineage %lld --db %s):\n",
                static_cast<long long>(id), static_cast<long long>(id),
                EscapeControl(o.db).c_str());
    PrintTable(*lineage, false);
  }
  return 0;
}

int RunResume(const StoreOptions& o) {
  // Refused before anything is recorded: a refusal must leave no execution behind.
  if (Result<std::optional<double>> seconds = WorldSeconds(o.world_seconds); !seconds.ok())
    return Fail(seconds.status());
  StopSafelyOnSignals();
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kAppend);
  if (!s.ok()) return Fail(s.status());
  Result<int> touched = run::Resume(**s, **evaluator, ShowProgress);
  if (!touched.ok())
    return FailOrStopped(touched.status(), "forage resume --db " + ShellWord(o.db), s->get());
  Result<int> worlds = ResumeStoredWorlds(**s, o.world_seconds, o.threads);
  if (!worlds.ok())
    return FailOrStopped(worlds.status(),
                         "forage resume --db " + ShellWord(o.db) +
                             (o.world_seconds.empty() ? "" : " --seconds " + o.world_seconds));
  std::printf("%d run(s) resumed to completion in %s\n", *touched, EscapeControl(o.db).c_str());
  if ((*s)->has_worlds() && (*worlds > 0 || !o.world_seconds.empty()))
    std::printf("%d world(s) resumed to completion in %s\n", *worlds, EscapeControl(o.db).c_str());
  return 0;
}

int RunKey(const StoreOptions& o) {
  StopSafelyOnSignals();
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  Result<uint64_t> seed = Integer("--validation-seed", o.validation_seed, 0, INT64_MAX);
  if (!seed.ok()) return Fail(seed.status());
  std::optional<OrganismId> by_hand;
  if (!o.id.empty()) {
    Result<OrganismId> id = OrganismId::Parse(o.id, "--organism");
    if (!id.ok()) return Fail(id.status());
    by_hand = *id;
  }
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kAppend);
  if (!s.ok()) return Fail(s.status());
  Result<int64_t> experiment = store::FindStage(**s, o.stage);
  if (!experiment.ok()) return Fail(experiment.status());
  Result<store::KeyChoice> choice = run::ChooseKey(**s, *experiment, *seed, by_hand, **evaluator);
  if (!choice.ok()) return FailOrStopped(choice.status(), "the same forage key command");
  store::Table t;
  t.columns = {"rank", "organism", "run", "foods_absorbed", "first_food_success", "approach_speed"};
  for (const store::KeyCandidate& c : choice->candidates) {
    t.rows.push_back({int64_t{c.rank}, c.organism, c.run, c.foods_absorbed, c.first_food_success,
                      c.approach_speed});
  }
  if (!o.json)
    std::printf("candidates of stage %lld on validation seed %llu:\n",
                static_cast<long long>(*experiment), static_cast<unsigned long long>(*seed));
  PrintTable(t, o.json);
  if (!o.json) {
    std::printf("key organism of stage %lld: %lld (chosen by %s)\n",
                static_cast<long long>(*experiment), static_cast<long long>(choice->organism),
                choice->chosen_by.c_str());
  }
  return 0;
}

int RunStagesCommand(const StoreOptions& o) {
  StopSafelyOnSignals();
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  Result<std::string> text = ReadInputFile(o.config_file, 1u << 20);
  if (!text.ok()) return Fail(text.status());
  Result<StagePlan> plan = ParseStagePlan(*text, o.config_file);
  if (!plan.ok()) return Fail(plan.status());
  const std::string dir = o.config_file.find('/') == std::string::npos
                              ? std::string()
                              : o.config_file.substr(0, o.config_file.rfind('/') + 1);
  std::vector<run::StageSpec> stages;
  for (const StagePlan::Stage& stage : plan->stages) {
    const std::string path =
        !stage.config.empty() && stage.config[0] == '/' ? stage.config : dir + stage.config;
    Result<std::string> stage_text = ReadInputFile(path, 1u << 20);
    if (!stage_text.ok())
      return Fail(stage_text.status().WithContext("stage '" + stage.name + "'"));
    if (Status st = LoadConfigPlugins(*stage_text, path); !st.ok()) return Fail(st);
    Result<ExperimentConfig> config = ParseExperimentConfig(*stage_text, path);
    if (!config.ok()) return Fail(config.status());
    config->name = stage.name;
    std::string description_text(default_description_text());
    if (config->description != "built-in") {
      Result<std::string> d = ReadInputFile(config->description, limits::kMaxDescriptionBytes);
      if (!d.ok()) return Fail(d.status().WithContext("experiment.description"));
      description_text = *d;
    }
    stages.push_back({*config, description_text});
  }
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kCreate);
  if (!s.ok()) return Fail(s.status());
  Result<std::vector<int64_t>> experiments =
      run::RunStages(**s, stages, plan->validation_seed, **evaluator, ShowProgress,
                     [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  if (!experiments.ok())
    return FailOrStopped(
        experiments.status(),
        "forage stages --config " + ShellWord(o.config_file) + " --db " + ShellWord(o.db),
        s->get());
  Result<std::optional<int64_t>> key = store::RecordedKey(**s, experiments->back());
  if (!key.ok()) return Fail(key.status());
  std::printf("%zu stage(s) in %s; the last key organism is %lld\n\n", experiments->size(),
              EscapeControl(o.db).c_str(), static_cast<long long>(key->value_or(0)));
  if (*key) {
    Result<store::Table> lineage = store::LineageOf(**s, OrganismId::Stored(**key));
    if (!lineage.ok()) return Fail(lineage.status());
    PrintTable(*lineage, false);
  }
  return 0;
}

}  // namespace

void AddStoreCommands(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<StoreOptions>();
  CLI::App* evolve = app.add_subcommand("evolve", "Run a stage of evolution into a lineage store");
  AddDb(evolve, *o);
  evolve->add_option("--config", o->config_file, "Stage config (TOML; default: the built-in demo)")
      ->check(NonEmptyPath());
  evolve->add_option("--seed", o->seed, "Override experiment.seed");
  evolve->add_option("--repeats", o->repeats, "Override experiment.repeats");
  evolve->add_option("--generations", o->generations, "Override experiment.generations");
  evolve->add_option("--population", o->population, "Override population.size");
  evolve->add_option("--threads", o->threads, "Evaluation threads (0: every core)")
      ->capture_default_str();
  evolve
      ->add_option("--shard", o->shard,
                   "Only the repeats r with r mod N == I, into their own store (job arrays; "
                   "forage merge joins them)")
      ->type_name("I/N")
      ->check(CLI::Validator(
          [](const std::string& v) {
            return v.empty() ? std::string("--shard '' is not I/N (for example 0/4 ... 3/4)")
                             : std::string();
          },
          "", "I/N"));
  evolve->callback([o, exit_code] { *exit_code = RunEvolve(*o); });

  CLI::App* resume = app.add_subcommand("resume", "Continue every unfinished run of a store");
  AddDb(resume, *o);
  resume->add_option("--threads", o->threads, "Evaluation threads (0: every core)")
      ->capture_default_str();
  resume
      ->add_option("--seconds", o->world_seconds,
                   "Worlds: run to this many simulated seconds (extends a finished world)")
      ->type_name("SECONDS");
  resume->callback([o, exit_code] { *exit_code = RunResume(*o); });

  CLI::App* key = app.add_subcommand(
      "key", "Rank a stage's final bests on a validation set and record its key organism");
  key->add_option("--stage", o->stage, "Stage: experiment id or name")->required();
  key->add_option("--organism", o->id,
                  "Record this organism as the key instead of the best ranked");
  key->add_option("--validation-seed", o->validation_seed, "Seed of the validation set")
      ->capture_default_str();
  key->add_option("--threads", o->threads, "Evaluation threads (0: every core)")
      ->capture_default_str();
  key->add_flag("--json", o->json, "JSON output");
  AddDb(key, *o);
  key->callback([o, exit_code] { *exit_code = RunKey(*o); });

  CLI::App* stages =
      app.add_subcommand("stages", "Run a staged experiment with transfer of key organisms");
  stages
      ->add_option("--config", o->config_file,
                   "Staged experiment file (TOML with [[stage]] entries)")
      ->check(NonEmptyPath())
      ->required();
  stages->add_option("--threads", o->threads, "Evaluation threads (0: every core)")
      ->capture_default_str();
  AddDb(stages, *o);
  stages->callback([o, exit_code] { *exit_code = RunStagesCommand(*o); });
}

}  // namespace forage::cli
