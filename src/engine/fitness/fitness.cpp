#include "engine/fitness/fitness.h"

#include "engine/fitness/fitness_function.h"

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

SimulationScore ScoreSimulation(const SimulationRecord& r, const FitnessFunction& fitness) {
  SimulationScore s;
  for (double log_w : r.log_w_s) s.w_s.push_back(det::Exp(log_w));
  s.log_w = kMinusInfinity;
  if (r.diverged) return s;
  const double dx = r.last_position[0] - r.first_position[0];
  const double dy = r.last_position[1] - r.first_position[1];
  s.w_l = kLocomotionScale * std::min(std::sqrt(dx * dx + dy * dy), 1.0);
  if (r.absorbed > 0 && r.active_steps > 0) s.w_r = det::Exp(LogWr(r));
  fitness.ScoreSimulation(r, s);
  return s;
}

double LogWr(const SimulationRecord& r) {
  if (r.absorbed == 0 || r.active_steps == 0) return kMinusInfinity;
  const double S = r.absorbed, T = r.active_steps;
  return det::Log(S) + T * det::Log1p(10.0 * S / T);
}

namespace {

// W = W_l * prod W_s + W_r, formed in log space: the product can exceed any double. (b) leaves
// the first food's W_s out.
class ApproachFitness : public FitnessFunction {
 public:
  explicit ApproachFitness(size_t first_food) : first_food_(first_food) {}
  void ScoreSimulation(const SimulationRecord& r, SimulationScore& s) const override {
    if (r.diverged) return;
    double log_approach = s.w_l > 0 ? det::Log(s.w_l) : kMinusInfinity;
    for (size_t i = first_food_; i < r.log_w_s.size(); ++i) log_approach += r.log_w_s[i];
    if (std::isnan(log_approach)) log_approach = kMinusInfinity;  // 0 * inf: a W_s of 0
    s.log_w = LogAddExp(log_approach, LogWr(r));
    s.w = det::Exp(s.log_w);
  }
  // The geometric mean of W over the simulations (0 if any is 0).
  double Combine(const std::vector<SimulationScore>& scores,
                 const std::vector<SimulationRecord>&) const override {
    if (scores.empty()) return 0;
    double sum = 0;
    for (const SimulationScore& s : scores) {
      if (s.log_w == kMinusInfinity) return 0;
      sum += s.log_w;
    }
    return det::Exp(sum / static_cast<double>(scores.size()));
  }

 private:
  size_t first_food_;
};

// (c): W = S per simulation, and the total absorbed over the simulations.
class AbsorbedFitness : public FitnessFunction {
 public:
  void ScoreSimulation(const SimulationRecord& r, SimulationScore& s) const override {
    if (r.diverged) return;
    s.w = r.absorbed;
    s.log_w = r.absorbed > 0 ? det::Log(s.w) : kMinusInfinity;
  }
  double Combine(const std::vector<SimulationScore>&,
                 const std::vector<SimulationRecord>& records) const override {
    double total = 0;
    for (const SimulationRecord& r : records) total += r.diverged ? 0 : r.absorbed;
    return total;
  }
};

}  // namespace

Registry<FitnessFunction>& FitnessFunctions() {
  static Registry<FitnessFunction>* registry = [] {
    auto* r = new Registry<FitnessFunction>();  // never destroyed: plugins may outlive main
    r->RegisterBuiltin(
        "a", "W = W_l x prod W_s + W_r per simulation; geometric mean (docs/protocol.md 5)",
        std::make_shared<ApproachFitness>(0));
    r->RegisterBuiltin("b", "as (a) without the first food's W_s",
                       std::make_shared<ApproachFitness>(1));
    r->RegisterBuiltin("c", "W = S per simulation; total foods absorbed",
                       std::make_shared<AbsorbedFitness>());
    return r;
  }();
  return *registry;
}

const FitnessFunction* FindFitnessFunction(std::string_view name) {
  return FitnessFunctions().FindComponent(name);
}

double CombineScores(const std::vector<SimulationScore>& scores,
                     const std::vector<SimulationRecord>& records, const FitnessFunction& fitness) {
  return fitness.Combine(scores, records);
}

}  // namespace forage
