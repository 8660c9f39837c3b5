#include "store/browse_queries.h"

#include <string>
#include <vector>

#include "store/store_access.h"
#include "store/store_queries.h"

namespace forage::store {

namespace {

// Whether the store's schema has `table` (an older store may lack the newer tables).
bool HasTable(LineageStore& store, const std::string& table) {
  Result<Statement> s = StoreAccess::Db(store).Prepare(
      "SELECT 1 FROM sqlite_master WHERE name = ? AND type IN ('table', 'view')");
  if (!s.ok()) return false;
  s->Bind(1, std::string_view(table));
  Result<bool> row = s->Step();
  return row.ok() && *row;
}

}  // namespace

Result<Table> ExperimentsOverview(LineageStore& store) {
  return Collect(StoreAccess::Db(store),
                 "SELECT e.id, e.name, e.engine_version, e.build, "
                 "  (SELECT COUNT(*) FROM runs r WHERE r.experiment_id = e.id) AS runs, "
                 "  (SELECT MAX(r.generations) FROM runs r WHERE r.experiment_id = e.id) AS "
                 "generations "
                 "FROM experiments e ORDER BY e.id",
                 {});
}

Result<Table> RunsOfExperiment(LineageStore& store, int64_t experiment) {
  return Collect(StoreAccess::Db(store),
                 "SELECT r.id, r.repeat, r.seed, r.seed_organism, r.generations, "
                 "  (SELECT MAX(generation) FROM generations g WHERE g.run_id = r.id) AS "
                 "last_generation, "
                 "  EXISTS (SELECT 1 FROM run_ends x WHERE x.run_id = r.id) AS ended "
                 "FROM runs r WHERE r.experiment_id = ? ORDER BY r.repeat",
                 {experiment});
}

Result<Table> GenerationPage(LineageStore& store, int64_t run, int64_t generation, int64_t offset,
                             int64_t limit) {
  return Collect(StoreAccess::Db(store),
                 "SELECT e.organism_id AS id, o.operator, o.parent1, o.parent2, e.fitness, "
                 "  e.foods_absorbed, e.valid "
                 "FROM evaluations e JOIN organisms o ON o.id = e.organism_id "
                 "WHERE e.run_id = ? AND e.generation = ? "
                 "ORDER BY e.fitness DESC, e.organism_id LIMIT ? OFFSET ?",
                 {run, generation, limit, offset});
}

Result<Table> ChildrenOf(LineageStore& store, OrganismId organism, int64_t limit) {
  return Collect(StoreAccess::Db(store),
                 "SELECT o.id, o.run_id, o.birth_generation, o.operator, "
                 "  (SELECT MAX(e.fitness) FROM evaluations e WHERE e.organism_id = o.id) AS "
                 "best_fitness, "
                 "  (SELECT COUNT(*) FROM organism_rows c WHERE c.parent1 = o.id) AS children "
                 "FROM organisms o WHERE o.id IN ("
                 "  SELECT id FROM organism_rows WHERE parent1 = ?1 "
                 "  UNION SELECT id FROM organism_rows WHERE parent2 = ?1) "
                 "ORDER BY o.id LIMIT ?2",
                 {organism.stored(), limit});
}

Result<Table> MeasurementsOf(LineageStore& store, OrganismId organism) {
  std::vector<std::string> parts;
  if (HasTable(store, "maps")) {
    parts.push_back(
        "SELECT kind, id, 'resolution ' || resolution || ', timer ' || timer || ' s' AS settings, "
        "(SELECT COUNT(*) FROM map_cells c WHERE c.map_id = maps.id AND c.absorbed = 1) || ' of ' "
        "|| (SELECT COUNT(*) FROM map_cells c WHERE c.map_id = maps.id) || ' cells reached' AS "
        "result FROM maps WHERE organism_id = ?1");
  }
  if (HasTable(store, "profiles")) {
    parts.push_back(
        "SELECT 'profile', id, foods || ' foods, ' || trials || ' trials, timer ' || timer || ' "
        "s', "
        "'' FROM profiles WHERE organism_id = ?1");
  }
  if (HasTable(store, "knockouts")) {
    parts.push_back(
        "SELECT 'knockout', id, 'food seed ' || food_seed, 'intact fitness ' || fitness "
        "FROM knockouts WHERE organism_id = ?1");
  }
  if (HasTable(store, "assays")) {
    parts.push_back(
        "SELECT 'assay', id, protocol, CASE steers WHEN 1 THEN 'steers' ELSE 'does not steer' "
        "END || ', p = ' || p_value FROM assays WHERE organism_id = ?1");
  }
  if (parts.empty()) return Table{{"kind", "id", "settings", "result"}, {}};
  std::string sql;
  for (const std::string& p : parts) sql += (sql.empty() ? "" : " UNION ALL ") + p;
  return Collect(StoreAccess::Db(store), sql + " ORDER BY 1, 2", {organism.stored()});
}

Result<Table> StoreCounts(LineageStore& store) {
  // Counting a table's rows reads all of them: of the organisms, the page shows the highest
  // id, found in the primary key at once (ids count from 1; a run's unused ids are gaps). The
  // other tables are small.
  std::string sql =
      "SELECT 'highest organism id' AS stored, (SELECT COALESCE(MAX(id), 0) FROM organism_rows) "
      "AS rows";
  for (const char* table :
       {"experiments", "runs", "worlds", "maps", "profiles", "knockouts", "assays"}) {
    if (HasTable(store, table))
      sql += std::string(" UNION ALL SELECT '") + table + "', (SELECT COUNT(*) FROM " + table + ")";
  }
  return Collect(StoreAccess::Db(store), sql, {});
}

}  // namespace forage::store
