// Food placement as a component (docs/plugins.md): where each food source of a simulation
// appears. `directional` (one simulation per primary direction, the paper's protocol),
// `random` (a square around the organism) and `fixed` (given offsets: foraging maps) are
// built-ins registered the same way a plugin registers its own.
#pragma once

#include <string_view>

#include "engine/plugin/registry.h"
#include "engine/rng/philox_stream.h"
#include "engine/sim/evaluation_spec.h"

namespace forage {

class FoodPlacement {
 public:
  virtual ~FoodPlacement() = default;
  // Food `food` (0-based) of simulation `sim`, relative to `organism` (the root's ground
  // position when the food appears). `stream` is this food's own keyed draw (the food seed,
  // the simulation and the food), so every organism of a generation gets the same draws.
  virtual Vec2 Place(const EvaluationSpec& spec, uint32_t sim, uint32_t food, const Vec2& organism,
                     RandomStream& stream) const = 0;
  // The simulation's direction in radians, or NaN when it has none.
  virtual double Direction(const EvaluationSpec& spec, uint32_t sim) const = 0;
  // Ok, or what the spec lacks for this placement.
  virtual Status Check(const EvaluationSpec& spec) const = 0;
};

// The process's food placements, the built-ins registered on first use.
Registry<FoodPlacement>& FoodPlacements();
const FoodPlacement* FindFoodPlacement(std::string_view name);

}  // namespace forage
