// `forage genome ...` and `forage description ...`: generate, vary and inspect genomes.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

// Registers the subcommands; each sets *exit_code when it runs.
void AddGenomeCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
