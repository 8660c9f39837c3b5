#include "viewer/evaluation_recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/sim/creature.h"

namespace forage::viewer {

namespace {

std::string SimulationLabel(const SimulationResult& s) {
  std::string label = "sim " + std::to_string(s.index);
  if (std::isfinite(s.direction)) {
    char direction[32];
    std::snprintf(direction, sizeof direction, ": %.4f rad", s.direction);
    label += direction;
  }
  return label + ", " + std::to_string(s.foods_absorbed) + " absorbed";
}

// Every frame is kept in memory and in the page: an evaluation whose longest possible run
// would make a page no browser opens is refused before it is simulated.
Status CheckPageSize(const Genome& genome, const EvaluationSpec& spec, const PhysicsConfig& physics,
                     const GrowthOptions& growth) {
  const uint64_t longest =
      uint64_t{spec.simulations()} *
      (SettleSteps(spec, physics) +
       uint64_t{spec.foods_per_simulation} *
           static_cast<uint64_t>(std::max(1.0, std::round(spec.timer / physics.dt))));
  const uint64_t blocks = Grow(genome, growth).blocks.size();
  if (longest * blocks * 7 <= kMaxPageFloats) return Status::Ok();
  return Status::LimitExceeded(
      "the page could hold up to " + std::to_string(longest) + " frames of " +
      std::to_string(blocks) + " blocks, more than a page can carry (" +
      std::to_string(kMaxPageFloats / 7) +
      " block-frames); choose fewer --directions or --foods, or a shorter --timer");
}

}  // namespace

Result<RecordedEvaluation> RecordEvaluation(const Genome& genome, const EvaluationSpec& spec,
                                            const PhysicsConfig& physics,
                                            const GrowthOptions& growth, const Knockout* food_blind,
                                            std::optional<uint32_t> initial_simulation) {
  if (initial_simulation && *initial_simulation >= spec.simulations()) {
    return Status::InvalidInput("--sim " + std::to_string(*initial_simulation) +
                                ": the evaluation has simulations 0.." +
                                std::to_string(spec.simulations() - 1));
  }
  if (Status s = CheckPageSize(genome, spec, physics, growth); !s.ok()) return s;

  RecordedEvaluation out;
  WatchRecording& recording = out.recording;
  recording.dt = physics.dt;
  recording.absorption_radius = spec.absorption_radius;
  std::vector<WatchSimulation> sims(spec.simulations());
  std::vector<std::vector<uint32_t>> absorbed_at(sims.size());
  const TraceSink sink = [&](const TraceRow& row) {
    WatchSimulation& s = sims[row.sim];
    const Creature& c = *row.creature;
    if (s.blocks == 0) {
      s.blocks = c.block_count();
      if (recording.block_sizes.empty()) {
        for (size_t b = 0; b < c.block_count(); ++b)
          recording.block_sizes.push_back(c.BlockSize(b));
      }
    }
    for (size_t b = 0; b < c.block_count(); ++b) {
      for (double v : c.Pose(b)) s.poses.push_back(static_cast<float>(v));
    }
    if (!row.active) s.settle_steps = row.step;
    if (row.absorbed) absorbed_at[row.sim].push_back(row.step);
  };
  Result<EvaluationResult> result = Evaluate(genome, spec, physics, growth, &sink, food_blind);
  if (!result.ok()) return result.status();
  if (!result->valid) {
    return Status::InvalidInput("the organism is invalid and was never simulated: " +
                                result->invalid_reason);
  }
  recording.fitness = result->fitness;
  recording.initial_simulation = initial_simulation.value_or(0);
  if (!initial_simulation) {
    for (size_t k = 0; k < result->simulations.size(); ++k) {
      if (result->simulations[k].foods_absorbed > 0) {
        recording.initial_simulation = static_cast<uint32_t>(k);
        break;
      }
    }
  }
  for (size_t k = 0; k < sims.size(); ++k) {
    const SimulationResult& r = result->simulations[k];
    WatchSimulation& s = sims[k];
    s.label = SimulationLabel(r);
    s.score = r.score.w;
    for (size_t f = 0; f < r.foods.size(); ++f) {
      WatchFood food;
      food.x = r.foods[f][0];
      food.y = r.foods[f][1];
      food.appear_step = f == 0 ? s.settle_steps + 1 : absorbed_at[k][f - 1];  // at activation
      if (f < absorbed_at[k].size()) food.absorbed_at = absorbed_at[k][f];
      s.foods.push_back(food);
    }
  }
  recording.simulations = std::move(sims);
  out.result = std::move(result).value();
  return out;
}

bool CheckAgainstStore(WatchRecording& recording, const std::string& simulated_hash,
                       const std::string& stored_hash, const std::string& where) {
  const bool same = simulated_hash == stored_hash;
  recording.check = same ? "trajectory " + simulated_hash + " matches the store (" + where + ")"
                         : "the trajectory differs from the store (stored " + stored_hash +
                               ", simulated " + simulated_hash + ")";
  recording.check_failed = !same;
  return same;
}

}  // namespace forage::viewer
