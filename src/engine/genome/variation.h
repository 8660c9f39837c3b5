// The variation operators of docs/protocol.md section 6. Each takes its randomness from one keyed
// stream, so a child is a pure function of its parents, the description and the stream's
// name. From genomes that satisfy CheckGenomeAgainst(description) each produces a genome
// that does too.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/genome/mutation_event.h"
#include "engine/rng/philox_stream.h"

namespace forage {

// A random genome: node count, fields, connections and neurons from their initial
// distributions; every node is made reachable from the root.
Genome RandomGenome(const Description& d, RandomStream& stream);

struct MutationResult {
  std::vector<MutationEvent> events;  // in the order they were applied
  uint32_t sites = 0;                 // field sites visited in the per-site pass
  uint32_t sites_hit = 0;  // of those, how many drew a mutation (a hit may leave the value)
};

// One mutation pass: every field site mutates with its per-site rate, then elements are
// removed and added with the parts' structural rates, then unreachable nodes are collected
// and dangling references redrawn.
MutationResult Mutate(Genome& genome, const Description& d, RandomStream& stream);

struct RecombinationResult {
  Genome child;
  std::vector<MutationEvent>
      events;  // what the splice changed beyond copying: redirections, collections, repairs
};

// Sims' crossover: the parents' node lists are aligned and the child takes the first
// parent's nodes before a random cut and the second's from it on (likewise the global
// neurons), then dangling targets and references are repaired.
RecombinationResult Crossover(const Genome& first, const Genome& second, const Description& d,
                              RandomStream& stream);

// Sims' grafting: a copy of the first parent has one random connection redirected into a
// copy of the second parent's graph, which is appended; what is no longer reachable is
// removed and the node limit enforced.
RecombinationResult Graft(const Genome& first, const Genome& second, const Description& d,
                          RandomStream& stream);

}  // namespace forage
