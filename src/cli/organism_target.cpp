#include "cli/organism_target.h"

#include <cstdio>
#include <memory>

#include "cli/arguments.h"
#include "store/lineage_store.h"
#include "store/store_queries.h"

namespace forage::cli {

Result<std::string> ResolveOrganismTarget(const std::string& target, const std::string& db) {
  if (target != kBestOrganism) return target;
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(db, store::LineageStore::Mode::kRead);
  if (!s.ok()) return s.status().WithContext("best");
  Result<std::optional<int64_t>> best = store::BestOrganism(**s);
  if (!best.ok()) return best.status();
  if (!*best) {
    return Status::InvalidInput("best: " + db +
                                " holds no validly evaluated organism; evolve first (forage "
                                "evolve --db " +
                                ShellWord(db) + "), or give an organism id or a genome file");
  }
  // On stderr, so that --json output stays one object.
  std::fprintf(stderr,
               "best: organism %lld of %s (the best of its newest experiment's last "
               "generation)\n",
               static_cast<long long>(**best), db.c_str());
  return std::to_string(**best);
}

}  // namespace forage::cli
