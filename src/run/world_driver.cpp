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

Result<int64_t> FoundStoredWorld(store::LineageStore& store, const WorldSetup& setup,
                                 const std::string& description_text, const WorldSeed& seed,
                                 const WorldSeed& rival,
                                 const std::vector<store::PluginUse>& plugins) {
  Result<OrganismId> first = store.NextOrganismId();
  if (!first.ok()) return first.status();
  Result<int64_t> run = store.NextRunId();
  if (!run.ok()) return run.status();
  WorldEvents founders;
  Result<WorldState> state = FoundWorld(setup, seed, rival, first->value(), founders);
  if (!state.ok()) return state.status();
  const WorldConfig& c = setup.config;
  Result<int64_t> experiment =
      store.CreateExperiment(c.name, CanonicalWorldText(c), description_text, plugins);
  if (!experiment.ok()) return experiment.status();
  const auto epochs = static_cast<uint32_t>(c.steps() / c.epoch_steps());
  const std::optional<int64_t> seed_organism =
      seed.organism != 0 ? std::optional<int64_t>(static_cast<int64_t>(seed.organism))
                         : std::nullopt;
  if (Status s = store::CreateWorldRun(store, *run, *experiment, c.seed, seed_organism,
                                       c.epoch_steps(), c.physics.dt, epochs, founders, *state);
      !s.ok())
    return s;
  return *run;
}

Result<int64_t> TargetEpochs(const WorldSetup& setup, std::optional<double> seconds) {
  WorldConfig c = setup.config;
  if (seconds) {
    c.seconds = *seconds;
    if (Status s = ValidateWorldConfig(c); !s.ok()) return s.WithContext("--seconds");
  }
  return static_cast<int64_t>(c.steps() / c.epoch_steps());
}

Status ContinueWorld(store::LineageStore& store, const store::WorldRecord& world,
                     int64_t target_epochs, const WorldProgressSink& progress, unsigned threads) {
  // A world of a plugin's sensors or controller simulates only with that same plugin.
  if (Status s = RequirePlugins(store, world.experiment_id); !s.ok()) return s;
  Result<WorldSetup> setup = store::StoredWorldSetup(world, store.path());
  if (!setup.ok()) return setup.status();
  setup->threads = threads;
  Result<WorldState> state = store::StoredWorldState(store, world.run_id, world.last_epoch);
  if (!state.ok()) return state.status();
  // Births continue the store's organism ids: refuse when something else took them since.
  Result<OrganismId> next_id = store.NextOrganismId();
  if (!next_id.ok()) return next_id.status();
  if (next_id->value() > state->next_organism) {
    return Status::InvalidInput(
        store.path() + ": world " + std::to_string(world.run_id) +
        " cannot continue: its next organism id " + std::to_string(state->next_organism) +
        " was taken by another run written since (the store's next is " + next_id->text() + ")");
  }
  for (int64_t epoch = world.last_epoch; epoch < target_epochs; ++epoch) {
    if (StopRequested()) return Status::Interrupted("stopped between epochs");
    const auto start = std::chrono::steady_clock::now();
    WorldEvents events;
    Result<WorldState> next = RunEpoch(*setup, *state, events);
    if (!next.ok()) return next.status();
    const bool extinct = next->organisms.empty();
    const std::string end = extinct ? "extinct" : (epoch + 1 == target_epochs ? "completed" : "");
    if (Status s = store::AppendWorldEpoch(store, world.run_id, epoch + 1, events, *next, end);
        !s.ok())
      return s;
    if (progress) {
      WorldProgress p;
      p.run_id = world.run_id;
      p.epoch = epoch + 1;
      p.epochs = target_epochs;
      p.seconds = static_cast<double>(next->step) * setup->config.physics.dt;
      p.population = next->organisms.size();
      p.items = next->items.size();
      p.wall_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress(p);
    }
    if (extinct) break;
    // The next epoch starts from the state read back from the store, exactly as a resume
    // does, so an uninterrupted world and a resumed one are the same by construction.
    state = store::StoredWorldState(store, world.run_id, epoch + 1);
    if (!state.ok()) return state.status();
  }
  return Status::Ok();
}

Result<int> ResumeWorlds(store::LineageStore& store, std::optional<double> seconds,
                         const WorldProgressSink& progress, unsigned threads) {
  Result<std::vector<store::WorldRecord>> worlds = store::Worlds(store);
  if (!worlds.ok()) return worlds.status();
  int touched = 0;
  for (const store::WorldRecord& w : *worlds) {
    if (w.outcome == "extinct" && w.ended_epoch == w.last_epoch) continue;
    Result<WorldSetup> setup = store::StoredWorldSetup(w, store.path());
    if (!setup.ok()) return setup.status();
    Result<int64_t> target = TargetEpochs(*setup, seconds);
    if (!target.ok()) return target.status();
    if (w.last_epoch >= *target) continue;
    if (Status s = ContinueWorld(store, w, *target, progress, threads); !s.ok()) return s;
    ++touched;
  }
  return touched;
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
