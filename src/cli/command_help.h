// What the command line says about itself: the list of commands (`forage`, `forage help`), the
// help of one (`forage help map`), an unknown command named as such, and value types in --help.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>

namespace forage::cli {

// Gives every option whose value is parsed later from text (for messages that name the flag)
// the type it really takes in --help: INT, SECONDS, ID, X,Y ... instead of CLI11's TEXT.
void NameValueTypes(CLI::App& app);

// Handles `forage`, `forage help [COMMAND...]` and an unknown first word before CLI11 parses;
// returns the exit status when it did, nothing when the arguments are for the commands.
std::optional<int> HelpOrUnknownCommand(CLI::App& app, int argc, char** argv);

}  // namespace forage::cli
