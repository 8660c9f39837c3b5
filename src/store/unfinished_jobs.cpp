#include "store/unfinished_jobs.h"

#include "store/store_access.h"

#include "engine/sim/evaluation_codec.h"
#include "engine/util/hex.h"

namespace forage::store {
namespace {

// A kept result ends with a digest of its job's hash and its own bytes: a row damaged or
// edited since is noticed, and its job simulated again.
constexpr size_t kDigestSize = 32;

std::string Digest(const std::string& job_hash, std::string_view bytes) {
  return Xxh128Hex(job_hash + "\n" + std::string(bytes));
}

}  // namespace

Result<FinishedJobs> LoadUnfinishedJobs(LineageStore& store, OrganismId organism,
                                        const std::string& measurement) {
  FinishedJobs finished;
  Result<Statement> q = StoreAccess::Db(store).Prepare(
      "SELECT job, job_hash, result FROM unfinished_jobs WHERE organism_id = ? AND "
      "measurement = ? ORDER BY job");
  if (!q.ok()) return q.status();
  q->Bind(1, organism).Bind(2, measurement);
  for (;;) {
    Result<bool> row = q->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    const std::string job_hash = q->Text(1), blob = q->Blob(2);
    const std::string_view bytes = std::string_view(blob).substr(
        0, blob.size() >= kDigestSize ? blob.size() - kDigestSize : 0);
    const bool intact = blob.size() >= kDigestSize &&
                        blob.compare(bytes.size(), kDigestSize, Digest(job_hash, bytes)) == 0;
    Result<EvaluationResult> result =
        intact ? DecodeResult(bytes) : Result<EvaluationResult>(Status::InvalidInput("damaged"));
    if (!result.ok() || q->Int(0) < 0) {
      ++finished.discarded;
      continue;
    }
    finished.jobs[static_cast<size_t>(q->Int(0))] =
        FinishedJob{job_hash, std::move(result).value()};
  }
  return finished;
}

Status KeepUnfinishedJobs(LineageStore& store, OrganismId organism, const std::string& measurement,
                          const FinishedJobs& finished) {
  Database& db = StoreAccess::Db(store);
  Result<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  if (Status s = ForgetUnfinishedJobs(store, organism, measurement); !s.ok()) return s;
  Result<Statement> insert = db.Prepare(
      "INSERT INTO unfinished_jobs (organism_id, measurement, job, job_hash, result) "
      "VALUES (?,?,?,?,?)");
  if (!insert.ok()) return insert.status();
  for (const auto& [job, kept] : finished.jobs) {
    std::string bytes = EncodeResult(kept.result);
    bytes += Digest(kept.job_hash, bytes);
    insert->Bind(1, organism)
        .Bind(2, measurement)
        .Bind(3, static_cast<int64_t>(job))
        .Bind(4, kept.job_hash)
        .BindBlob(5, bytes.data(), bytes.size());
    if (Status s = insert->Run(); !s.ok()) return s;
  }
  return txn->Commit();
}

Status ForgetUnfinishedJobs(LineageStore& store, OrganismId organism,
                            const std::string& measurement) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "DELETE FROM unfinished_jobs WHERE organism_id = ? AND measurement = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, organism).Bind(2, measurement);
  return s->Run();
}

}  // namespace forage::store
