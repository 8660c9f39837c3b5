// Reading the files a user names, with a size limit checked before reading.
#pragma once

#include <cstddef>
#include <string>

#include "engine/util/status.h"

namespace forage::cli {

// The whole file, or "-" for standard input. Refuses a missing file, a directory, and a
// file larger than `max_bytes`, naming the file.
Result<std::string> ReadInputFile(const std::string& path, size_t max_bytes);

// Writes `bytes` to `path` through a temporary file and a rename, so that a failure never
// leaves a half-written file behind.
Status WriteOutputFile(const std::string& path, std::string_view bytes);

}  // namespace forage::cli
