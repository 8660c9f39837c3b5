// An evaluation's result as one JSON object: what `forage eval --json` prints and what the
// Python module's evaluate() returns, byte for byte (docs/cli.md lists the fields).
#pragma once

#include <string>

#include "engine/sim/evaluation.h"

namespace forage {

// `genome_hash`: the genome's content hash, the object's first field.
std::string EvaluationJson(const EvaluationResult& result, const std::string& genome_hash);

}  // namespace forage
