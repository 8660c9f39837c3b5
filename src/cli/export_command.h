// `forage export`: a store's phylogeny in the ALife data standard, and its organisms,
// evaluations and fitness histories, as CSV for pandas, R and other tools (docs/sql.md).
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddExportCommand(CLI::App& app, int* exit_code);

}  // namespace forage::cli
