// Open worlds in the lineage store (docs/world.md): a world is a run whose experiment holds
// a world config. Commit 0 stores its founders and epoch 0's state; commit c >= 1 stores the
// events of steps ((c-1) P, c P] with epoch c's state, in one transaction, sealed like a
// generation, so that a killed world loses at most the epoch it was in.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/world/world.h"
#include "store/executions.h"
#include "store/lineage_store.h"
#include "store/table.h"

namespace forage::store {

struct WorldRecord {
  int64_t run_id = 0;
  int64_t experiment_id = 0;
  std::string config_text;  // the canonical world config (physics included)
  std::string description_text;
  std::optional<int64_t> seed_organism;
  uint64_t seed = 0;
  uint64_t epoch_steps = 0;
  int64_t last_epoch = -1;  // the last epoch whose state is stored
  uint64_t last_step = 0;   // its step
  uint64_t last_population = 0;
  int64_t ended_epoch = -1;  // the last epoch an end names (-1: never ended)
  std::string outcome;       // that end's: completed or extinct
};

// The world's run (numbered `run_id`, which must be free) with its commit 0: the founders'
// births and genomes, and epoch 0's state. `experiment_id` is CreateExperiment's.
Status CreateWorldRun(LineageStore& store, int64_t run_id, int64_t experiment_id, uint64_t seed,
                      std::optional<int64_t> seed_organism, uint64_t epoch_steps, double dt,
                      uint32_t planned_epochs, const WorldEvents& founders,
                      const WorldState& state);

// How many organism ids each world of a batch has to itself (run/world_driver.h).
inline constexpr uint64_t kWorldIdBlock = uint64_t{1} << 32;

// A world to found: its experiment (numbered `experiment_id`: name, canonical config,
// description, plugins) and its run's commit 0 (as CreateWorldRun takes it).
struct WorldFounding {
  int64_t experiment_id = 0, run_id = 0;
  std::string name, config_text, description_text;
  std::vector<PluginUse> plugins;
  uint64_t seed = 0;
  std::optional<int64_t> seed_organism;
  uint64_t epoch_steps = 0;
  double dt = 0;
  uint32_t planned_epochs = 0;
  WorldEvents founders;
  WorldState state;
};

// Founds every world, in order, in one transaction, so that a batch is in the store whole or
// not at all; with `shard`, its execution's start row too (the mark of a world batch's shard,
// which merge reads), naming the first world's experiment.
Status CreateWorlds(LineageStore& store, const std::vector<WorldFounding>& worlds,
                    const ExecutionStart* shard = nullptr);

// The smallest organism id at or above `from` that a run other than `run_id` holds: where a
// world's births must stop (its id block ends there).
Result<std::optional<uint64_t>> FirstIdTakenFrom(LineageStore& store, int64_t run_id,
                                                 uint64_t from);

// Commit `epoch`: the events that led from epoch - 1's state to `state`, the state, and with
// a non-empty `end_outcome` (completed, extinct) the world's end at this epoch.
Status AppendWorldEpoch(LineageStore& store, int64_t run_id, int64_t epoch,
                        const WorldEvents& events, const WorldState& state,
                        const std::string& end_outcome);

// Every world of the store, by run id (none in stores older than version 11).
Result<std::vector<WorldRecord>> Worlds(LineageStore& store);
Result<WorldRecord> FindWorld(LineageStore& store, int64_t run_id);

// Epoch `epoch`'s stored state, decoded and checked against its hash, its organisms' genomes
// read from the store.
Result<WorldState> StoredWorldState(LineageStore& store, int64_t run_id, int64_t epoch);

// The world's setup as stored: its config (physics resolved) and description.
Result<WorldSetup> StoredWorldSetup(const WorldRecord& world, const std::string& store_path);

struct CensusRow {
  uint64_t step = 0;
  double seconds = 0;
  uint64_t population = 0;
  double energy = 0;
  uint64_t births = 0, deaths = 0, absorptions = 0, items = 0;
};
Result<std::vector<CensusRow>> WorldCensusRows(LineageStore& store, int64_t run_id);

// Organisms alive at each census by founding group (0: the population's, 1: the rival's),
// worked out from the stored births and deaths alone: each organism belongs to its founder's
// line, followed through parent1 within the world, and founders are in id order, the
// population's first (population.founders of them). The census itself counts the living;
// this counts the event log, so the two agree only when the log is whole.
struct LineageCensusRow {
  uint64_t step = 0;
  double seconds = 0;
  std::array<uint64_t, 2> alive{};
};
Result<std::vector<LineageCensusRow>> WorldLineageCensus(LineageStore& store,
                                                         const WorldRecord& world);

// A world's census as history --world and the server's world page show it: every census row
// and, in a world with a rival, each line's living (`lines`, row for row) and the rival's share.
struct WorldCensusView {
  WorldConfig config;
  std::vector<CensusRow> rows;
  std::vector<LineageCensusRow> lines;  // empty without a rival
  bool has_rival() const { return config.rival_founders > 0; }
  // seconds, population, energy, births, deaths, absorptions, items, and with a rival
  // population_line, rival_line, rival_share (empty when nobody lives).
  Table ToTable() const;
};
Result<WorldCensusView> ReadWorldCensus(LineageStore& store, const WorldRecord& world);

// The stored events of steps [from, to] of a world, in step order: what a viewer shows.
Result<WorldEvents> StoredWorldEvents(LineageStore& store, int64_t run_id, uint64_t from,
                                      uint64_t to);

}  // namespace forage::store
