#include "engine/fitness/fitness.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/math/det_math.h"

namespace forage {

ApproachReward::ApproachReward(uint32_t food_number, double initial_distance)
    : scale_(std::ldexp(1.0, static_cast<int>(std::min<uint32_t>(food_number, 1000)))),
      last_distance_(initial_distance) {}

void ApproachReward::Step(double distance) {
  const double delta = last_distance_ - distance;
  // log(1 + delta / 2^s); a factor at or below 0 (receding by 2^s m in one step, which only
  // a broken simulation does) makes W_s = 0.
  log_reward_ += det::Log1p(std::max(delta / scale_, -1.0));
  last_distance_ = distance;
  ++steps_;
}

SimulationScore ScoreSimulation(const SimulationRecord& r, FitnessKind kind) {
  SimulationScore s;
  for (double log_w : r.log_w_s) s.w_s.push_back(det::Exp(log_w));
  if (r.diverged) {
    s.log_w = -std::numeric_limits<double>::infinity();
    return s;
  }
  const double dx = r.last_position[0] - r.first_position[0];
  const double dy = r.last_position[1] - r.first_position[1];
  s.w_l = kLocomotionScale * std::min(std::sqrt(dx * dx + dy * dy), 1.0);
  if (r.absorbed > 0 && r.active_steps > 0) {
    const double S = r.absorbed, T = r.active_steps;
    s.w_r = S * det::Exp(T * det::Log1p(10.0 * S / T));
  }
  if (kind == FitnessKind::kC) {
    s.w = r.absorbed;
  } else {
    double log_product = 0;
    for (size_t i = kind == FitnessKind::kB ? 1 : 0; i < r.log_w_s.size(); ++i)
      log_product += r.log_w_s[i];
    s.w = s.w_l * det::Exp(log_product) + s.w_r;
  }
  s.log_w = s.w > 0 ? det::Log(s.w) : -std::numeric_limits<double>::infinity();
  return s;
}

double CombineScores(const std::vector<SimulationScore>& scores,
                     const std::vector<SimulationRecord>& records, FitnessKind kind) {
  if (kind == FitnessKind::kC) {
    double total = 0;
    for (size_t i = 0; i < records.size(); ++i)
      total += records[i].diverged ? 0 : records[i].absorbed;
    return total;
  }
  if (scores.empty()) return 0;
  double sum = 0;
  for (const SimulationScore& s : scores) {
    if (!(s.w > 0)) return 0;
    sum += s.log_w;
  }
  return det::Exp(sum / static_cast<double>(scores.size()));
}

}  // namespace forage
