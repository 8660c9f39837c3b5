// forage --plugin FILE.so (repeatable, before the command) and forage plugins.
#pragma once

#include <CLI/CLI.hpp>

namespace forage::cli {

// Loads every `--plugin FILE` (or --plugin=FILE) given before the command, before the command
// line is parsed, so that the command can name the plugins' components. Returns false, having
// said why, when one cannot be loaded.
bool LoadPluginsFromArguments(int argc, char** argv);

// The --plugin option (for --help and parsing) and the plugins command.
void AddPluginCommands(CLI::App& app, int* exit_code);

}  // namespace forage::cli
