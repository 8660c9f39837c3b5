// `forage map` and `forage profile`: the paper's instruments for judging a forager.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddForagingCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
