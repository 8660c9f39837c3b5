#include "store/scratch_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>

namespace forage::test {
namespace {

struct ScratchFolders {
  std::mutex mutex;
  std::map<std::string, std::string> by_prefix;
  int counter = 0;
  ~ScratchFolders() {
    for (const auto& [prefix, folder] : by_prefix) {
      std::error_code ignored;
      std::filesystem::remove_all(folder, ignored);
    }
  }
};

ScratchFolders& Folders() {
  static ScratchFolders folders;
  return folders;
}

}  // namespace

std::string ScratchPath(const std::string& prefix, const std::string& name) {
  ScratchFolders& f = Folders();
  std::lock_guard<std::mutex> lock(f.mutex);
  std::string& folder = f.by_prefix[prefix];
  if (folder.empty()) {
    folder = ::testing::TempDir() + "/forage_" + std::to_string(::getpid()) + "_" + prefix;
    std::filesystem::create_directories(folder);
  }
  return folder + "/" + std::to_string(f.counter++) + "_" + name;
}

}  // namespace forage::test
