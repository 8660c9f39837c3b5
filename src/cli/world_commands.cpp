#include "cli/world_commands.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include "cli/arguments.h"
#include "cli/file_input.h"
#include "cli/interrupts.h"
#include "cli/output_file.h"
#include "cli/store_options.h"
#include "cli/table_output.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/limits.h"
#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"
#include "run/mpi_evaluator.h"
#include "run/plugin_loader.h"
#include "run/world_driver.h"
#include "serve/census_figure.h"
#include "store/file_identity.h"
#include "store/key_store.h"
#include "store/store_queries.h"
#include "store/world_store.h"

namespace forage::cli {
namespace {

struct WorldOptions {
  std::string db = "lineage.db";
  std::string config_file;
  std::string seconds, seed, seeds, shard, epoch, run;
  std::string threads = "0";
};

void ShowWorldProgress(const run::WorldProgress& p) {
  std::fprintf(stderr,
               "world %lld  epoch %lld/%lld  %.0f s simulated  %llu organisms  %llu food items  "
               "%.1f s for the epoch\n",
               static_cast<long long>(p.run_id), static_cast<long long>(p.epoch),
               static_cast<long long>(p.epochs), p.seconds,
               static_cast<unsigned long long>(p.population),
               static_cast<unsigned long long>(p.items), p.wall_seconds);
}

// Who the founders clone: the genome, what it lives under, and the organism it came from.
struct Seed {
  std::shared_ptr<const Genome> genome;
  std::optional<int64_t> organism;
  PhysicsConfig physics;
  Description description;
  std::string description_text;
  std::string sensors = "paper";      // the sensor set it evolved with
  std::optional<int64_t> experiment;  // the stored experiment it came from
};

// The sensor set an experiment's organisms sensed with: a stage's evaluation.sensors, or a
// world's world.sensors (a world's organism may seed another world).
Result<std::string> ExperimentSensors(store::LineageStore& store, int64_t experiment) {
  if (Result<ExperimentConfig> stage = store.StoredExperimentConfig(experiment); stage.ok())
    return stage->evaluation.sensors;
  Result<std::string> text = store.ExperimentConfigText(experiment);
  if (!text.ok()) return text.status();
  Result<WorldConfig> world =
      ParseWorldConfig(*text, "stored config of experiment " + std::to_string(experiment));
  if (!world.ok()) return world.status();
  return world->sensors;
}

// A founding group's seed: the genome file `genome_file` (no store needed: `stored` may be
// null), or else the organism `name` names in `stored`.
// `section` ("population", "rival") names the keys in messages.
Result<Seed> ResolveSeed(store::LineageStore* stored, const std::string& name,
                         const std::string& genome_file, const std::string& section,
                         const std::string& source) {
  Seed seed;
  const std::string seed_key = section + ".seed", genome_key = section + ".genome";
  if (!genome_file.empty()) {
    // Relative to the config file, as every path a config names.
    const std::string path = genome_file[0] == '/' || source.front() == '<'
                                 ? genome_file
                                 : store::FolderOf(source) + "/" + genome_file;
    Result<std::string> bytes = ReadInputFile(path, limits::kMaxGenomeFileBytes);
    if (!bytes.ok()) return bytes.status().WithContext(genome_key);
    Result<Genome> genome = DecodeAny(*bytes, path);
    if (!genome.ok()) return genome.status().WithContext(genome_key);
    seed.description = DefaultDescription();
    if (Status s = CheckGenomeAgainst(*genome, seed.description); !s.ok())
      return s.WithContext(genome_key + " " + path);
    seed.genome = std::make_shared<const Genome>(std::move(genome).value());
    seed.description_text = std::string(default_description_text());
    return seed;
  }
  if (stored == nullptr) return Status::Internal(seed_key + ": a stored seed needs the store");
  store::LineageStore& store = *stored;
  int64_t id = 0;
  if (name == "best") {
    Result<std::optional<int64_t>> best = store::BestOrganism(store);
    if (!best.ok()) return best.status();
    if (!*best) {
      return Status::InvalidInput(
          seed_key + " = \"best\": " + store.path() +
          " holds no validly evaluated organism; evolve first (forage evolve --db " +
          ShellWord(store.path()) + "), or name an organism or a genome file");
    }
    id = **best;
  } else if (name.rfind("key of ", 0) == 0) {
    Result<int64_t> stage = store::FindStage(store, name.substr(7));
    if (!stage.ok()) return stage.status().WithContext(seed_key);
    Result<std::optional<int64_t>> key = store::RecordedKey(store, *stage);
    if (!key.ok()) return key.status();
    if (!*key) {
      return Status::InvalidInput(seed_key + ": stage '" + name.substr(7) +
                                  "' has no key organism yet (forage key --stage ...)");
    }
    id = **key;
  } else {
    Result<int64_t> parsed = PositiveId(seed_key, name);
    if (!parsed.ok()) {
      return Status::InvalidInput(seed_key + " = \"" + name +
                                  "\": expected \"best\", an organism id or \"key of STAGE\"");
    }
    id = *parsed;
  }
  Result<store::OrganismContext> organism = store.Organism(OrganismId::Stored(id));
  if (!organism.ok()) return organism.status().WithContext(seed_key);
  Result<std::string> text = store.ExperimentDescriptionText(organism->experiment_id);
  if (!text.ok()) return text.status();
  Result<std::string> sensors = ExperimentSensors(store, organism->experiment_id);
  if (!sensors.ok()) return sensors.status().WithContext(seed_key);
  seed.sensors = *sensors;
  seed.experiment = organism->experiment_id;
  seed.genome = std::make_shared<const Genome>(organism->genome);
  seed.organism = id;
  seed.physics = organism->physics;
  seed.description = organism->description;
  seed.description_text = *text;
  return seed;
}

// Where a command's world epochs run: every rank of an MPI job, else this process's threads.
Result<std::unique_ptr<run::WorldEpochRunner>> WorldRunner(unsigned threads, size_t worlds) {
  if (run::Mpi().active) return run::MakeMpiWorldRunner(threads, worlds);
  return std::unique_ptr<run::WorldEpochRunner>(run::LocalRunnerFor(threads, worlds));
}

// The worlds a command runs: --seeds A-B (every seed, or with --shard I/N the shard's), or
// none given (the config's one world).
struct Batch {
  std::vector<uint64_t> seeds;
  std::optional<store::ShardOf> shard;
};

Result<Batch> ParseBatch(const WorldOptions& o) {
  if (!o.seed.empty() && !o.seeds.empty()) {
    return Status::InvalidInput("--seed " + EscapeControl(o.seed) + " and --seeds " +
                                EscapeControl(o.seeds) +
                                ": give one (--seeds A-B runs a world per seed)");
  }
  Batch b;
  if (!o.seeds.empty()) {
    Result<std::pair<uint64_t, uint64_t>> range = SeedRange(o.seeds);
    if (!range.ok()) return range.status();
    for (uint64_t v = range->first; v <= range->second; ++v) b.seeds.push_back(v);
  }
  if (o.shard.empty()) return b;
  if (b.seeds.empty()) {
    return Status::InvalidInput("--shard " + EscapeControl(o.shard) +
                                ": a shard runs some worlds of a batch; give --seeds A-B");
  }
  Result<run::Shard> parsed = store_command::ParseShard(o.shard);
  if (!parsed.ok()) return parsed.status();
  if (parsed->count > b.seeds.size()) {
    return Status::InvalidInput("--shard " + o.shard + ": a batch of " +
                                std::to_string(b.seeds.size()) +
                                " world(s) has at most that many shards (each shard runs a world)");
  }
  b.shard = store::ShardOf{parsed->index, parsed->count};
  return b;
}

// The rival's seed: the population's, unless the config names its own, which must live under
// the same description (one world mutates every genome alike) and sense with the same set.
Result<Seed> ResolveRival(store::LineageStore& store, const WorldConfig& config, const Seed& seed,
                          const std::optional<Seed>& file_rival, const std::string& source) {
  if (config.rival_founders == 0 || (config.rival_seed.empty() && config.rival_genome.empty()))
    return seed;
  Result<Seed> rival = file_rival ? Result<Seed>(*file_rival)
                                  : ResolveSeed(&store, config.rival_seed, "", "rival", source);
  if (!rival.ok()) return rival.status();
  if (rival->description_text != seed.description_text) {
    return Status::InvalidInput(source +
                                ": rival: its seed evolved under another genome description than "
                                "the population's; a world mutates every genome under one "
                                "description");
  }
  if (rival->sensors != seed.sensors) {
    return Status::InvalidInput(source + ": rival: its seed evolved with sensor set '" +
                                rival->sensors + "', the population's with '" + seed.sensors +
                                "'; a world senses with one set");
  }
  return rival;
}

// The plugins the founders' experiments were evolved with, each once: a world records them.
Result<std::vector<store::PluginUse>> FoundersPlugins(store::LineageStore& store, const Seed& seed,
                                                      const Seed& rival) {
  std::vector<store::PluginUse> plugins;
  for (const Seed* from : {&seed, &rival}) {
    if (!from->experiment) continue;
    if (Status st = run::RequirePlugins(store, *from->experiment); !st.ok()) return st;
    Result<std::vector<store::PluginUse>> used = store.ExperimentPlugins(*from->experiment);
    if (!used.ok()) return used.status();
    for (const store::PluginUse& u : *used) {
      bool known = false;
      for (const store::PluginUse& p : plugins) known |= p.name == u.name;
      if (!known) plugins.push_back(u);
    }
  }
  return plugins;
}

// "10 clones of organism 56545 and a rival line of 10 clones of organism 56545 (food-blind)".
std::string FoundersText(const WorldConfig& c, const Seed& seed, const Seed& rival) {
  const auto group = [](uint32_t n, const Seed& from, const std::string& file, WorldControl w) {
    std::string clones =
        std::to_string(n) + " clones of " +
        (from.organism ? "organism " + std::to_string(*from.organism) : EscapeControl(file));
    if (w != WorldControl::kNone) clones += " (" + std::string(EnumName(w)) + ")";
    return clones;
  };
  std::string founders = group(c.founders, seed, c.genome, c.control);
  if (c.rival_founders == 0) return founders;
  const bool own = !c.rival_genome.empty() || !c.rival_seed.empty();
  return founders + " and a rival line of " +
         group(c.rival_founders, rival, own ? c.rival_genome : c.genome, c.rival_control);
}

// "world 4", "worlds 1-10 (seeds 1-10, on ...)", "worlds 2, 5, 8 (seeds 1-9, shard 1/3, ...)".
std::string WorldsText(const std::vector<int64_t>& runs, const WorldOptions& o, bool sharded,
                       const std::string& runner) {
  std::string where = runs.size() == 1 ? "world " : "worlds ";
  if (sharded && runs.size() > 1) {
    for (size_t i = 0; i < runs.size(); ++i)
      where += (i == 0 ? "" : ", ") + std::to_string(runs[i]);
  } else {
    where += std::to_string(runs.front());
    if (runs.size() > 1) where += "-" + std::to_string(runs.back());
  }
  if (o.seeds.empty()) return where;
  return where + " (seeds " + o.seeds + (sharded ? ", shard " + o.shard : std::string()) + ", on " +
         runner + ")";
}

// Runs the founded worlds to their end, then a line for each.
int RunFounded(store::LineageStore& store, const std::vector<int64_t>& runs,
               const WorldConfig& config, const WorldOptions& o, run::WorldEpochRunner& runner) {
  const auto epochs = static_cast<int64_t>(config.steps() / config.epoch_steps());
  std::vector<run::WorldGoal> goals;
  for (int64_t run : runs) {
    Result<store::WorldRecord> world = store::FindWorld(store, run);
    if (!world.ok()) return Fail(world.status());
    goals.push_back({*world, epochs});
  }
  if (Status st = run::ContinueWorlds(store, goals, ShowWorldProgress, runner); !st.ok())
    return FailOrStopped(st, "forage resume --db " + ShellWord(o.db));
  for (int64_t run : runs) {
    Result<store::WorldRecord> done = store::FindWorld(store, run);
    if (!done.ok()) return Fail(done.status());
    const std::string seed_of = o.seeds.empty() ? "" : " (seed " + std::to_string(done->seed) + ")";
    std::printf(
        "world %lld%s %s after %s s: %llu organisms alive in %s\n", static_cast<long long>(run),
        seed_of.c_str(), done->outcome.empty() ? "stopped" : done->outcome.c_str(),
        FormatDouble(static_cast<double>(done->last_step) * config.physics.dt).c_str(),
        static_cast<unsigned long long>(done->last_population), EscapeControl(o.db).c_str());
  }
  std::printf("forage history --world --run %lld --db %s shows its census\n",
              static_cast<long long>(runs.front()), ShellWord(o.db).c_str());
  return 0;
}

int RunWorld(const WorldOptions& o) {
  StopSafelyOnSignals();
  std::string text(DefaultWorldText());
  std::string source = "<built-in world>";
  if (!o.config_file.empty()) {
    Result<std::string> file = ReadInputFile(o.config_file, 1u << 20);
    if (!file.ok()) return Fail(file.status());
    text = *file;
    source = o.config_file;
  }
  Result<WorldConfig> config = ParseWorldConfig(text, source);
  if (!config.ok()) return Fail(config.status());
  Result<Batch> batch = ParseBatch(o);
  if (!batch.ok()) return Fail(batch.status());
  std::vector<uint64_t>& seeds = batch->seeds;
  const std::optional<store::ShardOf>& shard = batch->shard;
  if (!seeds.empty()) config->seed = seeds.front();
  if (!o.seed.empty()) {
    Result<uint64_t> v = Integer("--seed", o.seed, 0, INT64_MAX);
    if (!v.ok()) return Fail(v.status());
    config->seed = *v;
  }
  Result<std::optional<double>> seconds = WorldSeconds(o.seconds);
  if (!seconds.ok()) return Fail(seconds.status());
  if (*seconds) config->seconds = **seconds;
  Result<unsigned> threads = WorldThreads(o.threads);
  if (!threads.ok()) return Fail(threads.status());
  if (Status s = ValidateWorldConfig(*config); !s.ok())
    return Fail(s.WithContext("after the command-line overrides"));
  // A seed organism is looked up in the store: never make a new, empty store to look in.
  struct stat existing {};
  const bool needs_store =
      config->genome.empty() ||
      (config->rival_founders > 0 && config->rival_genome.empty() && !config->rival_seed.empty());
  if (needs_store && ::lstat(o.db.c_str(), &existing) != 0) {
    const bool population = config->genome.empty();
    return Fail(Status::InvalidInput(
        std::string(population ? "population" : "rival") + ".seed = \"" +
        (population ? config->seed_organism : config->rival_seed) + "\": there is no store at " +
        o.db + " to find it in; evolve into it first (forage evolve --db " + ShellWord(o.db) +
        "), or seed the world from a genome file (population.genome)"));
  }
  // Genome files are read, and the sensor set looked up, before the store is opened: a refused
  // world leaves no new, empty store behind.
  std::optional<Seed> file_seed, file_rival;
  if (!config->genome.empty()) {
    Result<Seed> r = ResolveSeed(nullptr, "", config->genome, "population", source);
    if (!r.ok()) return Fail(r.status());
    file_seed = std::move(r).value();
  }
  if (config->rival_founders > 0 && !config->rival_genome.empty()) {
    Result<Seed> r = ResolveSeed(nullptr, "", config->rival_genome, "rival", source);
    if (!r.ok()) return Fail(r.status());
    file_rival = std::move(r).value();
  }
  if (file_seed) {
    if (Status st = SensorSetKnown(*config); !st.ok()) return Fail(st.WithContext(source));
  }
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kCreate);
  if (!s.ok()) return Fail(s.status());
  Result<Seed> seed = file_seed
                          ? Result<Seed>(*file_seed)
                          : ResolveSeed(s->get(), config->seed_organism, "", "population", source);
  if (!seed.ok()) return Fail(seed.status());
  Result<Seed> rival = ResolveRival(**s, *config, *seed, file_rival, source);
  if (!rival.ok()) return Fail(rival.status());
  // Organisms sense as their founders evolved to: the seed's sensor set, which a config may
  // name but not change. A plugin's sensors or controller need that plugin loaded.
  if (seed->experiment) {
    if (config->sensors != "paper" && config->sensors != seed->sensors) {
      return Fail(Status::InvalidInput(source + ": world.sensors: '" + config->sensors +
                                       "', but the seed evolved with '" + seed->sensors + "'"));
    }
    config->sensors = seed->sensors;
  }
  Result<std::vector<store::PluginUse>> plugins = FoundersPlugins(**s, *seed, *rival);
  if (!plugins.ok()) return Fail(plugins.status());
  ResolveWorldPhysics(*config, seed->physics);
  if (Status st = ValidateWorldConfig(*config); !st.ok()) return Fail(st.WithContext(source));
  WorldSetup setup;
  setup.config = *config;
  setup.description = seed->description;
  setup.growth = GrowthOptions::FromDescription(setup.description);
  const auto stored = [](const Seed& x) {
    return WorldSeed{x.genome, x.organism ? static_cast<uint64_t>(*x.organism) : 0};
  };
  if (seeds.empty()) seeds.push_back(config->seed);
  // The runner first: under mpirun every rank must be answering before anything is stored.
  const size_t in_shard = shard ? shard->Of(seeds.size()) : seeds.size();
  Result<std::unique_ptr<run::WorldEpochRunner>> runner = WorldRunner(*threads, in_shard);
  if (!runner.ok()) return Fail(runner.status());
  Result<std::vector<int64_t>> runs = run::FoundStoredWorlds(
      **s, setup, seed->description_text, stored(*seed), stored(*rival), *plugins, seeds, shard);
  if (!runs.ok()) return Fail(runs.status());
  std::fprintf(stderr, "%s: %s on %s m x %s m, %s s\n",
               WorldsText(*runs, o, shard.has_value(), (*runner)->Describe()).c_str(),
               FoundersText(*config, *seed, *rival).c_str(), FormatDouble(config->size).c_str(),
               FormatDouble(config->size).c_str(), FormatDouble(config->seconds).c_str());
  return RunFounded(**s, *runs, *config, o, **runner);
}

int RunReplayWorld(const WorldOptions& o) {
  Result<uint64_t> epoch = Integer("--epoch", o.epoch, 0, INT64_MAX);
  if (!epoch.ok()) return Fail(epoch.status());
  Result<unsigned> threads = WorldThreads(o.threads);
  if (!threads.ok()) return Fail(threads.status());
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kRead);
  if (!s.ok()) return Fail(s.status());
  Result<store::WorldRecord> world = ChosenWorld(**s, o.run);
  if (!world.ok()) return Fail(world.status());
  Result<run::WorldReplayReport> r =
      run::ReplayWorldEpoch(**s, world->run_id, static_cast<int64_t>(*epoch), true, *threads);
  if (!r.ok()) return Fail(r.status());
  std::printf(
      "world %lld, epoch %llu: %llu steps re-simulated (%llu births, %llu deaths, %llu "
      "absorptions, %llu food items)\n",
      static_cast<long long>(world->run_id), static_cast<unsigned long long>(*epoch),
      static_cast<unsigned long long>(r->steps), static_cast<unsigned long long>(r->births),
      static_cast<unsigned long long>(r->deaths), static_cast<unsigned long long>(r->absorptions),
      static_cast<unsigned long long>(r->appearances));
  if (r->identical) {
    std::printf("identical: every event and epoch %llu's state, bit for bit\n",
                static_cast<unsigned long long>(*epoch + 1));
    return 0;
  }
  std::printf("DIFFERENT: %s\n", r->difference.c_str());
  return 2;
}

}  // namespace

