// The executions table: how each command that wrote to a store ran (evaluator, ranks,
// threads, hosts, shard, machine, wall time), a row when it starts and one when it ends. The
// one home of such facts: every other table is the same whatever ran it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/sim/evaluator.h"
#include "store/lineage_store.h"
#include "store/sqlite.h"

namespace forage::store {

struct ExecutionStart {
  std::string command;  // evolve, resume, stages, merge
  std::optional<int64_t> experiment_id;
  std::optional<uint32_t> shard_index, shard_count;
  EvaluatorFacts evaluator;
};

// Inserts the start row inside the caller's transaction (experiment_id as given).
Result<int64_t> InsertExecutionStart(Database& db, const ExecutionStart& start);
// The start row in a transaction of its own.
Result<int64_t> StartExecution(LineageStore& store, const ExecutionStart& start);
Status EndExecution(LineageStore& store, int64_t execution, uint64_t evaluations,
                    double wall_seconds, std::string_view outcome);

struct ShardOf {
  uint32_t index = 0, count = 1;
  // How many of `total` items (i = 0 .. total-1) fall to this shard: those with i mod count =
  // index.
  size_t Of(size_t total) const { return total <= index ? 0 : (total - index + count - 1) / count; }
};
// The shard an experiment was evolved as (evolve --shard), if any.
Result<std::optional<ShardOf>> ExperimentShard(LineageStore& store, int64_t experiment_id);

}  // namespace forage::store
