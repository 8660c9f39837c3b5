// Reading the files a user names, with a size limit checked before reading.
#pragma once

#include <cstddef>
#include <string>

#include "engine/util/status.h"

namespace forage::cli {

// The whole file, or "-" for standard input. Accepts regular files only: a FIFO, device,
// socket or directory is refused before it is read (a FIFO would block forever), and so is
// a file larger than `max_bytes`; every message names the file.
Result<std::string> ReadInputFile(const std::string& path, size_t max_bytes);

}  // namespace forage::cli
