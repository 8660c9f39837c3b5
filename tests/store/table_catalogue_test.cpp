// The catalogue of stored tables against the schema the migrations make: the same tables, the
// same columns with the same types and keys, an append-only trigger pair exactly where the
// catalogue says so, and every append-only table refusing updates and deletes of a real row.
#include "store/table_catalogue.h"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>

#include "engine/evolve/evolution.h"
#include "engine/sim/evaluation.h"
#include "store/migrated_memory_store.h"
#include "store/sqlite.h"
#include "store/store_queries.h"

namespace forage::store {
namespace {

class Catalogued : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Database> db = test::MigratedMemoryStore();
    ASSERT_TRUE(db.ok()) << db.status().message();
    db_.emplace(std::move(db).value());
  }

  std::vector<std::string> Strings(const std::string& sql) {
    Result<Table> t = Collect(*db_, sql, {});
    EXPECT_TRUE(t.ok()) << sql << ": " << t.status().message();
    std::vector<std::string> out;
    if (!t.ok()) return out;
    for (const Row& row : t->rows) {
      std::string line;
      for (size_t c = 0; c < row.size(); ++c) {
        if (c) line += " ";
        if (const auto* s = std::get_if<std::string>(&row[c])) line += *s;
        if (const auto* i = std::get_if<int64_t>(&row[c])) line += std::to_string(*i);
      }
      out.push_back(line);
    }
    return out;
  }

  // "name TYPE, ..." of a table or view, as SQLite reports it.
  std::string ColumnsOf(std::string_view table) {
    std::string text;
    for (const std::string& c : Strings("SELECT name || CASE WHEN type = '' THEN '' ELSE ' ' || "
                                        "type END FROM pragma_table_info('" +
                                        std::string(table) + "') ORDER BY cid"))
      text += (text.empty() ? "" : ", ") + c;
    return text;
  }

  std::optional<Database> db_;
};

TEST_F(Catalogued, HoldsExactlyTheTablesOfTheSchema) {
  std::set<std::string> schema, catalogue;
  for (const std::string& t : Strings("SELECT name FROM sqlite_master WHERE type = 'table' AND "
                                      "name NOT LIKE 'sqlite_%'"))
    schema.insert(t);
  for (const StoredTable& t : Catalogue()) {
    EXPECT_TRUE(catalogue.insert(std::string(t.stored_in())).second) << t.name << " twice";
    if (!t.rows_table.empty()) {
      EXPECT_EQ(
          Strings("SELECT type FROM sqlite_master WHERE name = '" + std::string(t.name) + "'"),
          std::vector<std::string>{"view"})
          << t.name << " should be the view over " << t.rows_table;
    }
  }
  EXPECT_EQ(catalogue, schema);
}

TEST_F(Catalogued, ColumnsTypesAndKeysAgreeWithTheSchema) {
  for (const StoredTable& t : Catalogue()) {
    SCOPED_TRACE(std::string(t.name));
    std::string expected;
    for (const CatalogueColumn& c : t.columns) {
      expected += (expected.empty() ? "" : ", ") + std::string(c.name);
      // A view's computed column has no declared type; the catalogue names what it holds.
      const bool typed_by_sqlite =
          t.rows_table.empty() ||
          !Strings("SELECT type FROM pragma_table_info('" + std::string(t.name) +
                   "') WHERE name = '" + std::string(c.name) + "' AND type <> ''")
               .empty();
      if (typed_by_sqlite) expected += " " + std::string(c.type);
    }
    EXPECT_EQ(ColumnsOf(t.name), expected);
    if (!t.rows_table.empty()) {
      EXPECT_EQ(ColumnsOf(t.rows_table), t.rows_columns);
    }
    // The key is the stored table's primary key, leading columns of what is read.
    const std::vector<std::string> pk =
        Strings("SELECT name FROM pragma_table_info('" + std::string(t.stored_in()) +
                "') WHERE pk > 0 ORDER BY pk");
    ASSERT_EQ(pk.size(), t.key);
    for (size_t k = 0; k < t.key; ++k) EXPECT_EQ(pk[k], t.columns[k].name);
  }
}

