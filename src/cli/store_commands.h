// The commands that write and read a lineage store: evolve, resume, show, lineage, history, sql.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddStoreCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
