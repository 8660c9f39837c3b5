#include "cli/file_input.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>

namespace forage::cli {

Result<std::string> ReadInputFile(const std::string& path, size_t max_bytes) {
  auto too_big = [&](size_t size) {
    return Status::LimitExceeded(path + ": " + std::to_string(size) +
                                 " bytes exceeds the limit of " + std::to_string(max_bytes) +
                                 " bytes for this kind of file");
  };
  if (path == "-") {
    std::string text;
    char buffer[65536];
    while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
      text.append(buffer, static_cast<size_t>(std::cin.gcount()));
      if (text.size() > max_bytes) return too_big(text.size());
    }
    return text;
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return Status::NotFound(path + ": cannot open: " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode))
    return Status::InvalidInput(path + ": is a directory, expected a file");
  if (S_ISREG(info.st_mode) && static_cast<size_t>(info.st_size) > max_bytes) {
    return too_big(static_cast<size_t>(info.st_size));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) return too_big(text.size());
  }
  if (in.bad()) return Status::IoError(path + ": read failed");
  return text;
}

Status WriteOutputFile(const std::string& path, std::string_view bytes) {
  const std::string temporary = path + ".tmp-forage";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Status::IoError(path + ": cannot write: " + std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      return Status::IoError(path + ": write failed");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return Status::IoError(path + ": cannot replace: " + std::strerror(errno));
  }
  return Status::Ok();
}

}  // namespace forage::cli
