// Where a replayed simulation first parts from the stored one. Replay compares rows column by
// column; when a simulation differs in any column, this names the cause a researcher needs:
// inputs that differ (a food source or direction, from a changed seed or spec), or the
// window of kCheckpointInterval steps in which the trajectories first diverged, found through
// the checkpoint hashes and never reaching past either simulation's end.
#pragma once

#include <cstdint>
#include <string>

#include "store/store_rows.h"

namespace forage::run {

// `rows` gives the simulations table's columns; `replayed` and `stored` are one simulation's
// rows; `settle_steps` is the activation sequence's length, which the stored step counts
// exclude. Returns "" when nothing more can be said.
std::string ExplainSimulationDifference(const store::TableRows& rows, const store::Row& replayed,
                                        const store::Row& stored, uint32_t settle_steps);

}  // namespace forage::run
