// Which file a path names, after links: the writer lock and the guard on output paths both
// need to know when two different paths reach the same file.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

namespace forage::store {

struct FileIdentity {
  dev_t device = 0;
  ino_t inode = 0;
  bool operator==(const FileIdentity& o) const { return device == o.device && inode == o.inode; }
};

// The file `path` reaches (following links), or nothing when there is none.
std::optional<FileIdentity> IdentityOf(const std::string& path);

// "a directory", "a FIFO", "a device", "a socket" or "not a regular file", for messages.
const char* KindOfFile(mode_t mode);

// The folder part of a path: "." for a bare name, "/" for a file at the root.
std::string FolderOf(const std::string& path);

// The absolute path with every link resolved; for a file not yet created, its folder's
// resolved path and its name. Returns `path` unchanged when even the folder does not exist.
std::string ResolvedPath(const std::string& path);

}  // namespace forage::store
