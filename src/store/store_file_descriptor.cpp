#include "store/store_file_descriptor.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <utility>

namespace forage::store {

namespace {

struct Kept {
  int descriptor = -1;
  bool locked = false;  // a writer of this process holds the exclusive lock
};

std::mutex kept_mutex;
std::map<std::pair<dev_t, ino_t>, Kept>& KeptFiles() {
  static auto* files = new std::map<std::pair<dev_t, ino_t>, Kept>();  // never destroyed
  return *files;
}

// Under kept_mutex.
Result<Kept*> Find(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    auto it = KeptFiles().find({st.st_dev, st.st_ino});
    if (it != KeptFiles().end()) return &it->second;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  if (::fstat(fd, &st) != 0) return Status::IoError(path + ": " + std::strerror(errno));
  // Replaced between the two looks: the new descriptor joins the one kept, and is kept too
  // (closing it would drop the locks this function exists to keep).
  Kept& kept = KeptFiles()[{st.st_dev, st.st_ino}];
  if (kept.descriptor < 0) kept.descriptor = fd;
  return &kept;
}

}  // namespace

Result<int> StoreFileDescriptor(const std::string& path) {
  std::lock_guard<std::mutex> hold(kept_mutex);
  Result<Kept*> kept = Find(path);
  if (!kept.ok()) return kept.status();
  return (*kept)->descriptor;
}

Status LockStoreFileExclusively(const std::string& path, int* descriptor) {
  std::lock_guard<std::mutex> hold(kept_mutex);
  Result<Kept*> kept = Find(path);
  if (!kept.ok()) return kept.status();
  // flock on one open file description succeeds again for its own process: a second writer of
  // this process is refused here.
  if ((*kept)->locked || ::flock((*kept)->descriptor, LOCK_EX | LOCK_NB) != 0) {
    return Status::IoError(path +
                           ": another forage process is writing this store through another path "
                           "(a hard link or another mount); wait for it to finish or stop it");
  }
  (*kept)->locked = true;
  *descriptor = (*kept)->descriptor;
  return Status::Ok();
}

void UnlockStoreFile(int descriptor) {
  std::lock_guard<std::mutex> hold(kept_mutex);
  for (auto& [identity, kept] : KeptFiles()) {
    if (kept.descriptor == descriptor && kept.locked) {
      ::flock(descriptor, LOCK_UN);
      kept.locked = false;
    }
  }
}

}  // namespace forage::store
