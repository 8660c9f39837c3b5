// One evaluation simulated again with every block's pose kept at every step: what a watch page
// shows. `forage watch` and `forage serve` record the same way, so the page of a stored
// organism is the same bytes from either.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "engine/brain/wiring.h"
#include "engine/genome/genome.h"
#include "engine/genome/growth.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/evaluation_spec.h"
#include "engine/sim/physics_config.h"
#include "engine/util/status.h"
#include "viewer/watch_page.h"

namespace forage::viewer {

// 16 M floats: 64 MB of poses, an 85 MB page; the paper's longest protocol (6 simulations of
// 3 foods, 60 s timers) of a 20-block creature needs 7.6 M.
inline constexpr uint64_t kMaxPageFloats = 16'000'000;

struct RecordedEvaluation {
  WatchRecording recording;  // its title, check and food-blind note left to the caller
  EvaluationResult result;
};

// Simulates the evaluation (its food sensors ablated by `food_blind`, when given) and records
// it. The page opens on `initial_simulation`, or without one on the first simulation that
// absorbs food, else 0. Refused before simulating: a simulation the evaluation does not have,
// an evaluation whose longest possible run is more than a page can carry; after: an organism
// that is invalid and so never simulated.
Result<RecordedEvaluation> RecordEvaluation(const Genome& genome, const EvaluationSpec& spec,
                                            const PhysicsConfig& physics,
                                            const GrowthOptions& growth, const Knockout* food_blind,
                                            std::optional<uint32_t> initial_simulation);

// Compares the simulated trajectory with the stored one and says so in the page: "trajectory
// H matches the store (`where`)", or how they differ. True when they match.
bool CheckAgainstStore(WatchRecording& recording, const std::string& simulated_hash,
                       const std::string& stored_hash, const std::string& where);

}  // namespace forage::viewer
