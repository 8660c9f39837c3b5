#include "cli/file_input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "store/file_identity.h"

namespace forage::cli {
namespace {

// Closes the descriptor however the read ends.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

Result<std::string> ReadInputFile(const std::string& path, size_t max_bytes) {
  auto too_big = [&](size_t size) {
    return Status::LimitExceeded(path + ": " + std::to_string(size) +
                                 " bytes exceeds the limit of " + std::to_string(max_bytes) +
                                 " bytes for this kind of file");
  };
  if (path.empty()) return Status::InvalidInput("an empty file name; name a file, or - for stdin");
  if (path == "-") {
    std::string text;
    char buffer[65536];
    while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
      text.append(buffer, static_cast<size_t>(std::cin.gcount()));
      if (text.size() > max_bytes) return too_big(text.size());
    }
    return text;
  }
  // O_NONBLOCK: opening a FIFO must not wait for a writer; what was opened is then checked.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) return Status::NotFound(path + ": cannot open: " + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0)
    return Status::IoError(path + ": cannot stat: " + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) {
    return Status::InvalidInput(path + ": " + store::KindOfFile(info.st_mode) +
                                ", expected a regular file (or - for standard input)");
  }
  if (static_cast<size_t>(info.st_size) > max_bytes) {
    return too_big(static_cast<size_t>(info.st_size));
  }
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Status::IoError(path + ": read failed: " + std::strerror(errno));
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > max_bytes) return too_big(text.size());
  }
  return text;
}

}  // namespace forage::cli
