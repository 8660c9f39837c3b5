// The pages of `forage serve`, each built from the store alone (read-only): the store's
// experiments and worlds, an experiment (config, build, runs, the history of its repeats), a
// run (history, a generation's organisms page by page), an organism (birth, parents, children,
// line of descent, mutations, evaluations, genome summary, brain graph, stored measurements), a
// world (census) and a read-only SQL box. Every list is bounded by a page size.
#pragma once

#include <map>
#include <string>

#include "serve/store_reader.h"

namespace forage::serve {

struct Reply {
  int status = 200;
  std::string content_type = "text/html; charset=utf-8";
  std::string body;
};

using Query = std::map<std::string, std::string>;  // the request's parameters, decoded

// Rows a list page shows at once, and the most a SQL answer shows.
inline constexpr int64_t kPageRows = 100;
inline constexpr int64_t kSqlRows = 1000;
inline constexpr double kSqlSeconds = 5;

Reply StorePage(const StoreReader& reader);
Reply ExperimentPage(const StoreReader& reader, const std::string& id);
Reply RunPage(const StoreReader& reader, const std::string& id, const Query& query);
Reply OrganismPage(const StoreReader& reader, const std::string& id);
Reply WorldPage(const StoreReader& reader, const std::string& id);
Reply SqlPage(const StoreReader& reader, const Query& query);
// 404 naming what was asked for; `status` 400, 404, 405 or 503 with its message.
Reply ErrorPage(int status, const std::string& message);

}  // namespace forage::serve
