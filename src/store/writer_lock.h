// The one-writer rule of a lineage store, held for as long as a writer has the store open and
// released by the kernel when the process dies, so a killed run never leaves a stale lock.
// Two locks, because two paths can reach one store: a lock file named after the store's
// resolved path (it exists before the store does, and holds the writer's pid for the
// refusal message), and a lock on the store file itself (its inode, so that a hard link or a
// bind mount cannot slip past).
#pragma once

#include <optional>
#include <string>

#include "engine/util/status.h"

namespace forage::store {

class WriterLock {
 public:
  // Takes the lock file at once or refuses, naming the writer that holds it.
  static Result<WriterLock> Acquire(const std::string& store_path);
  // Locks the store file itself; call once it exists.
  Status LockStoreFile(const std::string& store_path);

  WriterLock(WriterLock&& other) noexcept;
  WriterLock& operator=(WriterLock&& other) noexcept;
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;
  // Release only after the store's SQLite connection is closed: closing a descriptor of
  // the store file drops every POSIX lock this process holds on it, SQLite's included.
  ~WriterLock();

 private:
  WriterLock() = default;
  void Release();
  int lock_file_fd_ = -1;
  int store_file_fd_ = -1;
};

// The pid of the forage process writing the store now, if one is: readers use it to tell an
// unfinished run from one being written while they read.
std::optional<std::string> LiveWriterPid(const std::string& store_path);

}  // namespace forage::store
