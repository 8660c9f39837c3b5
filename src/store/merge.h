// Merging the shards of a job array (`forage evolve --shard I/N`, one store per shard) into
// one store that equals, row for row, the store a single process would have written
// (docs/scale-out.md): every shard of the experiment, once each, finished, of the same
// experiment and build, appended to a store that holds exactly what the shards held before it.
#pragma once

#include <string>
#include <vector>

#include "store/executions.h"
#include "store/lineage_store.h"

namespace forage::store {

struct MergeReport {
  int64_t experiment_id = 0;
  uint32_t shards = 0;
  uint32_t runs = 0;
  uint64_t organisms = 0;
  bool worlds = false;  // the shards were of a world batch (forage world --seeds --shard)
};

// Appends the shards' experiment to `out` in one transaction, or refuses with a message
// naming the shard and what is wrong, leaving `out` as it was. The shards of a world batch
// (`forage world --seeds A-B --shard I/N`) are merged the same way: every shard of the batch,
// once each, every world finished, numbered as the whole batch, the same setup in each.
Result<MergeReport> MergeShards(LineageStore& out, const std::vector<std::string>& shard_paths,
                                const ExecutionStart& execution);

}  // namespace forage::store
