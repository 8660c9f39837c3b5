#include "cli/organism_target.h"

#include <cstdio>
#include <memory>
#include <optional>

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

Result<run::StoredEvaluation> StoredEvaluationUnder(const std::string& db, OrganismId id,
                                                    const std::string& generation,
                                                    const CLI::App& command,
                                                    const SpecOptions& options,
                                                    std::string* changed) {
  std::optional<int64_t> chosen;
  if (!generation.empty()) {
    Result<uint64_t> g = Integer("--generation", generation, 0, INT64_MAX);
    if (!g.ok()) return g.status();
    chosen = static_cast<int64_t>(*g);
  }
  Result<std::unique_ptr<store::LineageStore>> store =
      store::LineageStore::Open(db, store::LineageStore::Mode::kRead);
  if (!store.ok()) return store.status();
  Result<run::StoredEvaluation> e = run::LoadStoredEvaluation(**store, id, chosen);
  if (!e.ok()) return e.status();
  Result<EvaluationSpec> spec = OverrideSpec(command, options, e->spec, changed);
  if (!spec.ok()) return spec.status();
  e->spec = *spec;
  return e;
}

}  // namespace forage::cli
