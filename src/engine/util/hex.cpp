#include "engine/util/hex.h"

#include <xxhash.h>

#include <cstdio>

namespace forage {

std::string Hex64(uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

std::string Xxh128Hex(std::string_view text) {
  const XXH128_hash_t h = XXH3_128bits(text.data(), text.size());
  return Hex64(h.high64) + Hex64(h.low64);
}

}  // namespace forage
