#include "store/exports.h"

#include "store/store_access.h"
#include "store/store_queries.h"

namespace forage::store {
namespace {

// ?1: run id or 0, ?2: experiment id or 0 (organisms alias o, runs alias r).
constexpr const char* kScope = "(?1 = 0 OR o.run_id = ?1) AND (?2 = 0 OR r.experiment_id = ?2)";

Result<Table> Scoped(LineageStore& store, const std::string& sql, const ExportScope& scope) {
  return Collect(StoreAccess::Db(store), sql, {scope.run, scope.experiment});
}

}  // namespace

Result<Table> PhylogenyRows(LineageStore& store, const ExportScope& scope) {
  return Scoped(
      store,
      std::string("SELECT o.id, CASE WHEN o.parent1 IS NULL THEN '[none]' "
                  "WHEN o.parent2 IS NULL THEN '[' || o.parent1 || ']' "
                  "ELSE '[' || o.parent1 || ', ' || o.parent2 || ']' END AS ancestor_list, "
                  "o.birth_generation AS origin_time, o.run_id AS run, r.experiment_id AS stage, "
                  "o.operator, e.fitness, e.foods_absorbed "
                  "FROM organisms o JOIN runs r ON r.id = o.run_id "
                  "LEFT JOIN evaluations e ON e.run_id = o.run_id "
                  "AND e.generation = o.birth_generation AND e.organism_id = o.id WHERE ") +
          kScope + " ORDER BY o.id",
      scope);
}

Result<Table> OrganismRows(LineageStore& store, const ExportScope& scope) {
  return Scoped(store,
                std::string("SELECT o.* FROM organisms o JOIN runs r ON r.id = o.run_id WHERE ") +
                    kScope + " ORDER BY o.id",
                scope);
}

Result<Table> EvaluationExportRows(LineageStore& store, const ExportScope& scope) {
  return Scoped(
      store,
      std::string("SELECT e.* FROM evaluations e JOIN organisms o ON o.id = e.organism_id "
                  "JOIN runs r ON r.id = e.run_id WHERE (?1 = 0 OR e.run_id = ?1) AND "
                  "(?2 = 0 OR r.experiment_id = ?2) "
                  "ORDER BY e.run_id, e.generation, e.organism_id"),
      scope);
}

Result<Table> HistoryRows(LineageStore& store, const ExportScope& scope) {
  Result<Table> runs = Collect(StoreAccess::Db(store),
                               "SELECT r.id FROM runs r WHERE (?1 = 0 OR r.id = ?1) AND "
                               "(?2 = 0 OR r.experiment_id = ?2) ORDER BY r.id",
                               {scope.run, scope.experiment});
  if (!runs.ok()) return runs.status();
  Table all;
  for (const Row& run : runs->rows) {
    const int64_t id = std::get<int64_t>(run[0]);
    Result<Table> history = HistoryOf(store, id);
    if (!history.ok()) return history.status();
    if (all.columns.empty()) {
      all.columns = {"run"};
      all.columns.insert(all.columns.end(), history->columns.begin(), history->columns.end());
    }
    for (const Row& row : history->rows) {
      Row with_run;
      with_run.reserve(row.size() + 1);
      with_run.emplace_back(id);
      for (const Value& v : row) with_run.push_back(v);
      all.rows.push_back(std::move(with_run));
    }
  }
  if (all.columns.empty()) {
    all.columns = {"run",    "generation",         "best",     "mean",
                   "median", "max_foods_absorbed", "organisms"};
  }
  return all;
}

}  // namespace forage::store
