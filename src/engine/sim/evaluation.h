// One evaluation (docs/protocol.md sections 2-5): the validity test, then one simulation per
// primary direction (or per random trial), then fitness. A pure function of (genome, spec, physics,
// growth options): the same inputs give the same bits on any thread, in any order.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/brain/wiring.h"
#include "engine/fitness/fitness.h"
#include "engine/genome/genome.h"
#include "engine/genome/growth.h"
#include "engine/sim/evaluation_spec.h"
#include "engine/sim/physics_config.h"
#include "engine/util/named_enum.h"
#include "engine/util/status.h"

namespace forage {

class Creature;

// kImplausible: the plausibility monitor ended the simulation (PhysicsConfig: root speed,
// ground penetration, energy gained while motors hold still); it scores 0 like a divergence.
#define FORAGE_OUTCOMES(X) \
  X(kCompleted, "completed") X(kDiverged, "diverged") X(kImplausible, "implausible")
FORAGE_NAMED_ENUM(Outcome, uint8_t, FORAGE_OUTCOMES)
inline std::string_view Name(Outcome outcome) {
  return EnumName(outcome);
}

struct SimulationResult {
  uint32_t index = 0;
  double direction = 0;         // radians; NaN under random placement
  std::vector<Vec2> foods;      // every food source that appeared, in order
  uint32_t foods_absorbed = 0;  // S
  uint32_t steps = 0;           // T: steps after the activation sequence
  Vec2 first_position{0, 0};    // p_0
  Vec2 last_position{0, 0};     // p_f
  SimulationScore score;        // W_l, W_s, W_r, W
  std::vector<double> log_w_s;
  Outcome outcome = Outcome::kCompleted;
  uint32_t diverged_at_step = 0;  // unless completed: the settle + active step it ended at
  std::string end_reason;         // with Outcome::kImplausible: what was implausible
  uint64_t trajectory_hash = 0;   // XXH3-64 of every body state at every step
  // The running trajectory hash after every kCheckpointInterval steps, so that a replay that
  // differs can say between which steps it first did.
  std::vector<uint64_t> checkpoints;
  // Every food source's episode, for measures of foraging ability: the distance when it
  // appeared, the distance when it was absorbed or the simulation ended, and how long it took.
  struct FoodEpisode {
    double start_distance = 0;
    double end_distance = 0;
    double seconds = 0;
    bool absorbed = false;
  };
  std::vector<FoodEpisode> episodes;
};

inline constexpr uint32_t kCheckpointInterval = 50;

// The activation sequence's length in physics steps: the steps every simulation takes before
// the ones SimulationResult::steps counts.
uint32_t SettleSteps(const EvaluationSpec& spec, const PhysicsConfig& physics);

struct EvaluationResult {
  bool valid = false;
  std::string invalid_reason;  // empty when valid
  double fitness = 0;
  uint64_t trajectory_hash = 0;  // XXH3-64 over the simulations' hashes
  int engine_version = kEngineVersion;
  std::vector<SimulationResult> simulations;
};

// The validity test alone (docs/protocol.md section 2), without simulating: "" when the organism
// is valid, else the reason Evaluate would give. An error only for a genome that cannot be built.
Result<std::string> InvalidReason(const Genome& genome, const EvaluationSpec& spec,
                                  const PhysicsConfig& physics, const GrowthOptions& growth);

// One row per simulated step, for --trace.
struct TraceRow {
  uint32_t sim = 0;
  uint32_t step = 0;  // counts settle and active steps from 1
  double t = 0;       // step * dt
  bool active = false;
  double root_x = 0, root_y = 0, root_z = 0;
  uint32_t food_index = 0;
  double food_x = 0, food_y = 0;
  double distance = 0;
  bool absorbed = false;  // the current food was absorbed at this step
  uint32_t foods_absorbed = 0;
  // The creature after this step, for sinks that record every block (forage watch); valid
  // only during the call.
  const Creature* creature = nullptr;
  // The running trajectory hash after this step: what the simulation's trajectory_hash would
  // be, had it ended here.
  uint64_t trajectory_digest = 0;
};
using TraceSink = std::function<void(const TraceRow&)>;

// The distance in the ground plane that absorption and every food episode measure.
double GroundDistance(const Vec2& a, const Vec2& b);

// Whether anything the genome's brain computes reads a food sensor (under the spec's sensor
// set): when nothing does, the organism moves the same whatever food it is shown, so every
// simulation with the same seed and timers follows one trajectory (foraging maps use this).
// Unknown (nullopt) for an invalid organism or a sensor set other than the built-in one.
std::optional<bool> ReadsFoodSensors(const Genome& genome, const EvaluationSpec& spec,
                                     const GrowthOptions& growth);

// Evaluates `genome`. Fails (without a result) only if ODE's shuffle override is not active,
// since the result would then not be reproducible.
// `knockout` silences neurons or the food sensors of an organism that is valid intact.
Result<EvaluationResult> Evaluate(const Genome& genome, const EvaluationSpec& spec,
                                  const PhysicsConfig& physics, const GrowthOptions& growth,
                                  const TraceSink* trace = nullptr,
                                  const Knockout* knockout = nullptr);

}  // namespace forage
