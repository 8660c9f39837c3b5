// Structural edits that keep a genome's references meaning what they meant: removing an
// element renumbers the references past it, and marks the references to it as dangling so
// that RepairReferences redraws them (and records that it did).
#pragma once

#include <vector>

#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/genome/mutation_event.h"
#include "engine/rng/philox_stream.h"

namespace forage {

// An index or branch that refers to a removed element; never valid.
inline constexpr uint32_t kDangling = 0xFFFFFFFFu;

void RemoveNeuron(Genome& genome, size_t node, size_t neuron);
void RemoveGlobalNeuron(Genome& genome, size_t neuron);
void RemoveConnection(Genome& genome, size_t node, size_t connection);
// Removes node `node` (never the root) and every connection into it.
void RemoveNode(Genome& genome, size_t node);

// Removes the nodes no connection path reaches from the root, highest index first.
void CollectUnreachable(Genome& genome, std::vector<MutationEvent>* events);

// Redraws every reference that is not valid in its context (dangling, or made invalid by a
// changed count), in genome order.
void RepairReferences(Genome& genome, const Description& d, RandomStream& stream,
                      std::vector<MutationEvent>* events);

// Redraws every connection target beyond the last node.
void RepairTargets(Genome& genome, RandomStream& stream, std::vector<MutationEvent>* events);

// Drops nodes past the description's node limit (highest first), then collects.
void EnforceNodeLimit(Genome& genome, const Description& d, std::vector<MutationEvent>* events);

}  // namespace forage
