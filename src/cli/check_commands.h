// The commands that prove and maintain a lineage store: replay, verify, merge, migrate.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddCheckCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
