#include "store/exports.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "store/store_access.h"
#include "store/store_queries.h"
#include "store/table_catalogue.h"

#include "engine/util/number_format.h"

namespace forage::store {
namespace {

// ?1: run id or 0, ?2: experiment id or 0 (organisms alias o, runs alias r).
constexpr const char* kScope = "(?1 = 0 OR o.run_id = ?1) AND (?2 = 0 OR r.experiment_id = ?2)";

Result<Table> Scoped(LineageStore& store, const std::string& sql, const ExportScope& scope) {
  return Collect(StoreAccess::Db(store), sql, {scope.run, scope.experiment});
}

}  // namespace

Result<Table> PhylogenyRows(LineageStore& store, const ExportScope& scope) {
  // A slice (--run, --stage) carries every ancestor its organisms name, marked in_slice = 0,
  // so that the file is a whole tree on its own (a stage's seeded clones name a key organism
  // of an earlier stage).
  return Scoped(
      store,
      std::string("WITH RECURSIVE chosen (id) AS (SELECT o.id FROM organisms o JOIN runs r ON "
                  "r.id = o.run_id WHERE ") +
          kScope +
          "), carried (id) AS (SELECT id FROM chosen UNION SELECT p.parent FROM carried c "
          "JOIN (SELECT id, parent1 AS parent FROM organisms WHERE parent1 IS NOT NULL UNION "
          "ALL SELECT id, parent2 FROM organisms WHERE parent2 IS NOT NULL) p ON p.id = c.id) "
          "SELECT o.id, CASE WHEN o.parent1 IS NULL THEN '[]' "
          "WHEN o.parent2 IS NULL THEN '[' || o.parent1 || ']' "
          "ELSE '[' || o.parent1 || ', ' || o.parent2 || ']' END AS ancestor_list, "
          // A world's organism lives in seconds, not generations: born and died at a step.
          "CASE WHEN w.run_id IS NOT NULL THEN wb.step * w.dt ELSE o.birth_generation END "
          "AS origin_time, "
          // The first generation it is no longer in the population; empty while it still is
          // (in the run's last stored generation). A world's: when it died, empty if alive.
          "CASE WHEN w.run_id IS NOT NULL THEN (SELECT wd.step * w.dt FROM world_deaths wd WHERE "
          "wd.organism_id = o.id) ELSE "
          "(SELECT CASE WHEN MAX(p.generation) = (SELECT MAX(g.generation) FROM generations g "
          "WHERE g.run_id = o.run_id) THEN NULL ELSE COALESCE(MAX(p.generation), "
          "o.birth_generation - 1) + 1 END FROM population p WHERE p.run_id = o.run_id AND "
          "p.organism_id = o.id) END AS destruction_time, "
          "o.run_id AS run, r.experiment_id AS stage, o.operator, e.fitness, e.foods_absorbed, "
          "CASE WHEN o.id IN (SELECT id FROM chosen) THEN 1 ELSE 0 END AS in_slice, "
          "CASE WHEN w.run_id IS NOT NULL THEN 'second' ELSE 'generation' END AS time_unit "
          "FROM carried c JOIN organisms o ON o.id = c.id JOIN runs r ON r.id = o.run_id "
          "LEFT JOIN worlds w ON w.run_id = o.run_id "
          "LEFT JOIN world_births wb ON wb.organism_id = o.id "
          "LEFT JOIN evaluations e ON e.run_id = o.run_id "
          "AND e.generation = o.birth_generation AND e.organism_id = o.id ORDER BY o.id",
      scope);
}

Result<std::string> PhylogenyNewick(LineageStore& store, const ExportScope& scope) {
  Result<Table> rows = PhylogenyRows(store, scope);
  if (!rows.ok()) return rows.status();
  // Newick is a tree: an organism hangs under its first parent (the one it was cloned, grafted
  // or crossed from first); each root begins a tree of its own line.
  std::map<int64_t, std::vector<int64_t>> children;
  std::map<int64_t, double> born;  // generations, or seconds in a world
  std::map<int64_t, bool> in_seconds;
  std::vector<int64_t> roots;
  std::map<int64_t, int64_t> parent_of;
  for (const Row& row : rows->rows) {
    const int64_t id = std::get<int64_t>(row[0]);
    born[id] = std::holds_alternative<int64_t>(row[2])
                   ? static_cast<double>(std::get<int64_t>(row[2]))
               : std::holds_alternative<double>(row[2]) ? std::get<double>(row[2])
                                                        : 0.0;
    in_seconds[id] = std::get<std::string>(row[10]) == "second";
    const std::string& list = std::get<std::string>(row[1]);
    if (list == "[]") {
      roots.push_back(id);
    } else {
      parent_of[id] = std::stoll(list.substr(1));
    }
  }
  for (const auto& [id, parent] : parent_of) {
    if (born.count(parent) == 0) {
      roots.push_back(id);  // cannot happen in a slice carrying its ancestors
    } else {
      children[parent].push_back(id);
    }
  }
  std::sort(roots.begin(), roots.end());
  std::string out;
  // Iterative, post-order: a line of descent may be thousands of generations deep.
  for (int64_t root : roots) {
    struct Frame {
      int64_t id;
      size_t next = 0;
    };
    std::vector<Frame> stack{{root}};
    std::string tree;
    while (!stack.empty()) {
      Frame& top = stack.back();
      const std::vector<int64_t>& kids = children[top.id];
      if (top.next == 0 && !kids.empty()) tree += "(";
      if (top.next < kids.size()) {
        if (top.next > 0) tree += ",";
        stack.push_back({kids[top.next++]});
        continue;
      }
      if (!kids.empty()) tree += ")";
      tree += std::to_string(top.id);
      const auto up = parent_of.find(top.id);
      if (up != parent_of.end() && born.count(up->second) != 0) {
        // A world's founder under the evolved organism it came from: the two clocks differ,
        // and the branch is drawn with no length.
        tree += ":" + (in_seconds[top.id] == in_seconds[up->second]
                           ? FormatDouble(born[top.id] - born[up->second])
                           : std::string("0"));
      }
      stack.pop_back();
    }
    out += tree + ";\n";
  }
  return out;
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

Result<Table> StoredTableRows(LineageStore& store, std::string_view name,
                              const ExportScope& scope) {
  const StoredTable* table = FindStoredTable(name);
  if (table == nullptr || table->name != name) {
    return Status::InvalidInput("export table: '" + std::string(name) +
                                "' is not a table of the lineage store ('forage tables' lists "
                                "them)");
  }
  if (!table->exported) {
    return Status::InvalidInput("export table: " + std::string(name) + " is not exported (" +
                                std::string(table->about) + ")");
  }
  const std::vector<std::string> columns = table->ColumnNames();
  auto has = [&](const std::string& c) {
    return std::find(columns.begin(), columns.end(), c) != columns.end();
  };
  std::string where = "1";
  std::vector<int64_t> params;
  if (scope.run != 0) {
    const std::string column = table->name == "runs" ? "id" : "run_id";
    if (!has(column)) {
      return Status::InvalidInput("export table " + std::string(name) +
                                  ": --run applies to a table with a run_id column");
    }
    where += " AND " + column + " = ?";
    params.push_back(scope.run);
  }
  if (scope.experiment != 0) {
    if (has("experiment_id")) {
      where += " AND experiment_id = ?";
    } else if (table->name == "experiments") {
      where += " AND id = ?";
    } else if (has("run_id")) {
      where += " AND run_id IN (SELECT id FROM runs WHERE experiment_id = ?)";
    } else {
      return Status::InvalidInput("export table " + std::string(name) +
                                  ": --stage applies to a table with a run_id or experiment_id "
                                  "column");
    }
    params.push_back(scope.experiment);
  }
  std::string list, order;
  for (size_t c = 0; c < columns.size(); ++c) {
    list += (c ? ", " : "") + columns[c];
    if (c < table->key) order += (c ? ", " : "") + columns[c];
  }
  return Collect(StoreAccess::Db(store),
                 "SELECT " + list + " FROM " + std::string(table->name) + " WHERE " + where +
                     " ORDER BY " + order,
                 params);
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
