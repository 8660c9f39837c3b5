// Structural validity of a genome, independent of any description: every value finite and
// physically meaningful, every reference in bounds, every count within the hard limits.
// Decoders run it on everything they read; variation operators keep it true by construction.
#pragma once

#include <string>

#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/util/status.h"

namespace forage {

// Where a reference is read from: a node, or the global group (which reads relative to the
// root block).
struct ReferenceContext {
  const BlockNode* node = nullptr;  // the node holding the reference; the root for globals
  size_t global_count = 0;
};

// Ok, or a message naming the first offending site ("node[2].connection[0].to: ...").
Status CheckGenome(const Genome& genome);

// Whether one reference is in bounds in its context; `why` says what is wrong when not.
bool IsValidReference(const Input& input, const ReferenceContext& context, std::string* why);

// Whether every value lies in the description's declared ranges and every count within its
// limits; the message names the first site that does not. Variation operators guarantee it
// for genomes they produce from genomes that satisfy it.
Status CheckGenomeAgainst(const Genome& genome, const Description& description);

}  // namespace forage
