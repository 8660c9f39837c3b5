// Hashes and bit patterns as lowercase hex text, as the store and the outputs show them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace forage {

// 16 hex digits.
std::string Hex64(uint64_t value);
// XXH3-128 of `text`, as 32 hex digits.
std::string Xxh128Hex(std::string_view text);
// Every byte as two hex digits.
std::string HexBytes(std::string_view bytes);
// The bytes that lowercase hex digits (an even number of them) spell, or nothing: the inverse
// of HexBytes.
std::optional<std::string> BytesOfHex(std::string_view hex);

}  // namespace forage
