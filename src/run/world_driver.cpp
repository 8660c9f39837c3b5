#include "run/world_driver.h"

#include "store/integrity.h"

#include <bit>
#include <chrono>
#include <cmath>

#include "engine/util/number_format.h"
#include "engine/util/stop_request.h"
#include "run/plugin_loader.h"

namespace forage::run {
namespace {

bool Same(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

// The first event of `replayed` that the store does not hold as it is, or "".
std::string EventDifference(const WorldEvents& stored, const WorldEvents& replayed) {
  auto count = [](const char* what, size_t a, size_t b) -> std::string {
    return a == b ? ""
                  : std::string(what) + ": " + std::to_string(a) + " stored, " + std::to_string(b) +
                        " replayed";
  };
  for (const std::string& d :
       {count("births", stored.births.size(), replayed.births.size()),
        count("deaths", stored.deaths.size(), replayed.deaths.size()),
        count("absorptions", stored.absorptions.size(), replayed.absorptions.size()),
        count("food items", stored.appearances.size(), replayed.appearances.size())}) {
    if (!d.empty()) return d;
  }
  for (size_t i = 0; i < stored.births.size(); ++i) {
    const WorldBirth &a = stored.births[i], &b = replayed.births[i];
    if (a.organism != b.organism || a.step != b.step || !Same(a.place.x, b.place.x) ||
        !Same(a.place.y, b.place.y) || !Same(a.place.heading, b.place.heading) ||
        !Same(a.energy, b.energy))
      return "the birth of organism " + std::to_string(a.organism) + " at step " +
             std::to_string(a.step);
  }
  for (size_t i = 0; i < stored.deaths.size(); ++i) {
    const WorldDeath &a = stored.deaths[i], &b = replayed.deaths[i];
    if (a.organism != b.organism || a.step != b.step || a.cause != b.cause ||
        !Same(a.energy, b.energy) || a.age_steps != b.age_steps)
      return "the death of organism " + std::to_string(a.organism) + " at step " +
             std::to_string(a.step) + " (" + a.cause + " stored, organism " +
             std::to_string(b.organism) + " " + b.cause + " at step " + std::to_string(b.step) +
             " replayed)";
  }
  for (size_t i = 0; i < stored.absorptions.size(); ++i) {
    const WorldAbsorption &a = stored.absorptions[i], &b = replayed.absorptions[i];
    if (a.item != b.item || a.organism != b.organism || a.step != b.step ||
        !Same(a.energy_after, b.energy_after))
      return "the absorption of food item " + std::to_string(a.item) + " at step " +
             std::to_string(a.step);
  }
  for (size_t i = 0; i < stored.appearances.size(); ++i) {
    // The table holds no patch number: the epoch's state carries it.
    const WorldItem &a = stored.appearances[i], &b = replayed.appearances[i];
    if (a.id != b.id || !Same(a.x, b.x) || !Same(a.y, b.y) || a.appeared_step != b.appeared_step)
      return "food item " + std::to_string(stored.appearances[i].id);
  }
  return "";
}

}  // namespace

Result<std::vector<int64_t>> FoundStoredWorlds(store::LineageStore& store, const WorldSetup& setup,
                                               const std::string& description_text,
                                               const WorldSeed& seed, const WorldSeed& rival,
                                               const std::vector<store::PluginUse>& plugins,
                                               const std::vector<uint64_t>& seeds,
                                               std::optional<store::ShardOf> shard) {
  if (seeds.empty() || seeds.size() > kMaxWorldBatch) {
    return Status::InvalidInput("a batch holds 1 to " + std::to_string(kMaxWorldBatch) +
                                " worlds, not " + std::to_string(seeds.size()));
  }
  if (shard && (shard->count == 0 || shard->index >= shard->count || shard->count > seeds.size())) {
    return Status::InvalidInput("--shard " + std::to_string(shard->index) + "/" +
                                std::to_string(shard->count) + ": a batch of " +
                                std::to_string(seeds.size()) +
                                " world(s) has at most that many shards (each shard runs a world)");
  }
  Result<OrganismId> first = store.NextOrganismId();
  if (!first.ok()) return first.status();
  Result<int64_t> run = store.NextRunId();
  if (!run.ok()) return run.status();
  Result<int64_t> first_experiment = store.NextExperimentId();
  if (!first_experiment.ok()) return first_experiment.status();
  std::vector<store::WorldFounding> worlds;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (shard && i % shard->count != shard->index) continue;
    WorldSetup one = setup;
    one.config.seed = seeds[i];
    store::WorldFounding w;
    Result<WorldState> state =
        FoundWorld(one, seed, rival, first->value() + i * kWorldIdBlock, w.founders);
    if (!state.ok()) return state.status().WithContext("world seed " + std::to_string(seeds[i]));
    const WorldConfig& c = one.config;
    w.experiment_id = *first_experiment + static_cast<int64_t>(i);
    w.run_id = *run + static_cast<int64_t>(i);
    w.name = c.name;
    w.config_text = CanonicalWorldText(c);
    w.description_text = description_text;
    w.plugins = plugins;
    w.seed = c.seed;
    if (seed.organism != 0) w.seed_organism = static_cast<int64_t>(seed.organism);
    w.epoch_steps = c.epoch_steps();
    w.dt = c.physics.dt;
    w.planned_epochs = static_cast<uint32_t>(c.steps() / c.epoch_steps());
    w.state = std::move(state).value();
    worlds.push_back(std::move(w));
  }
  store::ExecutionStart marker;
  marker.command = "world";
  if (shard) {
    marker.shard_index = shard->index;
    marker.shard_count = shard->count;
  }
  if (Status s = store::CreateWorlds(store, worlds, shard ? &marker : nullptr); !s.ok()) return s;
  std::vector<int64_t> runs;
  for (const store::WorldFounding& w : worlds) runs.push_back(w.run_id);
  return runs;
}

Result<int64_t> FoundStoredWorld(store::LineageStore& store, const WorldSetup& setup,
                                 const std::string& description_text, const WorldSeed& seed,
                                 const WorldSeed& rival,
                                 const std::vector<store::PluginUse>& plugins) {
  Result<std::vector<int64_t>> runs =
      FoundStoredWorlds(store, setup, description_text, seed, rival, plugins, {setup.config.seed});
  if (!runs.ok()) return runs.status();
  return runs->front();
}

Result<int64_t> TargetEpochs(const WorldSetup& setup, std::optional<double> seconds) {
  WorldConfig c = setup.config;
  if (seconds) {
    c.seconds = *seconds;
    if (Status s = ValidateWorldConfig(c); !s.ok()) return s.WithContext("--seconds");
  }
  return static_cast<int64_t>(c.steps() / c.epoch_steps());
}

namespace {

// A world on its way to its goal.
struct Going {
  const WorldGoal* goal = nullptr;
  double dt = 0;
  WorldState state;  // the last stored epoch's
  int64_t epoch = 0;
  std::optional<uint64_t> id_limit;  // the first id another run holds above its next
  bool in_flight = false, done = false;
  std::chrono::steady_clock::time_point submitted;
};

// A world about to go on: its last stored state, and where its ids must stop.
Result<Going> SetOut(store::LineageStore& store, const WorldGoal& goal) {
  const store::WorldRecord& world = goal.world;
  // A world of a plugin's sensors or controller simulates only with that same plugin.
  if (Status s = RequirePlugins(store, world.experiment_id); !s.ok()) return s;
  Result<WorldSetup> setup = store::StoredWorldSetup(world, store.path());
  if (!setup.ok()) return setup.status();
  Going g;
  g.goal = &goal;
  g.dt = setup->config.physics.dt;
  g.epoch = world.last_epoch;
  g.done = world.last_epoch >= goal.target_epochs;
  if (g.done) return g;  // nothing to run: its state is not needed
  Result<WorldState> state = store::StoredWorldState(store, world.run_id, world.last_epoch);
  if (!state.ok()) return state.status();
  g.state = std::move(state).value();
  // Births continue the world's own block of ids: refuse when something else took its next.
  Result<std::optional<uint64_t>> limit =
      store::FirstIdTakenFrom(store, world.run_id, g.state.next_organism);
  if (!limit.ok()) return limit.status();
  g.id_limit = *limit;
  if (g.id_limit && *g.id_limit == g.state.next_organism) {
    return Status::InvalidInput(store.path() + ": world " + std::to_string(world.run_id) +
                                " cannot continue: its next organism id " +
                                std::to_string(g.state.next_organism) +
                                " was taken by another run written since");
  }
  return g;
}

// Stores the epoch a runner brought back; whether the world goes on.
Status Store(store::LineageStore& store, Going& g, const WorldEpochDone& d,
             const WorldProgressSink& progress) {
  const store::WorldRecord& world = g.goal->world;
  const int64_t epoch = g.epoch + 1;
  if (!d.status.ok())
    return d.status.WithContext("world " + std::to_string(world.run_id) + ", epoch " +
                                std::to_string(epoch));
  const WorldState& next = d.outcome.reached;
  if (g.id_limit && next.next_organism > *g.id_limit) {
    return Status::InvalidInput(
        store.path() + ": world " + std::to_string(world.run_id) + "'s births in epoch " +
        std::to_string(epoch) + " reach organism id " + std::to_string(*g.id_limit) +
        ", which another run holds: its block of ids ends there; nothing of the epoch was "
        "stored");
  }
  const bool extinct = next.organisms.empty();
  const bool last = epoch == g.goal->target_epochs;
  const std::string end = extinct ? "extinct" : (last ? "completed" : "");
  if (Status s = store::AppendWorldEpoch(store, world.run_id, epoch, d.outcome.events, next, end);
      !s.ok())
    return s;
  if (progress) {
    WorldProgress p;
    p.run_id = world.run_id;
    p.epoch = epoch;
    p.epochs = g.goal->target_epochs;
    p.seconds = static_cast<double>(next.step) * g.dt;
    p.population = next.organisms.size();
    p.items = next.items.size();
    p.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - g.submitted).count();
    progress(p);
  }
  g.epoch = epoch;
  g.in_flight = false;
  g.done = extinct || last;
  if (g.done) return Status::Ok();
  // The next epoch starts from the state read back from the store, exactly as a resume
  // does, so an uninterrupted world and a resumed one are the same by construction.
  Result<WorldState> state = store::StoredWorldState(store, world.run_id, epoch);
  if (!state.ok()) return state.status();
  g.state = std::move(state).value();
  return Status::Ok();
}

}  // namespace

