// What is wrong with a command line, said as forage says every error ("forage: error: ...",
// the option named, the nearest option suggested) rather than as the parser's raw text.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace forage::cli {

// An option given an empty value (`--seed ''`, `--generations=`) is refused before parsing:
// for every forage option an empty value is a mistake, never a way to say "the default".
std::optional<int> RefuseEmptyValues(CLI::App& app, int argc, char** argv);

// Prints a parse error as "forage: error: ..." with a did-you-mean for an unknown option and
// the help command of the command typed; returns the exit status (1).
int ReportParseError(CLI::App& app, const CLI::ParseError& error, int argc, char** argv);

// The edit distance of two words, for near-miss suggestions.
size_t EditDistance(const std::string& a, const std::string& b);

}  // namespace forage::cli
