// What a browser of the store asks (forage serve): short tables, each bounded by a page size,
// so that a store of a million organisms answers every one of them from an index.
#pragma once

#include <cstdint>

#include "engine/evolve/organism_id.h"
#include "store/lineage_store.h"
#include "store/table.h"

namespace forage::store {

// id, name, engine_version, build, runs, generations: every experiment (stages and worlds).
Result<Table> ExperimentsOverview(LineageStore& store);
// id, repeat, seed, seed_organism, generations, last_generation, ended: an experiment's runs.
Result<Table> RunsOfExperiment(LineageStore& store, int64_t experiment);
// id, operator, parent1, parent2, fitness, foods_absorbed, valid: the organisms evaluated in
// one generation of a run, best first, `limit` from `offset`.
Result<Table> GenerationPage(LineageStore& store, int64_t run, int64_t generation, int64_t offset,
                             int64_t limit);
// id, run_id, birth_generation, operator, best_fitness, children: an organism's children (as
// first or second parent), at most `limit`; `children` counts each one's own children through
// their first parent (the line of descent's parent, from its index).
Result<Table> ChildrenOf(LineageStore& store, OrganismId organism, int64_t limit);
// kind, id, settings, result: the maps, profiles, knockout analyses and assays stored of an
// organism.
Result<Table> MeasurementsOf(LineageStore& store, OrganismId organism);
// stored, rows: how much the store holds (the highest organism id; experiments, runs, worlds,
// measurements), each without reading a large table.
Result<Table> StoreCounts(LineageStore& store);

}  // namespace forage::store
