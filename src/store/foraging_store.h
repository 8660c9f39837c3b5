// Foraging maps and profiles in the lineage store: stored once per organism and settings
// (and engine version), queryable with SQL, and redrawn from the store without simulating.
#pragma once

#include <optional>

#include "engine/forage/foraging_map.h"
#include "store/lineage_store.h"

namespace forage::store {

Result<std::optional<ForagingMap>> FindMap(LineageStore& store, int64_t organism,
                                           const MapSettings& settings);
Result<int64_t> SaveMap(LineageStore& store, int64_t organism, const ForagingMap& map);

Result<std::optional<ForagingProfile>> FindProfile(LineageStore& store, int64_t organism,
                                                   const ProfileSettings& settings);
Result<int64_t> SaveProfile(LineageStore& store, int64_t organism, const ForagingProfile& profile);

}  // namespace forage::store
