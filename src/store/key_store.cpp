#include "store/key_store.h"

#include "store/seals.h"
#include "store/store_access.h"
#include "store/store_rows.h"

namespace forage::store {

Result<int64_t> FindStage(LineageStore& store, const std::string& stage) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT id FROM experiments WHERE CAST(id AS TEXT) = ?1 OR name = ?1 ORDER BY (CAST(id AS "
      "TEXT) = ?1) DESC, id DESC LIMIT 1");
  if (!s.ok()) return s.status();
  s->Bind(1, stage);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row)
    return Status::NotFound("no stage (experiment) named or numbered '" + stage + "' in " +
                            store.path());
  return s->Int(0);
}

Result<std::optional<int64_t>> BestOfGeneration(LineageStore& store, int64_t run,
                                                int64_t generation) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT organism_id FROM evaluations WHERE run_id = ? AND generation = ? ORDER BY fitness "
      "DESC, organism_id LIMIT 1");
  if (!s.ok()) return s.status();
  s->Bind(1, run).Bind(2, generation);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<int64_t>();
  return std::optional<int64_t>(s->Int(0));
}

Result<bool> IsOrganismOf(LineageStore& store, OrganismId organism, int64_t experiment) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT 1 FROM organisms o JOIN runs r ON r.id = o.run_id WHERE o.id = ? AND "
      "r.experiment_id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, organism).Bind(2, experiment);
  return s->Step();
}

Result<std::optional<int64_t>> RecordedKey(LineageStore& store, int64_t experiment) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT organism_id FROM key_organisms WHERE experiment_id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<int64_t>();
  return std::optional<int64_t>(s->Int(0));
}

Status SaveKeyChoice(LineageStore& store, const KeyChoice& choice) {
  Database& db = StoreAccess::Db(store);
  Result<Transaction> txn = Transaction::Begin(db);
  if (!txn.ok()) return txn.status();
  TableRows rows{"key_candidates",
                 {"experiment_id", "validation_seed", "organism_id", "run_id", "foods_absorbed",
                  "first_food_success", "approach_speed", "rank"},
                 3,
                 {}};
  const auto seed = static_cast<int64_t>(choice.validation_seed);
  for (const KeyCandidate& c : choice.candidates) {
    rows.rows.push_back({choice.experiment, seed, c.organism, c.run, c.foods_absorbed,
                         c.first_food_success, c.approach_speed, int64_t{c.rank}});
  }
  if (Status s = InsertRows(db, rows); !s.ok()) return s;
  TableRows key{
      "key_organisms", {"experiment_id", "organism_id", "chosen_by", "validation_seed"}, 1, {}};
  key.rows.push_back({choice.experiment, choice.organism, choice.chosen_by, seed});
  if (Status s = InsertRows(db, key); !s.ok()) return s;
  if (Status s = SealRecord(db, "key_organisms", choice.experiment); !s.ok()) return s;
  return txn->Commit();
}

}  // namespace forage::store
