// Random draws of genome elements from a description: the primitives that the random
// genome, mutation and recombination share. Every draw comes from the given stream in a
// fixed order, so the result is a function of the stream's name alone.
#pragma once

#include <optional>

#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/genome/genome_check.h"
#include "engine/rng/philox_stream.h"

namespace forage {

// A real or int field's value from its initial distribution, clamped to its range.
double DrawValue(RandomStream& stream, const FieldSpec& spec);
// A choice field's option index by the option weights. With `other_than`, that option is
// excluded; returns it unchanged when no other option has weight.
size_t DrawOption(RandomStream& stream, const FieldSpec& spec,
                  std::optional<size_t> other_than = std::nullopt);

// A node's own fields; no connections or neurons, constant effectors.
BlockNode DrawNodeFields(RandomStream& stream, const Description& d);
Connection DrawConnection(RandomStream& stream, const Description& d, uint32_t to);

// A declared neuron type by weight, excluding `other_than` when another has weight.
NeuronType DrawNeuronType(RandomStream& stream, const Description& d,
                          std::optional<NeuronType> other_than = std::nullopt);
// A neuron's type and parameters, without inputs.
Neuron DrawNeuronShape(RandomStream& stream, const Description& d);
// The parameters of `type` drawn from its declaration.
std::vector<double> DrawParams(RandomStream& stream, const Description& d, NeuronType type);

// A reference (kind, scope, branch, index; weight 0) that is valid in `context`, drawn with
// the kind and scope weights of `part` (input or effector).
Input DrawReference(RandomStream& stream, const Description& d, const PartSpec& part,
                    const ReferenceContext& context);
// A reference plus a weight drawn from the part's weight field.
Input DrawInput(RandomStream& stream, const Description& d, const PartSpec& part,
                const ReferenceContext& context);

// Brings a neuron's inputs to a count its type accepts (the initial count for a new
// variadic neuron), drawing new inputs as needed.
void FillInputs(RandomStream& stream, const Description& d, Neuron& neuron,
                const ReferenceContext& context, bool fresh);

}  // namespace forage
