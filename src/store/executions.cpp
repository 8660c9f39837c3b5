#include "store/executions.h"

#include <ctime>

#include "engine/sim/build_fingerprint.h"
#include "store/store_access.h"

namespace forage::store {
namespace {

std::string JsonText(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Hosts(const std::vector<std::string>& hosts) {
  std::string out = "[";
  for (size_t i = 0; i < hosts.size(); ++i) out += (i == 0 ? "" : ", ") + JsonText(hosts[i]);
  return out + "]";
}

std::string Machine() {
  std::string cpu, glibc;
  for (const FingerprintField& f : ThisBuild()) {
    if (f.name == "cpu") cpu = f.value;
    if (f.name == "glibc") glibc = f.value;
  }
  return "cpu " + cpu + "; glibc " + glibc;
}

std::string NowUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

Result<int64_t> InsertExecutionStart(Database& db, const ExecutionStart& start) {
  Result<int64_t> next = db.QueryInt("SELECT COALESCE(MAX(id), 0) + 1 FROM executions");
  if (!next.ok()) return next.status();
  Result<Statement> s = db.Prepare(
      "INSERT INTO executions (id, execution, event, command, experiment_id, shard_index, "
      "shard_count, evaluator, ranks, threads, hosts, machine, at) "
      "VALUES (?, ?, 'start', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!s.ok()) return s.status();
  std::optional<int64_t> index, count;
  if (start.shard_index) index = int64_t{*start.shard_index};
  if (start.shard_count) count = int64_t{*start.shard_count};
  s->Bind(1, *next)
      .Bind(2, *next)
      .Bind(3, start.command)
      .BindOptional(4, start.experiment_id)
      .BindOptional(5, index)
      .BindOptional(6, count)
      .Bind(7, start.evaluator.name)
      .Bind(8, int64_t{start.evaluator.ranks})
      .Bind(9, int64_t{start.evaluator.threads})
      .Bind(10, Hosts(start.evaluator.hosts))
      .Bind(11, Machine())
      .Bind(12, NowUtc());
  if (Status st = s->Run(); !st.ok()) return st;
  return *next;
}

Result<int64_t> StartExecution(LineageStore& store, const ExecutionStart& start) {
  Database& db = StoreAccess::Db(store);
  Result<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  Result<int64_t> id = InsertExecutionStart(db, start);
  if (!id.ok()) return id.status();
  if (Status s = txn->Commit(); !s.ok()) return s;
  return id;
}

Status EndExecution(LineageStore& store, int64_t execution, uint64_t evaluations,
                    double wall_seconds, std::string_view outcome) {
  Database& db = StoreAccess::Db(store);
  Result<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  Result<Statement> s = db.Prepare(
      "INSERT INTO executions (execution, event, command, experiment_id, shard_index, "
      "shard_count, evaluator, ranks, threads, hosts, machine, at, evaluations, wall_seconds, "
      "outcome) SELECT id, 'end', command, experiment_id, shard_index, shard_count, evaluator, "
      "ranks, threads, hosts, machine, ?, ?, ?, ? FROM executions WHERE id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, NowUtc())
      .Bind(2, static_cast<int64_t>(evaluations))
      .Bind(3, wall_seconds)
      .Bind(4, std::string(outcome))
      .Bind(5, execution);
  if (Status st = s->Run(); !st.ok()) return st;
  return txn->Commit();
}

Result<std::optional<ShardOf>> ExperimentShard(LineageStore& store, int64_t experiment_id) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT shard_index, shard_count FROM executions WHERE experiment_id = ? AND event = "
      "'start' AND shard_count IS NOT NULL ORDER BY id LIMIT 1");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment_id);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<ShardOf>();
  return std::optional<ShardOf>(
      ShardOf{static_cast<uint32_t>(s->Int(0)), static_cast<uint32_t>(s->Int(1))});
}

}  // namespace forage::store
