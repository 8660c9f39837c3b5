// Checks every text reader runs before it parses.
#pragma once

#include <string_view>

namespace forage {

// Offset of the first byte that does not belong to well-formed UTF-8, or npos.
size_t FirstInvalidUtf8(std::string_view text);

}  // namespace forage
