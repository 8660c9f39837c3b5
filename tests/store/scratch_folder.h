// A folder of scratch files for one test process, removed with everything in it when the process
// exits, so that stores, their -wal, -shm and .lock files never pile up in the temp folder.
#pragma once

#include <string>

namespace forage::test {

// A fresh path `<temp>/forage_<pid>_<prefix>/<n>_<name>` (n counts up), inside a folder that
// is made on first use and removed at exit.
std::string ScratchPath(const std::string& prefix, const std::string& name);

}  // namespace forage::test