TEST_F(Catalogued, AppendOnlyTriggersStandExactlyWhereTheCatalogueSays) {
  for (const StoredTable& t : Catalogue()) {
    SCOPED_TRACE(std::string(t.name));
    std::vector<std::string> objects = {std::string(t.stored_in())};
    if (!t.rows_table.empty()) objects.push_back(std::string(t.name));
    for (const std::string& object : objects) {
      for (const char* event : {"update", "delete"}) {
        const std::string when = object == t.stored_in() ? "BEFORE" : "INSTEAD OF";
        const std::string sql = "CREATE TRIGGER " + object + "_append_only_" + event + " " + when +
                                " " + (std::string(event) == "update" ? "UPDATE" : "DELETE") +
                                " ON " + object +
                                " BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: " +
                                std::string(t.read_as()) + "'); END";
        const std::vector<std::string> found =
            Strings("SELECT sql FROM sqlite_master WHERE type = 'trigger' AND tbl_name = '" +
                    object + "' AND name LIKE '%append_only_" + event + "'");
        if (t.append_only) {
          EXPECT_EQ(found, std::vector<std::string>{sql});
        } else {
          EXPECT_TRUE(found.empty()) << object << " is not append-only, yet has a trigger";
        }
      }
    }
  }
}

// A value every CHECK constraint of the schema accepts, for one column of a stored table.
std::string ValueFor(const std::string& table, const std::string& column, const std::string& type) {
  static const std::map<std::string, std::string> checked = {
      {"selections.method", "'elite'"},
      {"key_organisms.chosen_by", "'ranking'"},
      {"maps.kind", "'map'"},
      {"executions.event", "'start'"},
      {"genome_rows.reference1", "NULL"},
      {"genome_rows.reference2", "NULL"},
      {"mutation_sites.phase", "'splice'"},
      {"mutation_rows.old_value_id", "NULL"},
      {"knockout_result_rows.target", "'neuron'"},
      {"simulation_rows.checkpoint_bytes", "2"},
      {"world_ends.outcome", "'completed'"},
      {"rejected_draws.operator", "'random'"},
  };
  if (auto it = checked.find(table + "." + column); it != checked.end()) return it->second;
  if (type == "INTEGER") return "1";
  if (type == "REAL") return "1.5";
  if (type == "BLOB") return "x'00'";
  return "'x'";
}

TEST_F(Catalogued, EveryAppendOnlyTableRefusesUpdatesAndDeletesOfARow) {
  // One row in every stored table (foreign keys are off on this connection), then an update
  // and a delete of each, through the table and through its view.
  for (const StoredTable& t : Catalogue()) {
    const std::string table(t.stored_in());
    std::string values;
    Result<Table> columns =
        Collect(*db_, "SELECT name, type FROM pragma_table_info('" + table + "') ORDER BY cid", {});
    ASSERT_TRUE(columns.ok());
    for (const Row& c : columns->rows) {
      values += (values.empty() ? "" : ", ") +
                ValueFor(table, std::get<std::string>(c[0]), std::get<std::string>(c[1]));
    }
    const Status inserted = db_->Execute("INSERT INTO " + table + " VALUES (" + values + ")");
    ASSERT_TRUE(inserted.ok()) << table << ": " << inserted.message();
  }
  size_t refused = 0;
  for (const StoredTable& t : Catalogue()) {
    std::vector<std::string> objects = {std::string(t.stored_in())};
    if (!t.rows_table.empty()) objects.push_back(std::string(t.name));
    for (const std::string& object : objects) {
      const std::string column(t.columns.back().name);
      const std::string column_of_object =
          object == t.name ? column
                           : Strings("SELECT name FROM pragma_table_info('" + object +
                                     "') ORDER BY cid DESC LIMIT 1")[0];
      for (const std::string& sql :
           {"UPDATE " + object + " SET " + column_of_object + " = " + column_of_object,
            "DELETE FROM " + object}) {
        const Status s = db_->Execute(sql);
        if (t.append_only) {
          EXPECT_FALSE(s.ok()) << sql;
          EXPECT_NE(
              s.message().find("the lineage store is append-only: " + std::string(t.read_as())),
              std::string::npos)
              << sql << ": " << s.message();
          ++refused;
        } else {
          EXPECT_TRUE(s.ok()) << sql << ": " << s.message();  // the scratch table is not
        }
      }
    }
  }
  EXPECT_GE(refused, 2 * Catalogue().size());
}

