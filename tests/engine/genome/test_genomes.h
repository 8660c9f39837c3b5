// Genomes written by hand for tests: small enough to compute their growth on paper.
#pragma once

#include <string>

#include "engine/genome/description.h"
#include "engine/genome/genome.h"

namespace forage::test {

// A root box 2 x 1 x 0.5 m with one neuron, and one child node (1 x 0.5 x 0.5 m, hinge)
// attached at the centre of the root's +x face.
Genome TwoBlocks();

// TwoBlocks written in the text form, with comments and without a hash line.
std::string TwoBlocksText();

// tests/data/reference-walker.genome, the walker every golden value is measured on.
Genome ReferenceWalker();
// tests/data/demo-forager.genome: a built-in demo organism evolved further to reach food; its
// brain reads the food sensors and its approach depends on them (the steering assay's p is
// below 0.01), but it approaches food in only 3 of 8 directions: by the assay, not a steerer.
Genome DemoForager();

// tests/data/stage1-steerer.genome: evolved with the paper's stage 1 settings under engine 5; the
// steering assay passes it (its file says how it was made).
Genome Stage1Steerer();

// A description file shipped in descriptions/, parsed once ("ctrnn-walker.desc").
const Description& ShippedDescription(const std::string& file);

// A connection from `from` to `to` at the centre of `face`, unscaled, unreflected.
Connection Attach(uint32_t to, Face face);

}  // namespace forage::test
