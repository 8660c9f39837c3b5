// A fitness function: how one simulation's record becomes its W, and how an organism's
// simulations combine into its fitness. The paper's (a), (b) and (c) are built-ins registered
// under those names; a plugin registers more (docs/plugins.md). The parts every simulation
// reports whatever the function (W_l, W_s per food, W_r) are computed by the engine before
// the function is asked, so the simulations table means the same under any of them.
#pragma once

#include <string_view>
#include <vector>

#include "engine/fitness/fitness.h"
#include "engine/plugin/registry.h"

namespace forage {

class FitnessFunction {
 public:
  virtual ~FitnessFunction() = default;
  // Sets score.w and score.log_w (log W, -inf when W = 0) from the record and the parts
  // already in `score`. A diverged simulation arrives with its parts at 0.
  virtual void ScoreSimulation(const SimulationRecord& record, SimulationScore& score) const = 0;
  // The organism's fitness from its simulations, in simulation order.
  virtual double Combine(const std::vector<SimulationScore>& scores,
                         const std::vector<SimulationRecord>& records) const = 0;
};

// The process's fitness functions, the built-ins registered on first use.
Registry<FitnessFunction>& FitnessFunctions();

// The function `name` resolves to, or nullptr.
const FitnessFunction* FindFitnessFunction(std::string_view name);

}  // namespace forage
