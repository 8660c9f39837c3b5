#include "cli/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "store/file_identity.h"

namespace forage::cli {

using store::FolderOf;
using store::KindOfFile;

namespace {

// Whether `path` (links followed) is an SQLite database: its first 16 bytes are SQLite's magic.
bool IsSqliteDatabase(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  char header[16] = {};
  const ssize_t n = ::read(fd, header, sizeof header);
  ::close(fd);
  return n == static_cast<ssize_t>(sizeof header) &&
         std::memcmp(header, "SQLite format 3", sizeof header) == 0;
}

// The database an SQLite side file (-wal, -shm, -journal) or forage's .lock belongs to, if the
// path names one beside an existing database.
std::string DatabaseOfSideFile(const std::string& path) {
  for (const char* suffix : {"-wal", "-shm", "-journal", ".lock"}) {
    const size_t n = std::strlen(suffix);
    if (path.size() > n && path.compare(path.size() - n, n, suffix) == 0) {
      const std::string base = path.substr(0, path.size() - n);
      if (IsSqliteDatabase(base)) return base;
    }
  }
  return std::string();
}

}  // namespace

void OutputGuard::ProtectStore(const std::string& db_path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal", ".lock"}) {
    const std::string p = db_path + suffix;
    protected_.push_back({p, store::ResolvedPath(p)});
  }
  // SQLite names its side files after the resolved store, so protect those names too.
  const std::string real = store::ResolvedPath(db_path);
  for (const char* suffix : {"-wal", "-shm", "-journal", ".lock"}) {
    protected_.push_back({real + suffix, real + suffix});
  }
}

void OutputGuard::ProtectInput(const std::string& path) {
  if (path.empty() || path == "-") return;
  protected_.push_back({path, store::ResolvedPath(path)});
}

Status OutputGuard::Check(const std::string& flag, const std::string& path) const {
  if (path.empty()) return Status::InvalidInput(flag + ": an empty path; name the file to write");
  struct stat link {};
  struct stat info {};
  const bool named = ::lstat(path.c_str(), &link) == 0;
  const bool exists = ::stat(path.c_str(), &info) == 0;
  if (named && !exists) {
    return Status::InvalidInput(flag + ": " + path +
                                " is a dangling symbolic link; forage writes regular files only");
  }
  if (exists && !S_ISREG(info.st_mode)) {
    return Status::InvalidInput(flag + ": " + path + " is " + KindOfFile(info.st_mode) +
                                "; forage writes regular files only");
  }
  const std::optional<store::FileIdentity> target = store::IdentityOf(path);
  const std::string resolved = store::ResolvedPath(path);
  for (const Protected& p : protected_) {
    const std::optional<store::FileIdentity> other = store::IdentityOf(p.path);
    const bool same = (target && other && *target == *other) || resolved == p.resolved;
    if (same) {
      return Status::InvalidInput(flag + ": " + path + " is " + p.path +
                                  ", an input of this command; choose another output file");
    }
  }
  // Not an input of this command, perhaps, but a store all the same: no output replaces one.
  if (exists && IsSqliteDatabase(path)) {
    return Status::InvalidInput(flag + ": " + path +
                                " is an SQLite database (a lineage store?); forage never "
                                "replaces one with an output; choose another file");
  }
  for (const std::string& name : {path, resolved}) {
    if (const std::string base = DatabaseOfSideFile(name); !base.empty()) {
      return Status::InvalidInput(flag + ": " + path + " belongs to the SQLite database " + base +
                                  " (its journal, shared memory or lock); choose another file");
    }
  }
  if (!exists) {
    struct stat folder {};
    const std::string dir = FolderOf(path);
    if (::stat(dir.c_str(), &folder) != 0 || !S_ISDIR(folder.st_mode)) {
      return Status::NotFound(flag + ": " + path + ": no such folder '" + dir + "'");
    }
  }
  return Status::Ok();
}

Status WriteOutputFile(const std::string& path, std::string_view bytes) {
  const std::string target = store::ResolvedPath(path);
  struct stat info {};
  const bool exists = ::stat(target.c_str(), &info) == 0;
  if (exists && !S_ISREG(info.st_mode)) {
    return Status::InvalidInput(path + ": " + KindOfFile(info.st_mode) +
                                "; forage writes regular files only");
  }
  std::string temporary = FolderOf(target) + "/.forage-output-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return Status::IoError(path + ": cannot write: " + std::strerror(errno));
  auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ::unlink(temporary.c_str());
    return Status::IoError(path + ": " + what + ": " + reason);
  };
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail("write failed");
    done += static_cast<size_t>(n);
  }
  // The new file keeps an existing file's permissions, or gets the usual ones under umask.
  mode_t mode = exists ? (info.st_mode & 07777) : 0666;
  if (!exists) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  if (::fchmod(fd, mode) != 0) return fail("cannot set permissions");
  if (::fsync(fd) != 0) return fail("cannot flush to disk");
  if (::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temporary.c_str());
    return Status::IoError(path + ": write failed: " + reason);
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temporary.c_str());
    return Status::IoError(path + ": cannot replace: " + reason);
  }
  return Status::Ok();
}

}  // namespace forage::cli
