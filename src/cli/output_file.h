// Where a command may write. An output never destroys an input: a path that reaches the
// store (after links: same device and inode), its -wal, -shm or lock file, or one of the
// command's own input files is refused, and so is anything but a regular file (a FIFO, a
// device, a directory, a dangling link). Writes go to a temporary file beside the target and
// are renamed over it only once complete.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/util/status.h"

namespace forage::cli {

class OutputGuard {
 public:
  // The store and every file SQLite keeps beside it.
  void ProtectStore(const std::string& db_path);
  void ProtectInput(const std::string& path);

  // `flag` names the option in the message (e.g. "--out").
  Status Check(const std::string& flag, const std::string& path) const;

 private:
  struct Protected {
    std::string path;      // as given
    std::string resolved;  // links resolved, for files that do not exist yet
  };
  std::vector<Protected> protected_;
};

// Writes `bytes` to `path` (checked by an OutputGuard first) atomically. Links are followed:
// the file a link points at is the one replaced.
Status WriteOutputFile(const std::string& path, std::string_view bytes);

}  // namespace forage::cli