Status ContinueWorlds(store::LineageStore& store, const std::vector<WorldGoal>& goals,
                      const WorldProgressSink& progress, WorldEpochRunner& runner) {
  std::vector<Going> worlds;
  for (const WorldGoal& goal : goals) {
    Result<Going> g = SetOut(store, goal);
    if (!g.ok()) return g.status();
    worlds.push_back(std::move(g).value());
  }
  for (;;) {
    if (StopRequested()) return Status::Interrupted("stopped between epochs");
    size_t in_flight = 0;
    for (const Going& g : worlds) in_flight += g.in_flight ? 1 : 0;
    // Worlds in order, one epoch each in flight, as many as the runner runs at once.
    for (size_t i = 0; i < worlds.size() && in_flight < runner.Capacity(); ++i) {
      Going& g = worlds[i];
      if (g.done || g.in_flight) continue;
      WorldEpochJob job{g.goal->world.config_text, g.goal->world.description_text, g.state};
      g.submitted = std::chrono::steady_clock::now();
      if (Status s = runner.Submit(i, std::move(job)); !s.ok()) return s;
      g.in_flight = true;
      ++in_flight;
    }
    if (in_flight == 0) return Status::Ok();
    Result<WorldEpochDone> done = runner.Next();
    if (!done.ok()) return done.status();
    if (done->tag >= worlds.size() || !worlds[done->tag].in_flight)
      return Status::Internal("an epoch came back for no world in flight");
    if (Status s = Store(store, worlds[done->tag], *done, progress); !s.ok()) return s;
  }
}

