// An organism's brain as a figure: the sensors some neuron or effector reads (left), its neurons
// by block (middle), its effectors by joint (right), and every connection between them, blue
// for a positive weight, orange for a negative one, thicker when stronger.
#pragma once

#include <string>
#include <vector>

#include "engine/brain/wiring.h"
#include "figure/figure.h"

namespace forage::serve {

// `food_slots`: the sensor slots that read the food (labelled so).
figure::Figure BrainGraph(const Wiring& wiring, const std::vector<uint32_t>& food_slots);

}  // namespace forage::serve
