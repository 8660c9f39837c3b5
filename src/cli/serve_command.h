// forage serve: the store as a local website, read-only (src/serve/).
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddServeCommand(CLI::App& app, int* exit_code);

}  // namespace forage::cli
