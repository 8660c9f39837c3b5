#include "run/world_stretch.h"

#include "engine/sim/ode_runtime.h"

namespace forage::run {

Result<WorldStretch> ResimulateStretch(store::LineageStore& store, const store::WorldRecord& world,
                                       const WorldSetup& setup, uint64_t first, uint64_t last,
                                       const std::function<void(const World&)>& observer,
                                       const std::function<bool()>& stop) {
  const uint64_t epoch_steps = world.epoch_steps;
  int64_t epoch = static_cast<int64_t>(first / epoch_steps);
  Result<WorldState> state = store::StoredWorldState(store, world.run_id, epoch);
  if (!state.ok()) return state.status();
  WorldStretch stretch;
  // Lineage depth: founders 0, each birth one more than its parent, from the stored births
  // before the stretch and the re-simulated ones in it.
  const auto born = [&stretch](const WorldBirth& b) {
    auto parent = stretch.depth.find(b.parent);
    stretch.depth[b.organism] =
        b.parent == 0 || parent == stretch.depth.end() ? 0 : parent->second + 1;
  };
  if (state->step > 0) {
    Result<WorldEvents> before = store::StoredWorldEvents(store, world.run_id, 0, state->step);
    if (!before.ok()) return before.status();
    for (const WorldBirth& b : before->births) born(b);
  }
  for (const WorldOrganism& org : state->organisms) stretch.depth.emplace(org.id, 0);
  if (state->step == first) {  // the stretch starts at an epoch: its state is what is seen first
    OdeThread thread_data;
    Result<std::unique_ptr<World>> start = World::Build(setup, *state);
    if (!start.ok()) return start.status();
    observer(**start);
  }
  const auto within = [&](uint64_t step) { return step >= first && step <= last; };
  while (state->step < last) {
    if (stop && stop()) {
      stretch.stopped = true;
      break;
    }
    WorldEvents events;
    Result<WorldState> next = RunEpoch(setup, *state, events, &observer, last);
    if (!next.ok()) return next.status();
    for (const WorldBirth& b : events.births) {
      born(b);
      if (within(b.step)) stretch.births.push_back(b);
    }
    for (const WorldDeath& d : events.deaths) {
      if (within(d.step)) stretch.deaths.push_back(d);
    }
    for (const WorldAbsorption& a : events.absorptions) {
      if (within(a.step)) stretch.absorptions.push_back(a);
    }
    // A whole epoch re-simulated is checked against the store.
    if (next->step % epoch_steps == 0) {
      ++epoch;
      Result<WorldState> stored = store::StoredWorldState(store, world.run_id, epoch);
      if (!stored.ok()) return stored.status();
      const std::string difference = FirstDifference(*stored, *next);
      if (!difference.empty()) {
        return Status::InvalidInput("the re-simulated world differs from the store at epoch " +
                                    std::to_string(epoch) + ": " + difference +
                                    "; 'forage replay world --epoch " + std::to_string(epoch - 1) +
                                    "' says more");
      }
      state = std::move(stored);
    } else {
      state = std::move(next);
    }
  }
  return stretch;
}

}  // namespace forage::run