Status ContinueWorld(store::LineageStore& store, const store::WorldRecord& world,
                     int64_t target_epochs, const WorldProgressSink& progress, unsigned threads) {
  LocalWorldRunner runner(1, threads);
  return ContinueWorlds(store, {WorldGoal{world, target_epochs}}, progress, runner);
}

Result<std::vector<WorldGoal>> UnfinishedWorlds(store::LineageStore& store,
                                                std::optional<double> seconds) {
  Result<std::vector<store::WorldRecord>> worlds = store::Worlds(store);
  if (!worlds.ok()) return worlds.status();
  std::vector<WorldGoal> goals;
  for (const store::WorldRecord& w : *worlds) {
    if (w.outcome == "extinct" && w.ended_epoch == w.last_epoch) continue;
    Result<WorldSetup> setup = store::StoredWorldSetup(w, store.path());
    if (!setup.ok()) return setup.status();
    Result<int64_t> target = TargetEpochs(*setup, seconds);
    if (!target.ok()) return target.status();
    if (w.last_epoch >= *target) continue;
    goals.push_back({w, *target});
  }
  return goals;
}

Result<int> ResumeWorlds(store::LineageStore& store, std::optional<double> seconds,
                         const WorldProgressSink& progress, unsigned threads) {
  Result<std::vector<WorldGoal>> goals = UnfinishedWorlds(store, seconds);
  if (!goals.ok()) return goals.status();
  if (goals->empty()) return 0;
  std::unique_ptr<LocalWorldRunner> runner = LocalRunnerFor(threads, goals->size());
  if (Status s = ContinueWorlds(store, *goals, progress, *runner); !s.ok()) return s;
  return static_cast<int>(goals->size());
}