Result<store::WorldRecord> ChosenWorld(store::LineageStore& store, const std::string& run) {
  if (!run.empty()) {
    Result<int64_t> id = PositiveId("--run", run);
    if (!id.ok()) return id.status();
    return store::FindWorld(store, *id);
  }
  Result<std::vector<store::WorldRecord>> worlds = store::Worlds(store);
  if (!worlds.ok()) return worlds.status();
  if (worlds->empty())
    return Status::NotFound(store.path() + ": the store holds no world (forage world makes one)");
  return worlds->back();
}

int RunWorldHistory(const std::string& db, const std::string& run,
                    const std::optional<FigureOutput>& plot, const std::string& data, bool json) {
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(db, store::LineageStore::Mode::kRead);
  if (!s.ok()) return Fail(s.status());
  Result<store::WorldRecord> world = ChosenWorld(**s, run);
  if (!world.ok()) return Fail(world.status());
  // With a rival, each founding group's line too: its living, and the rival's share of the
  // living, from the stored births and deaths.
  Result<store::WorldCensusView> census = store::ReadWorldCensus(**s, *world);
  if (!census.ok()) return Fail(census.status());
  const store::Table t = census->ToTable();
  PrintTable(t, json);
  if (!data.empty()) {
    if (Status st = WriteOutputFile(data, CsvText(t)); !st.ok()) return Fail(st);
  }
  if (plot) {
    const std::string title =
        "world " + std::to_string(world->run_id) + " ('" + census->config.name + "'): census";
    if (Status st = WriteFigure(*plot, serve::WorldCensusFigure(*census, title, plot->size));
        !st.ok())
      return Fail(st);
    if (!json) std::printf("plot written to %s\n", EscapeControl(plot->path).c_str());
  }
  return 0;
}

