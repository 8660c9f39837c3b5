// Foraging maps and profiles in the lineage store: stored once per organism, settings,
// context (the experiment's physics and description, ContextHash) and engine version,
// queryable with SQL, and redrawn from the store without simulating. Rows stored before
// contexts were recorded count as computed under the built-in defaults.
#pragma once

#include <optional>

#include "engine/forage/foraging_map.h"
#include "engine/forage/knockout.h"
#include "engine/forage/steering_assay.h"
#include "store/lineage_store.h"

namespace forage::store {

Result<std::optional<ForagingMap>> FindMap(LineageStore& store, const OrganismContext& organism,
                                           const MapSettings& settings);
// The new map's id, or nothing when an older row under other defaults holds its settings
// (it cannot be replaced in an append-only store; the map is then shown but not stored).
Result<std::optional<int64_t>> SaveMap(LineageStore& store, const OrganismContext& organism,
                                       const ForagingMap& map);

Result<std::optional<ForagingProfile>> FindProfile(LineageStore& store,
                                                   const OrganismContext& organism,
                                                   const ProfileSettings& settings);
Result<std::optional<int64_t>> SaveProfile(LineageStore& store, const OrganismContext& organism,
                                           const ForagingProfile& profile);

// A knockout analysis on `food_seed`, under the organism's context and this engine version.
Result<std::optional<KnockoutReport>> FindKnockouts(LineageStore& store,
                                                    const OrganismContext& organism,
                                                    uint64_t food_seed);
Result<int64_t> SaveKnockouts(LineageStore& store, const OrganismContext& organism,
                              uint64_t food_seed, const KnockoutReport& report);

// A steering assay under the organism's context, this engine version and `protocol`
// (AssaySettings::ProtocolText): the report as stored, JSON and all.
struct StoredAssay {
  AssayReport report;
  std::string json;
};
Result<std::optional<StoredAssay>> FindAssay(LineageStore& store, const OrganismContext& organism,
                                             const std::string& protocol);
Result<int64_t> SaveAssay(LineageStore& store, const OrganismContext& organism,
                          const std::string& protocol, const AssayReport& report,
                          const std::string& json);

}  // namespace forage::store
