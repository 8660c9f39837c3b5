#include "cli/tables_command.h"

#include <cstdio>
#include <memory>

#include "cli/arguments.h"
#include "cli/table_output.h"
#include "engine/util/text_checks.h"
#include "store/table_catalogue.h"

namespace forage::cli {
namespace {

struct TablesOptions {
  std::string table;
  bool json = false;
};

std::string KeyOf(const store::StoredTable& t) {
  std::string key;
  for (size_t c = 0; c < t.key && c < t.columns.size(); ++c)
    key += (c ? ", " : "") + std::string(t.columns[c].name);
  return key;
}

std::string Sealed(const store::StoredTable& t) {
  std::string text(Name(t.sealing));
  if (t.sealing == store::Sealing::kRecordPart) text = "with " + std::string(t.record_of);
  return text;
}

int Run(const TablesOptions& o) {
  using store::Value;
  if (o.table.empty()) {
    store::Table out{{"table", "scope", "key", "sealed", "append_only", "merged", "exported",
                      "verified_by", "stored_in", "about"},
                     {}};
    for (const store::StoredTable& t : store::Catalogue()) {
      out.rows.push_back({std::string(t.name), std::string(Name(t.scope)), KeyOf(t), Sealed(t),
                          std::string(t.append_only ? "yes" : "no"), std::string(Name(t.merge)),
                          std::string(t.exported ? "yes" : "no"), std::string(t.verified_by),
                          std::string(t.stored_in()), std::string(t.about)});
    }
    PrintTable(out, o.json);
    return 0;
  }
  const store::StoredTable* t = store::FindStoredTable(o.table);
  if (t == nullptr) {
    return Fail(Status::InvalidInput("no stored table '" + EscapeControl(o.table) +
                                     "' ('forage tables' lists them)"));
  }
  store::Table out{{"column", "type", "key", "sealed"}, {}};
  for (size_t c = 0; c < t->columns.size(); ++c) {
    const store::CatalogueColumn& column = t->columns[c];
    const char* sealed = t->sealing == store::Sealing::kNone               ? "no"
                         : column.seal == store::ColumnSeal::kNever        ? "no"
                         : column.seal == store::ColumnSeal::kWhenNotEmpty ? "when not empty"
                                                                           : "yes";
    out.rows.push_back({std::string(column.name), std::string(column.type),
                        std::string(c < t->key ? "yes" : "no"), std::string(sealed)});
  }
  if (!o.json) {
    std::printf("%s: %s\n", std::string(t->name).c_str(), std::string(t->about).c_str());
    std::printf(
        "scope %s; sealed: %s; append-only: %s; merged: %s; exported: %s%s%s\n",
        std::string(Name(t->scope)).c_str(), Sealed(*t).c_str(), t->append_only ? "yes" : "no",
        std::string(Name(t->merge)).c_str(), t->exported ? "yes" : "no",
        t->verified_by.empty() ? "" : "; verified by: ", std::string(t->verified_by).c_str());
    if (!t->rows_table.empty()) {
      std::printf("a view over %s (%s)\n", std::string(t->rows_table).c_str(),
                  std::string(t->rows_columns).c_str());
    }
    std::printf("\n");
  }
  PrintTable(out, o.json);
  return 0;
}

}  // namespace

void AddTablesCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<TablesOptions>();
  CLI::App* command = app.add_subcommand(
      "tables", "The lineage store's tables: columns, keys, and what seals, merges and exports");
  command->add_option("TABLE", o->table, "One table: its columns, types and flags");
  command->add_flag("--json", o->json, "JSON output");
  command->callback([o, exit_code] { *exit_code = Run(*o); });
}

}  // namespace forage::cli
