// What one evaluation of an organism consists of (docs/protocol.md sections 3-5): the food
// protocol, the timers and the fitness function. Together with the genome bytes, the physics config
// and the seed it determines the result bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/util/named_enum.h"
#include "engine/util/status.h"

namespace forage {

// Bumped whenever a change alters any simulated trajectory or fitness bit; stored with every
// result so that replays can tell a changed engine from a changed store.
// 2: Differentiate looks one physics step back (it never reached an effector at 2 brain
// updates per step); Smooth's rate is per 0.01 s of brain time.
// 3: every elementary function, forage's and ODE's libm imports, is SLEEF's CPU-independent
// pure-C code (1 ulp) instead of hand-written kernels and the CPU's libm variant.
// 4: map cells and profile trials end once their last food is absorbed (end_when_decided):
// their values are unchanged bit for bit, their trajectory hashes cover fewer steps. Evolution's
// evaluations are unchanged from 3.
// 5: the first food of a simulation is placed from the root's position when the brain takes
// control, not at birth (a body that falls toward its food gains nothing), and all simulations of
// an evaluation share one solver shuffle seed. Experiments of engine 4 and before replay with
// their own protocol (FoodAnchor::kBirth, ShuffleScope::kSimulation: LegacyProtocol).
inline constexpr int kEngineVersion = 5;

// What the first food of a simulation is placed relative to (docs/protocol.md section 3).
// activation: the root's position when the brain takes control (engine 5 on); birth: the
// root's position at birth, before the activation sequence (engine <= 4).
#define FORAGE_FOOD_ANCHORS(X) X(kActivation, "activation") X(kBirth, "birth")
FORAGE_NAMED_ENUM(FoodAnchor, uint8_t, FORAGE_FOOD_ANCHORS)
// Which simulations share one seed for ODE's solver row shuffle.
// evaluation: every simulation of an evaluation (a food-blind body moves the same in each);
// simulation: each simulation its own (engine <= 4).
#define FORAGE_SHUFFLE_SCOPES(X) X(kEvaluation, "evaluation") X(kSimulation, "simulation")
FORAGE_NAMED_ENUM(ShuffleScope, uint8_t, FORAGE_SHUFFLE_SCOPES)
inline std::string_view Name(FoodAnchor anchor) {
  return EnumName(anchor);
}
inline std::string_view Name(ShuffleScope scope) {
  return EnumName(scope);
}

struct EvaluationSpec {
  // A registered fitness function (fitness_function.h): "a", "b", "c" or a plugin's.
  std::string fitness = "a";
  // K: directional placement runs one simulation per primary direction 2*pi*i/K; random
  // placement runs K simulations.
  uint32_t directions = 4;
  uint32_t foods_per_simulation = 3;
  // A registered food placement (food_placement.h): "directional", "random", "fixed" (the
  // foods at `fixed_foods`, each relative to where the organism is when it appears: maps),
  // or a plugin's.
  std::string placement = "directional";
  // A registered sensor set (sensor_set.h): "paper", the paper's sensors.
  std::string sensors = "paper";
  double noise = 0.001;              // fraction of food_distance, per axis
  double food_distance = 10.0;       // m
  double absorption_radius = 2.0;    // m, in the ground plane
  double timer = 10.0;               // s to reach each food source
  double settle_time = 2.0;          // s of the activation sequence (brain off, motors holding)
  double random_half_width = 10.0;   // random placement: half the side of the square
  double random_min_distance = 4.0;  // random placement: no food closer than this
  uint64_t food_seed = 0;            // the generation's food draw (noise and random placement)
  std::vector<std::array<double, 2>> fixed_foods;  // "fixed" only: one offset per food
  // Maps and profiles: a simulation ends at the step its last food is absorbed, since no later
  // step can change an episode or the count absorbed. Never set by an experiment: fitness
  // functions read the last position, which the remaining steps still move.
  bool end_when_decided = false;
  FoodAnchor first_food_from = FoodAnchor::kActivation;
  ShuffleScope shuffle = ShuffleScope::kEvaluation;

  uint32_t simulations() const { return directions; }
};

// The protocol of engine 4 and before, for replaying what it stored: the first food placed at
// birth, a shuffle seed per simulation.
void ApplyLegacyProtocol(EvaluationSpec& spec);

// Ok, or a message naming the first offending value and what was expected.
Status Validate(const EvaluationSpec& spec);

using Vec2 = std::array<double, 2>;

// The position of food `food` (0-based) of simulation `sim`, placed relative to `organism`
// (the root's ground-plane position when the food appears). A pure function of the spec.
Vec2 PlaceFood(const EvaluationSpec& spec, uint32_t sim, uint32_t food, const Vec2& organism);

// The primary direction of simulation `sim` under directional placement, radians.
double PrimaryDirection(const EvaluationSpec& spec, uint32_t sim);
// The direction the spec's placement gives simulation `sim` (NaN when it has none).
double SimulationDirection(const EvaluationSpec& spec, uint32_t sim);

}  // namespace forage
