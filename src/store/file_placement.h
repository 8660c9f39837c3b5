// Files forage makes whole under a temporary name and then puts in place (a new store, a
// migration's backup, a merge's output), so that a kill never leaves half of one at the name
// a user reads.
#pragma once

#include <string>

#include "engine/util/status.h"

namespace forage::store {

// Removes what a killed forage left at one of its own temporary paths, with its -wal, -shm and
// -journal (call with the writer lock held, so that no live forage is using it); anything but
// a plain file there is refused.
Status RemoveLeftover(const std::string& temporary);

// Puts the finished file at `path` without replacing anything that appeared there meanwhile;
// the finished file is gone afterwards either way.
Status PlaceWithoutReplacing(const std::string& finished, const std::string& path);

}  // namespace forage::store
