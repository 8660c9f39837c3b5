// forage config keys: every configuration key from the one table parsing uses.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddConfigCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
