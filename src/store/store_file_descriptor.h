// One descriptor per store file, kept open until the process exits. Closing any descriptor of
// a file drops every POSIX lock the process holds on it, SQLite's included: a reader's lock on
// a WAL store is what tells another process's closing connection that it is not the last, and
// without it that close deletes the WAL index under the reader, which then never sees a
// commit again (forage serve reads a store while measuring into it). So forage reads a store's
// header and takes the writer's lock on the store file through this descriptor, and never
// closes one.
#pragma once

#include <string>

#include "engine/util/status.h"

namespace forage::store {

// The process's descriptor of the file `path` names (opened read-only on first use).
Result<int> StoreFileDescriptor(const std::string& path);

// The exclusive lock on the store file a writer holds (flock on the shared descriptor), refused
// when another process holds it or a writer of this process does (through any path to it).
Status LockStoreFileExclusively(const std::string& path, int* descriptor);
void UnlockStoreFile(int descriptor);

}  // namespace forage::store
