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

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// log(e^a + e^b) without overflow.
double LogAddExp(double a, double b) {
  if (a == kMinusInfinity) return b;
  if (b == kMinusInfinity) return a;
  const double high = std::max(a, b), low = std::min(a, b);
  return high + det::Log1p(det::Exp(low - high));
}

}  // namespace

SimulationScore ScoreSimulation(const SimulationRecord& r, FitnessKind kind) {
  SimulationScore s;
  for (double log_w : r.log_w_s) s.w_s.push_back(det::Exp(log_w));
  s.log_w = kMinusInfinity;
  if (r.diverged) return s;
  const double dx = r.last_position[0] - r.first_position[0];
  const double dy = r.last_position[1] - r.first_position[1];
  s.w_l = kLocomotionScale * std::min(std::sqrt(dx * dx + dy * dy), 1.0);
  double log_w_r = kMinusInfinity;
  if (r.absorbed > 0 && r.active_steps > 0) {
    const double S = r.absorbed, T = r.active_steps;
    log_w_r = det::Log(S) + T * det::Log1p(10.0 * S / T);
    s.w_r = det::Exp(log_w_r);
  }
  if (kind == FitnessKind::kC) {
    s.w = r.absorbed;
    s.log_w = r.absorbed > 0 ? det::Log(s.w) : kMinusInfinity;
    return s;
  }
  // W = W_l * prod W_s + W_r, formed in log space: the product can exceed any double.
  double log_approach = s.w_l > 0 ? det::Log(s.w_l) : kMinusInfinity;
  for (size_t i = kind == FitnessKind::kB ? 1 : 0; i < r.log_w_s.size(); ++i) {
    log_approach += r.log_w_s[i];
  }
  if (std::isnan(log_approach)) log_approach = kMinusInfinity;  // 0 * inf: a W_s of 0
  s.log_w = LogAddExp(log_approach, log_w_r);
  s.w = det::Exp(s.log_w);
  return s;
}

double CombineScores(const std::vector<SimulationScore>& scores,
                     const std::vector<SimulationRecord>& records, FitnessKind kind) {
  if (kind == FitnessKind::kC) {
    double total = 0;
    for (const SimulationRecord& r : records) total += r.diverged ? 0 : r.absorbed;
    return total;
  }
  if (scores.empty()) return 0;
  double sum = 0;
  for (const SimulationScore& s : scores) {
    if (s.log_w == kMinusInfinity) return 0;
    sum += s.log_w;
  }
  return det::Exp(sum / static_cast<double>(scores.size()));
}

}  // namespace forage
