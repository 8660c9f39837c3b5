#include "serve/store_reader.h"

#include <sys/stat.h>

#include <map>
#include <memory>

namespace forage::serve {

namespace {

struct Connection {
  std::unique_ptr<store::LineageStore> store;
  dev_t device = 0;
  ino_t inode = 0;
};

}  // namespace

Result<store::LineageStore*> StoreReader::Get() const {
  thread_local std::map<std::string, Connection> connections;  // by path
  struct stat st {};
  if (::stat(path_.c_str(), &st) != 0) {
    connections.erase(path_);
    return Status::NotFound(path_ + ": the store is gone (removed or renamed while serving)");
  }
  Connection& c = connections[path_];
  // Each page reads one snapshot of its own: what a writer committed since the last page (a
  // running evolution, a measurement) is seen.
  if (c.store && c.device == st.st_dev && c.inode == st.st_ino) {
    Result<bool> same_layout = c.store->RenewSnapshot();
    if (same_layout.ok() && *same_layout) return c.store.get();
  }
  c.store.reset();
  Result<std::unique_ptr<store::LineageStore>> opened =
      store::LineageStore::Open(path_, store::LineageStore::Mode::kRead);
  if (!opened.ok()) {
    connections.erase(path_);
    return opened.status();
  }
  c.store = std::move(opened).value();
  c.device = st.st_dev;
  c.inode = st.st_ino;
  return c.store.get();
}

}  // namespace forage::serve
