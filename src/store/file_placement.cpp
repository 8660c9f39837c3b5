#include "store/file_placement.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "store/file_identity.h"

namespace forage::store {

Status RemoveLeftover(const std::string& temporary) {
  for (const char* side : {"", "-wal", "-shm", "-journal"}) {
    const std::string name = temporary + side;
    struct stat info {};
    if (::lstat(name.c_str(), &info) != 0) continue;
    if (!S_ISREG(info.st_mode)) {
      return Status::InvalidInput(name + ": " + KindOfFile(info.st_mode) +
                                  " where forage keeps a temporary file; remove it");
    }
    if (::unlink(name.c_str()) != 0) {
      return Status::IoError(name + ": cannot remove a leftover: " + std::strerror(errno));
    }
  }
  return Status::Ok();
}

Status PlaceWithoutReplacing(const std::string& finished, const std::string& path) {
  if (::link(finished.c_str(), path.c_str()) == 0) {
    ::unlink(finished.c_str());
    return Status::Ok();
  }
  const int error = errno;
  if (error == EEXIST) {
    ::unlink(finished.c_str());
    return Status::InvalidInput(path + ": a file appeared there while forage made it; nothing " +
                                "was replaced");
  }
  // File systems without hard links: the lock keeps other forage writers away.
  struct stat info {};
  if ((error == EPERM || error == EOPNOTSUPP || error == ENOSYS) &&
      ::lstat(path.c_str(), &info) != 0 && ::rename(finished.c_str(), path.c_str()) == 0) {
    return Status::Ok();
  }
  ::unlink(finished.c_str());
  return Status::IoError(path + ": cannot put the new file in place: " + std::strerror(error));
}

}  // namespace forage::store