TEST_F(Catalogued, TheViewsNameEveryCodeAsTheEnginesEnumsDo) {
  // The compact layout stores an organism's operator and a simulation's outcome as codes and
  // its frozen SQL views turn them back into names: the same list as the engine's.
  for (const Operator op : EnumValues<Operator>()) {
    const int code = static_cast<int>(op);
    ASSERT_TRUE(db_->Execute("INSERT INTO organism_rows (id, run_id, birth_generation, "
                             "birth_slot, genome_id, operator, rng_seed, rng_purpose, rng_run, "
                             "rng_generation, rng_slot) VALUES (" +
                             std::to_string(code + 1) + ", 1, 0, 0, 1, " + std::to_string(code) +
                             ", 0, 0, 0, 0, 0)")
                    .ok());
    EXPECT_EQ(Strings("SELECT operator FROM organisms WHERE id = " + std::to_string(code + 1)),
              std::vector<std::string>{std::string(EnumName(op))});
  }
  for (const Outcome outcome : EnumValues<Outcome>()) {
    const int code = static_cast<int>(outcome);
    ASSERT_TRUE(db_->Execute("INSERT INTO simulation_rows (run_id, generation, organism_id, sim, "
                             "direction, foods, foods_absorbed, steps, w_l, w_s, w_r, w, log_w, "
                             "outcome, diverged_at_step, trajectory_hash, checkpoints, "
                             "end_reason, checkpoint_bytes) VALUES (1, 0, 1, " +
                             std::to_string(code) + ", 0, '[]', 0, 0, 0, '[]', 0, 0, 0, " +
                             std::to_string(code) + ", 0, x'00', x'', '', 2)")
                    .ok());
    EXPECT_EQ(Strings("SELECT outcome FROM simulations WHERE sim = " + std::to_string(code)),
              std::vector<std::string>{std::string(EnumName(outcome))});
  }
}

TEST(Catalogue, EntriesAreWholeAndConsistent) {
  std::set<int> orders;
  for (const StoredTable& t : Catalogue()) {
    SCOPED_TRACE(std::string(t.name));
    EXPECT_FALSE(t.about.empty());
    EXPECT_GE(t.columns.size(), t.key);
    EXPECT_EQ(t.rows_table.empty(), t.rows_columns.empty());
    if (t.sealing == Sealing::kCommit) {
      EXPECT_NE(t.commit_rows, CommitRows::kNone);
      EXPECT_TRUE(orders.insert(t.commit_order).second) << "two tables at one place in a seal";
    } else {
      EXPECT_EQ(t.commit_rows, CommitRows::kNone);
    }
    if (t.sealing == Sealing::kRecord) {
      EXPECT_FALSE(t.record_key.empty());
    }
    if (t.sealing == Sealing::kRecordPart) {
      const StoredTable* record = FindStoredTable(t.record_of);
      ASSERT_NE(record, nullptr) << t.record_of;
      EXPECT_EQ(record->sealing, Sealing::kRecord);
      EXPECT_FALSE(t.record_column.empty());
      EXPECT_FALSE(t.record_order.empty());
    }
    if (t.merge == Merge::kWithRun || t.merge == Merge::kWithExperiment) {
      EXPECT_NE(t.merge_rows.find('?'), std::string_view::npos);
    }
  }
  // The order of a commit's seal is the one every stored seal was made in: changing it would
  // break them all.
  std::string order;
  for (const StoredTable* t : CommitTables()) order += std::string(t->name) + " ";
  EXPECT_EQ(order,
            "evaluations simulations selections run_ends organisms mutations rejected_draws "
            "population generations world_births world_deaths world_items world_absorptions "
            "world_census world_epochs world_ends ");
}

TEST(Catalogue, FindsATableByItsNameOrItsRowsTable) {
  ASSERT_NE(FindStoredTable("simulations"), nullptr);
  EXPECT_EQ(FindStoredTable("simulation_rows"), FindStoredTable("simulations"));
  EXPECT_EQ(FindStoredTable("fitness_history"), nullptr);  // a view computed from others
  EXPECT_EQ(FindStoredTable("no_such_table"), nullptr);
}

}  // namespace
}  // namespace forage::store
