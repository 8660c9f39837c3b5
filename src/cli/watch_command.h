// `forage watch`: re-simulate an evaluation bit-exactly and write it as a web page.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

void AddWatchCommand(CLI::App& app, int* exit_code);

}  // namespace forage::cli
