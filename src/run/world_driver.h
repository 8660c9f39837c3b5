// Open worlds from start to end (docs/world.md): a world is founded into the store, then
// advanced epoch by epoch, each epoch run from the stored state before it and committed with
// its events, so that a stop, a kill -9 or a crash loses at most the epoch in flight and a
// resume continues the same run, bit for bit.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "engine/world/world.h"
#include "run/world_epoch_runner.h"
#include "store/world_store.h"

namespace forage::run {

struct WorldProgress {
  int64_t run_id = 0;
  int64_t epoch = 0, epochs = 0;  // the epoch just stored, of how many
  double seconds = 0;             // simulated
  uint64_t population = 0, items = 0;
  double wall_seconds = 0;  // for this epoch
};
using WorldProgressSink = std::function<void(const WorldProgress&)>;

// The organism ids each world of a batch numbers its births from: world i of a batch founds
// at the store's next id + i x kWorldIdBlock, so that worlds run at once, in any order, on
// any rank, number exactly as one after another would. Births that would reach the next
// block (4.3 billion of them) stop the world with an error instead. The store's constant:
// merge checks shards against it.
inline constexpr uint64_t kWorldIdBlock = store::kWorldIdBlock;
inline constexpr size_t kMaxWorldBatch = 1000;  // keeps every id far below 2^53 (JSON, Python)

// Founds a world of `setup` (its physics resolved) from `seed` (and `rival`, when the config
// founds one) into the store: its experiment, run and epoch 0. Returns the run.
Result<int64_t> FoundStoredWorld(store::LineageStore& store, const WorldSetup& setup,
                                 const std::string& description_text, const WorldSeed& seed,
                                 const WorldSeed& rival = {},
                                 const std::vector<store::PluginUse>& plugins = {});

// Founds one world of `setup` per seed of `seeds` (world.seed replaced) as one batch, in one
// transaction: world i's experiment and run are the store's next + i, its ids its block above.
// A batch of one is numbered as FoundStoredWorld numbers a world. With `shard` I/N, only the
// worlds i with i mod N = I, numbered as in the whole batch, so that `forage merge` of the N
// shards is the whole batch's store (the store is marked a shard). Returns the runs in order.
Result<std::vector<int64_t>> FoundStoredWorlds(store::LineageStore& store, const WorldSetup& setup,
                                               const std::string& description_text,
                                               const WorldSeed& seed, const WorldSeed& rival,
                                               const std::vector<store::PluginUse>& plugins,
                                               const std::vector<uint64_t>& seeds,
                                               std::optional<store::ShardOf> shard = std::nullopt);

// A stored world and the epoch it is to reach.
struct WorldGoal {
  store::WorldRecord world;
  int64_t target_epochs = 0;
};

// Advances every world of `goals` from its last epoch to its target (or its extinction),
// epochs of different worlds at once on `runner`, each world's in order and each from the
// state read back from the store. Stopped on request between steps: the epochs in flight are
// dropped (Status::Interrupted). Which world's epoch is stored first changes no stored row.
Status ContinueWorlds(store::LineageStore& store, const std::vector<WorldGoal>& goals,
                      const WorldProgressSink& progress, WorldEpochRunner& runner);

// One world, its islands (world.islands) stepped on `threads` threads (any number gives the
// same world).
Status ContinueWorld(store::LineageStore& store, const store::WorldRecord& world,
                     int64_t target_epochs, const WorldProgressSink& progress,
                     unsigned threads = 1);

// The epochs a world runs to: its config's seconds, or `seconds` when given (which may
// extend a finished world). Fails naming the value when it is not a whole number of epochs.
Result<int64_t> TargetEpochs(const WorldSetup& setup, std::optional<double> seconds);

// Every world of the store that has not reached its target: its config's seconds, or
// `seconds` when given. Extinct worlds are finished.
Result<std::vector<WorldGoal>> UnfinishedWorlds(store::LineageStore& store,
                                                std::optional<double> seconds);

// Continues every unfinished world of the store on this process's threads (LocalRunnerFor);
// the count touched.
Result<int> ResumeWorlds(store::LineageStore& store, std::optional<double> seconds,
                         const WorldProgressSink& progress, unsigned threads = 1);

// Re-simulates epoch `epoch` of a world from its stored state and compares what it reaches
// with epoch + 1's stored state, and what happened with the stored events. With
// `check_store`, the world's epochs (their rows against their states) and seal chain are
// checked too, so an altered seal or epoch row is never called identical (verify, which
// checks them once itself, replays without).
struct WorldReplayReport {
  bool identical = false;
  std::string difference;  // the first difference, when not identical
  uint64_t steps = 0;
  uint64_t births = 0, deaths = 0, absorptions = 0, appearances = 0;
};
Result<WorldReplayReport> ReplayWorldEpoch(store::LineageStore& store, int64_t run_id,
                                           int64_t epoch, bool check_store = true,
                                           unsigned threads = 1);

}  // namespace forage::run
