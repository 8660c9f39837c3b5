// The fitness functions of docs/protocol.md section 5, as pure functions of what a simulation
// recorded, computed in log space where products could overflow.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/sim/evaluation_spec.h"

namespace forage {

// Accumulates log W_s = sum over steps of log(1 + delta_d / 2^s) for food s (1-based), with
// delta_d = d(t-1) - d(t), positive when approaching.
class ApproachReward {
 public:
  ApproachReward(uint32_t food_number, double initial_distance);
  void Step(double distance);
  double log_reward() const { return log_reward_; }
  uint32_t steps() const { return steps_; }
  double last_distance() const { return last_distance_; }

 private:
  double scale_;  // 2^s
  double last_distance_;
  double log_reward_ = 0.0;
  uint32_t steps_ = 0;
};

// What fitness needs from one simulation.
struct SimulationRecord {
  std::vector<double> log_w_s;  // per food source that appeared, in order
  uint32_t absorbed = 0;        // S
  uint32_t active_steps = 0;    // T, steps after the activation sequence
  Vec2 first_position{0, 0};    // p_0, ground plane
  Vec2 last_position{0, 0};     // p_f
  bool diverged = false;        // a diverged simulation scores 0
};

struct SimulationScore {
  double w_l = 0;           // C * min(|p_f - p_0|, 1), C = 100
  std::vector<double> w_s;  // exp(log W_s) per food source
  double w_r = 0;           // S * (1 + 10 S / T)^T
  double w = 0;             // W under the chosen fitness
  double log_w = 0;         // log W (-inf when W = 0)
};

inline constexpr double kLocomotionScale = 100.0;  // C of W_l

class FitnessFunction;  // fitness_function.h

// The parts (W_l, W_s, W_r), then W under `fitness`.
SimulationScore ScoreSimulation(const SimulationRecord& record, const FitnessFunction& fitness);
// log W_r = log S + T log(1 + 10 S / T); -inf without an absorption.
double LogWr(const SimulationRecord& record);

// The organism's fitness under `fitness` ((a), (b): geometric mean of W over the simulations,
// 0 if any is 0; (c): total absorbed).
double CombineScores(const std::vector<SimulationScore>& scores,
                     const std::vector<SimulationRecord>& records, const FitnessFunction& fitness);

}  // namespace forage
