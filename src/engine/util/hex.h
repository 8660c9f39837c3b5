// Hashes and bit patterns as lowercase hex text, as the store and the outputs show them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace forage {

// 16 hex digits.
std::string Hex64(uint64_t value);
// XXH3-128 of `text`, as 32 hex digits.
std::string Xxh128Hex(std::string_view text);
// Every byte as two hex digits.
std::string HexBytes(std::string_view bytes);

}  // namespace forage
