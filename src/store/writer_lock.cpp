#include "store/writer_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "store/file_identity.h"
#include "store/store_file_descriptor.h"

namespace forage::store {

Result<WriterLock> WriterLock::Acquire(const std::string& store_path) {
  const std::string lock_path = ResolvedPath(store_path) + ".lock";
  WriterLock lock;
  lock.lock_file_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (lock.lock_file_fd_ < 0) {
    return Status::IoError(lock_path + ": cannot open the writer lock: " + std::strerror(errno));
  }
  if (::flock(lock.lock_file_fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t n = ::pread(lock.lock_file_fd_, holder, sizeof holder - 1, 0);
    return Status::IoError(store_path + ": another forage process (pid " +
                           (n > 0 ? std::string(holder, static_cast<size_t>(n)) : "unknown") +
                           ") is writing this store; wait for it to finish or stop it");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(lock.lock_file_fd_, 0) != 0 ||
      ::pwrite(lock.lock_file_fd_, pid.data(), pid.size(), 0) < 0) {
    // The pid only serves the message above; the lock itself holds.
  }
  return lock;
}

Status WriterLock::LockStoreFile(const std::string& store_path) {
  return LockStoreFileExclusively(store_path, &store_file_fd_);
}

WriterLock::WriterLock(WriterLock&& other) noexcept
    : lock_file_fd_(other.lock_file_fd_), store_file_fd_(other.store_file_fd_) {
  other.lock_file_fd_ = other.store_file_fd_ = -1;
}

WriterLock& WriterLock::operator=(WriterLock&& other) noexcept {
  if (this != &other) {
    Release();
    lock_file_fd_ = other.lock_file_fd_;
    store_file_fd_ = other.store_file_fd_;
    other.lock_file_fd_ = other.store_file_fd_ = -1;
  }
  return *this;
}

WriterLock::~WriterLock() {
  Release();
}

void WriterLock::Release() {
  // The store file's descriptor is the process's own, never closed (store_file_descriptor.h).
  if (store_file_fd_ >= 0) UnlockStoreFile(store_file_fd_);
  if (lock_file_fd_ >= 0) ::close(lock_file_fd_);
  store_file_fd_ = lock_file_fd_ = -1;
}

std::optional<std::string> LiveWriterPid(const std::string& store_path) {
  const std::string lock_path = ResolvedPath(store_path) + ".lock";
  const int fd = ::open(lock_path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> pid;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
    pid = n > 0 ? std::string(holder, static_cast<size_t>(n)) : "unknown";
  }
  ::close(fd);
  return pid;
}

}  // namespace forage::store
