// The commands that read a lineage store: show, lineage, history (and its plots), sql.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddReadingCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
