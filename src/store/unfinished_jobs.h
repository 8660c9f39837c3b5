// The simulations an interrupted measurement finished (engine/sim/finished_jobs.h), kept in
// the store's unfinished_jobs table under the organism and the measurement's canonical text,
// until the measurement itself is stored. The one table rows are deleted from: scratch work,
// never sealed, merged or exported.
#pragma once

#include <cstdint>
#include <string>

#include "engine/sim/finished_jobs.h"
#include "store/lineage_store.h"

namespace forage::store {

// What an earlier, interrupted run of the measurement kept (none: empty). A row whose result
// does not decode is left out and counted in `discarded`: it is simulated again.
Result<FinishedJobs> LoadUnfinishedJobs(LineageStore& store, OrganismId organism,
                                        const std::string& measurement);
// Every finished job, in one transaction, replacing what was kept before.
Status KeepUnfinishedJobs(LineageStore& store, OrganismId organism, const std::string& measurement,
                          const FinishedJobs& finished);
// Once the measurement is stored: its kept jobs are no longer needed.
Status ForgetUnfinishedJobs(LineageStore& store, OrganismId organism,
                            const std::string& measurement);

}  // namespace forage::store
