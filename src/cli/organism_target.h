// "best" where a command takes an organism: the store's best organism (store::BestOrganism),
// resolved in one place so that map, profile, knockout, assay, watch, show, lineage and eval
// all mean the same organism by it.
#pragma once

#include <string>

#include "engine/util/status.h"

namespace forage::cli {

// The keyword; a genome file of that name is given as ./best.
inline constexpr const char* kBestOrganism = "best";

// `target` unchanged unless it is "best"; then the decimal id of the best organism of the store
// at `db`, or an error naming the store when there is none or it holds no valid evaluation.
Result<std::string> ResolveOrganismTarget(const std::string& target, const std::string& db);

}  // namespace forage::cli
