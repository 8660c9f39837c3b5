// Open worlds from start to end (docs/world.md): a world is founded into the store, then
// advanced epoch by epoch, each epoch run from the stored state before it and committed with
// its events, so that a stop, a kill -9 or a crash loses at most the epoch in flight and a
// resume continues the same run, bit for bit.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "engine/world/world.h"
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

// Founds a world of `setup` (its physics resolved) from `seed` (and `rival`, when the config
// founds one) into the store: its experiment, run and epoch 0. Returns the run.
Result<int64_t> FoundStoredWorld(store::LineageStore& store, const WorldSetup& setup,
                                 const std::string& description_text, const WorldSeed& seed,
                                 const WorldSeed& rival = {},
                                 const std::vector<store::PluginUse>& plugins = {});

// Advances a stored world from its last epoch to `target_epochs` (or its extinction).
// Stopped on request between steps: the epoch in flight is dropped (Status::Interrupted).
// `threads` step an island world's islands (any number gives the same world).
Status ContinueWorld(store::LineageStore& store, const store::WorldRecord& world,
                     int64_t target_epochs, const WorldProgressSink& progress,
                     unsigned threads = 1);

// The epochs a world runs to: its config's seconds, or `seconds` when given (which may
// extend a finished world). Fails naming the value when it is not a whole number of epochs.
Result<int64_t> TargetEpochs(const WorldSetup& setup, std::optional<double> seconds);

// Continues every world of the store that has not reached its target; the count touched.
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
