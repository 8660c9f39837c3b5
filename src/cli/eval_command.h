// `forage eval`: evaluate one genome and report every fitness component.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddEvalCommand(CLI::App& app, int* exit_code);

}  // namespace forage::cli
