// Evaluation jobs and results as bytes, for evaluators in other processes (MPI ranks): every
// field, doubles as their bit patterns, so a result decoded on rank 0 is the same bits as one
// computed there. Each result travels with the hash of its genome and of its spec, physics
// and growth options, so a result for the wrong job is caught, not stored.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/sim/evaluator.h"

namespace forage {

// A job with everything it points to, owned.
struct OwnedJob {
  uint64_t id = 0;
  Genome genome;
  uint64_t genome_hash = 0;  // GenomeHash64 of the bytes it arrived as
  EvaluationSpec spec;
  std::optional<Knockout> knockout;
  PhysicsConfig physics;
  GrowthOptions growth;
};

// `genome_hash`, when given, receives the GenomeHash64 of the bytes encoded.
std::string EncodeJob(uint64_t id, const EvaluationJob& job, const PhysicsConfig& physics,
                      const GrowthOptions& growth, uint64_t* genome_hash = nullptr);
Result<OwnedJob> DecodeJob(std::string_view bytes);

std::string EncodeResult(const EvaluationResult& result);
Result<EvaluationResult> DecodeResult(std::string_view bytes);

// XXH3-64 of the genome's canonical bytes, and of the spec with the physics and growth options.
uint64_t GenomeHash64(const Genome& genome);
uint64_t SpecHash64(const EvaluationSpec& spec, const PhysicsConfig& physics,
                    const GrowthOptions& growth);

}  // namespace forage
