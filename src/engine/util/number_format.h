// Locale-independent, exactly round-tripping number text. The genome text form and the
// mutation events depend on it: a double written here and read back has the same bits.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace forage {

// Shortest decimal text that reads back to exactly `value` ("0.1", "-2", "1e-07").
std::string FormatDouble(double value);

// Parses the whole of `text` as a finite double in the C locale's syntax; nullopt when the
// text is not a number, is not finite, or overflows ("1e400"). A comma is never a decimal
// separator ("1,5" is rejected).
std::optional<double> ParseFiniteDouble(std::string_view text);

// Parses the whole of `text` as a decimal signed 64-bit integer; nullopt otherwise.
std::optional<int64_t> ParseInt64(std::string_view text);

// Parses the whole of `text` as a decimal unsigned 64-bit integer; nullopt otherwise
// (including a leading '-').
std::optional<uint64_t> ParseUint64(std::string_view text);

}  // namespace forage
