// The store's database handle, for the store library's own files only. Everything above the
// store (src/run, src/cli) goes through LineageStore and the store's functions, so that the
// schema has one home; tests/build/layers_test.sh checks that nothing outside src/store (and
// the store's own tests) includes this header.
#pragma once

#include "store/lineage_store.h"

namespace forage::store {

class StoreAccess {
 public:
  static Database& Db(LineageStore& store) { return store.db_; }
};

}  // namespace forage::store