Result<std::optional<double>> WorldSeconds(const std::string& text) {
  if (text.empty()) return std::optional<double>();
  Result<double> v = FiniteNumber("--seconds", text);
  if (!v.ok()) return v.status();
  // A century of simulated time bounds the epoch count far from any integer overflow.
  if (!(*v > 0) || *v > kMaxWorldSeconds) {
    return Status::InvalidInput("--seconds " + text + ": expected a number of seconds in (0, " +
                                FormatDouble(kMaxWorldSeconds) + "]");
  }
  return std::optional<double>(*v);
}

Result<unsigned> WorldThreads(const std::string& text) {
  Result<uint64_t> threads = Integer("--threads", text, 0, 1024);
  if (!threads.ok()) return threads.status();
  if (*threads == 0) return std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(*threads);
}

Result<int> ResumeStoredWorlds(store::LineageStore& store, const std::string& seconds_text,
                               const std::string& threads_text) {
  Result<std::optional<double>> seconds = WorldSeconds(seconds_text);
  if (!seconds.ok()) return seconds.status();
  Result<unsigned> threads = WorldThreads(threads_text);
  if (!threads.ok()) return threads.status();
  Result<std::vector<run::WorldGoal>> goals = run::UnfinishedWorlds(store, *seconds);
  if (!goals.ok()) return goals.status();
  if (goals->empty()) return 0;
  Result<std::unique_ptr<run::WorldEpochRunner>> runner = WorldRunner(*threads, goals->size());
  if (!runner.ok()) return runner.status();
  if (Status st = run::ContinueWorlds(store, *goals, ShowWorldProgress, **runner); !st.ok())
    return st;
  return static_cast<int>(goals->size());
}

