// The commands that write a lineage store: evolve, resume, key, stages.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddStoreCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
