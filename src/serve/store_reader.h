// One store read by every request thread of the server: each thread keeps its own read-only
// connection, opened on first use, renews its snapshot for each page (so that a page sees what
// was committed before it was asked for, and agrees with itself), and opens the file again when
// the path names another file (the store was replaced) or its schema changed. A store removed while
// serving is an error each page says, never served from memory.
#pragma once

#include <string>

#include "engine/util/status.h"
#include "store/lineage_store.h"

namespace forage::serve {

class StoreReader {
 public:
  explicit StoreReader(std::string path) : path_(std::move(path)) {}
  StoreReader(const StoreReader&) = delete;
  StoreReader& operator=(const StoreReader&) = delete;

  // The calling thread's connection to the file now at the path, its snapshot renewed.
  Result<store::LineageStore*> Get() const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace forage::serve