void AddWorldCommands(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<WorldOptions>();
  CLI::App* world = app.add_subcommand(
      "world", "Run an open world: clones of a forager that feed, reproduce and die");
  world->add_option("--config", o->config_file, "World config (TOML; default: the built-in world)")
      ->check(NonEmptyPath());
  world->add_option("--db", o->db, "Lineage store file")
      ->check(NonEmptyPath())
      ->capture_default_str();
  world->add_option("--seconds", o->seconds, "Override world.seconds (simulated)")
      ->type_name("SECONDS");
  world->add_option("--seed", o->seed, "Override world.seed")->type_name("INT");
  world
      ->add_option("--seeds", o->seeds,
                   "Run one world per seed, A to B, at once (on every MPI rank under mpirun)")
      ->type_name("A-B");
  world
      ->add_option("--shard", o->shard,
                   "Run only the batch's worlds i with i mod N = I, into a store of its own, "
                   "numbered as in the whole batch; forage merge joins the N shards")
      ->type_name("I/N");
  world
      ->add_option("--threads", o->threads,
                   "Threads (per rank under mpirun): worlds at once, or an island world's "
                   "islands (world.islands; 0: every core); any number gives the same store")
      ->capture_default_str();
  world->callback([o, exit_code] { *exit_code = RunWorld(*o); });

  if (CLI::App* replay = app.get_subcommand("replay")) {
    CLI::App* r_world = replay->add_subcommand(
        "world", "An epoch of a world, rebuilt from its stored state, against the next epoch's");
    r_world->add_option("--epoch", o->epoch, "Epoch (0: from the founders)")
        ->required()
        ->type_name("INT");
    r_world->add_option("--run", o->run, "World run id (default: the newest world)")
        ->type_name("INT");
    r_world
        ->add_option("--threads", o->threads,
                     "Threads that step an island world's islands (0: every core)")
        ->capture_default_str();
    r_world->add_option("--db", o->db, "Lineage store file")
        ->check(NonEmptyPath())
        ->capture_default_str();
    r_world->callback([o, exit_code] { *exit_code = RunReplayWorld(*o); });
  }
}

}  // namespace forage::cli
