// Command-line values parsed with messages that name the flag, and the one way commands fail.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "engine/util/status.h"

namespace forage::cli {

// Prints "forage: error: MESSAGE" on stderr and returns the exit status 1.
int Fail(const Status& status);

Result<double> FiniteNumber(const std::string& flag, const std::string& text);
Result<uint64_t> Integer(const std::string& flag, const std::string& text, uint64_t lo,
                         uint64_t hi);
// Refuses an empty file name at parse time (`--out ''` must not mean "no output").
const CLI::Validator& NonEmptyPath();

// A positive 64-bit id ("1 OR 1=1", "-1", "12abc" are refused).
Result<int64_t> PositiveId(const std::string& what, const std::string& text);

}  // namespace forage::cli
