// `forage tables`: the catalogue of the lineage store's tables, as this build writes them:
// each table's columns and types, key, scope, and whether it is sealed, append-only, merged,
// exported and verified.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddTablesCommand(CLI::App& app, int* exit_code);

}  // namespace forage::cli