Result<WorldReplayReport> ReplayWorldEpoch(store::LineageStore& store, int64_t run_id,
                                           int64_t epoch, bool check_store, unsigned threads) {
  Result<store::WorldRecord> world = store::FindWorld(store, run_id);
  if (!world.ok()) return world.status();
  if (epoch < 0 || epoch >= world->last_epoch) {
    return Status::InvalidInput(
        "--epoch " + std::to_string(epoch) + ": world " + std::to_string(run_id) +
        " can replay epochs 0 to " + std::to_string(world->last_epoch - 1) +
        " (each against the state of the epoch after it; " + std::to_string(world->last_epoch + 1) +
        " epoch states are stored)");
  }
  if (Status s = RequirePlugins(store, world->experiment_id); !s.ok()) return s;
  Result<WorldSetup> setup = store::StoredWorldSetup(*world, store.path());
  if (!setup.ok()) return setup.status();
  setup->threads = threads;
  Result<WorldState> start = store::StoredWorldState(store, run_id, epoch);
  if (!start.ok()) return start.status();
  Result<WorldState> expected = store::StoredWorldState(store, run_id, epoch + 1);
  if (!expected.ok()) return expected.status();
  WorldEvents replayed;
  Result<WorldState> reached = RunEpoch(*setup, *start, replayed);
  if (!reached.ok()) return reached.status();
  Result<WorldEvents> stored =
      store::StoredWorldEvents(store, run_id, start->step + 1, expected->step);
  if (!stored.ok()) return stored.status();
  WorldReplayReport report;
  report.steps = reached->step - start->step;
  report.births = replayed.births.size();
  report.deaths = replayed.deaths.size();
  report.absorptions = replayed.absorptions.size();
  report.appearances = replayed.appearances.size();
  report.difference = EventDifference(*stored, replayed);
  if (report.difference.empty()) {
    const std::string state = FirstDifference(*expected, *reached);
    if (!state.empty())
      report.difference = "epoch " + std::to_string(epoch + 1) + "'s state: " + state;
  }
  if (report.difference.empty() && check_store) {
    size_t problems = 0;
    std::string first;
    for (const store::StoreCheck& c : store::CheckWorld(store, *world)) {
      problems += c.problems.size();
      if (first.empty() && !c.problems.empty()) first = c.problems.front();
    }
    if (problems > 0)
      report.difference = "the re-simulated epoch matches, but the store fails " +
                          std::to_string(problems) + " check(s) of this world: " + first +
                          " ('forage verify' lists them)";
  }
  report.identical = report.difference.empty();
  return report;
}

}  // namespace forage::run
