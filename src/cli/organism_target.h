// "best" where a command takes an organism: the store's best organism (store::BestOrganism),
// resolved in one place so that map, profile, knockout, assay, watch, show, lineage and eval
// all mean the same organism by it.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "cli/eval_spec_options.h"
#include "engine/util/status.h"
#include "run/stored_evaluation.h"

namespace forage::cli {

// The keyword; a genome file of that name is given as ./best.
inline constexpr const char* kBestOrganism = "best";

// `target` unchanged unless it is "best"; then the decimal id of the best organism of the store
// at `db`, or an error naming the store when there is none or it holds no valid evaluation.
Result<std::string> ResolveOrganismTarget(const std::string& target, const std::string& db);

// Organism `id`'s stored evaluation in `generation` (text of --generation; empty: its latest),
// read from the store at `db`, with the evaluation options `command` was given laid over its
// protocol (OverrideSpec; the flags that changed it in `changed`): what eval --organism and
// watch of a stored organism simulate.
Result<run::StoredEvaluation> StoredEvaluationUnder(const std::string& db, OrganismId id,
                                                    const std::string& generation,
                                                    const CLI::App& command,
                                                    const SpecOptions& options,
                                                    std::string* changed);

}  // namespace forage::cli
