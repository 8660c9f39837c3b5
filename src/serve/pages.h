// The pages of `forage serve`, each built from the store alone (read-only): the store's
// experiments and worlds, an experiment (config, build, runs, the history of its repeats), a
// run (history, a generation's organisms page by page), an organism (birth, parents, children,
// line of descent, mutations, evaluations, genome summary, brain graph, stored measurements), a
// world (census) and a read-only SQL box. Every list is bounded by a page size.
#pragma once

#include <map>
#include <string>

#include "engine/evolve/organism_id.h"
#include "serve/store_reader.h"

namespace forage::serve {

struct Reply {
  int status = 200;
  std::string content_type = "text/html; charset=utf-8";
  std::string body;
  // The page runs its own inline scripts (the 3D viewer); every other page runs none.
  bool runs_script = false;
};

using Query = std::map<std::string, std::string>;  // the request's parameters, decoded

// Rows a list page shows at once, and the most a SQL answer shows.
inline constexpr int64_t kPageRows = 100;
inline constexpr int64_t kSqlRows = 1000;
inline constexpr double kSqlSeconds = 5;

Reply StorePage(const StoreReader& reader);
Reply ExperimentPage(const StoreReader& reader, const std::string& id);
Reply RunPage(const StoreReader& reader, const std::string& id, const Query& query);
// `measure_token`: the token the map and assay forms carry, or "" when the server only reads.
Reply OrganismPage(const StoreReader& reader, const std::string& id,
                   const std::string& measure_token);
Reply WorldPage(const StoreReader& reader, const std::string& id);
Reply SqlPage(const StoreReader& reader, const Query& query);
// A failed status as a page: 404 for what is not in the store, 400 for a malformed request,
// else 500, with its message.
Reply FailedPage(const Status& status);
// A non-negative integer parameter of the query, `fallback` when absent or empty; otherwise
// InvalidInput naming it ("offset=-5: expected a whole number, 0 or more").
Result<int64_t> Parameter(const Query& query, const std::string& name, int64_t fallback);
// The organism id a page path names (a long text cut short in the message).
Result<OrganismId> PageOrganism(const std::string& text);

// 404 naming what was asked for; `status` 400, 404, 405 or 503 with its message.
Reply ErrorPage(int status, const std::string& message);

}  // namespace forage::serve
