#include "store/file_identity.h"

#include <sys/stat.h>

#include <climits>
#include <cstdlib>

namespace forage::store {

std::optional<FileIdentity> IdentityOf(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  return FileIdentity{info.st_dev, info.st_ino};
}

std::string ResolvedPath(const std::string& path) {
  char buffer[PATH_MAX];
  if (::realpath(path.c_str(), buffer) != nullptr) return buffer;
  const size_t slash = path.rfind('/');
  const std::string folder =
      slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (::realpath(folder.c_str(), buffer) == nullptr) return path;
  const std::string resolved = buffer;
  return (resolved == "/" ? "" : resolved) + "/" + name;
}

}  // namespace forage::store
