#include "engine/sim/evaluation_spec.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/fitness/fitness_function.h"
#include "engine/math/det_math.h"
#include "engine/rng/distributions.h"
#include "engine/sim/food_placement.h"
#include "engine/sim/sensor_set.h"
#include "engine/util/number_format.h"

namespace forage {

void ApplyLegacyProtocol(EvaluationSpec& spec) {
  spec.first_food_from = FoodAnchor::kBirth;
  spec.shuffle = ShuffleScope::kSimulation;
}

Status Validate(const EvaluationSpec& s) {
  auto bad = [](const std::string& what) { return Status::InvalidInput(what); };
  if (FindFitnessFunction(s.fitness) == nullptr) {
    return bad("unknown fitness function '" + s.fitness + "' (expected " +
               FitnessFunctions().Names() + ", or a plugin's: forage plugins lists them)");
  }
  const FoodPlacement* placement = FindFoodPlacement(s.placement);
  if (placement == nullptr) {
    return bad("unknown food placement '" + s.placement + "' (expected " +
               FoodPlacements().Names() + ", or a plugin's: forage plugins lists them)");
  }
  if (Status st = placement->Check(s); !st.ok()) return st;
  if (FindSensorSet(s.sensors) == nullptr) {
    return bad("unknown sensor set '" + s.sensors + "' (expected " + SensorSets().Names() + ")");
  }
  if (s.directions < 1 || s.directions > 64) {
    return bad("simulations " + std::to_string(s.directions) + " is outside [1, 64]");
  }
  if (s.foods_per_simulation < 1 || s.foods_per_simulation > 100) {
    return bad("foods " + std::to_string(s.foods_per_simulation) + " is outside [1, 100]");
  }
  auto finite_in = [&](double v, double lo, double hi, const char* name) -> Status {
    if (!std::isfinite(v) || v < lo || v > hi) {
      return bad(std::string(name) + " " + FormatDouble(v) + " is outside [" + FormatDouble(lo) +
                 ", " + FormatDouble(hi) + "]");
    }
    return Status::Ok();
  };
  if (Status st = finite_in(s.noise, 0, 10, "noise"); !st.ok()) return st;
  if (Status st = finite_in(s.food_distance, 1e-3, 1e4, "food distance"); !st.ok()) return st;
  if (Status st = finite_in(s.absorption_radius, 1e-3, 1e4, "absorption radius"); !st.ok())
    return st;
  if (!(s.timer > 0) || !std::isfinite(s.timer) || s.timer > 3600) {
    return bad("timer " + FormatDouble(s.timer) + " must be > 0 and at most 3600 s");
  }
  if (Status st = finite_in(s.settle_time, 0, 600, "settle time"); !st.ok()) return st;
  if (Status st = finite_in(s.random_half_width, 1e-3, 1e4, "random half width"); !st.ok())
    return st;
  if (!(s.random_min_distance >= 0) || s.random_min_distance >= s.random_half_width) {
    return bad("random minimum distance " + FormatDouble(s.random_min_distance) +
               " must be >= 0 and below the half width " + FormatDouble(s.random_half_width));
  }
  return Status::Ok();
}

double PrimaryDirection(const EvaluationSpec& spec, uint32_t sim) {
  constexpr double kTwoPi = 6.28318530717958647692;
  return kTwoPi * static_cast<double>(sim) / static_cast<double>(spec.directions);
}

Vec2 PlaceFood(const EvaluationSpec& spec, uint32_t sim, uint32_t food, const Vec2& organism) {
  // The same draws for every organism of a generation: they depend on the food seed and the
  // food's place in the protocol only.
  RandomStream stream(spec.food_seed, Purpose::kFoodPlacement, sim, food);
  return FindFoodPlacement(spec.placement)->Place(spec, sim, food, organism, stream);
}

double SimulationDirection(const EvaluationSpec& spec, uint32_t sim) {
  return FindFoodPlacement(spec.placement)->Direction(spec, sim);
}

namespace {

// The paper's protocol: food `food_distance` away in the simulation's primary direction,
// with uniform noise of `noise` x the distance per axis.
class DirectionalPlacement : public FoodPlacement {
 public:
  Vec2 Place(const EvaluationSpec& spec, uint32_t sim, uint32_t, const Vec2& organism,
             RandomStream& stream) const override {
    const double angle = PrimaryDirection(spec, sim);
    const double spread = spec.noise * spec.food_distance;
    const double dx = UniformReal(stream, -spread, spread);
    const double dy = UniformReal(stream, -spread, spread);
    return {organism[0] + spec.food_distance * det::Cos(angle) + dx,
            organism[1] + spec.food_distance * det::Sin(angle) + dy};
  }
  double Direction(const EvaluationSpec& spec, uint32_t sim) const override {
    return PrimaryDirection(spec, sim);
  }
  Status Check(const EvaluationSpec& s) const override {
    if (s.directions != 1 && s.directions != 2 && s.directions != 4 && s.directions != 8) {
      return Status::InvalidInput("directions " + std::to_string(s.directions) +
                                  " is not one of 1, 2, 4, 8");
    }
    return Status::Ok();
  }
};

// Uniformly in a square of half-width `random_half_width`, none closer than
// `random_min_distance` (rejection sampling on the food's own stream).
class RandomPlacement : public FoodPlacement {
 public:
  Vec2 Place(const EvaluationSpec& spec, uint32_t, uint32_t, const Vec2& organism,
             RandomStream& stream) const override {
    const double h = spec.random_half_width;
    const double min2 = spec.random_min_distance * spec.random_min_distance;
    for (;;) {
      const double x = UniformReal(stream, -h, h);
      const double y = UniformReal(stream, -h, h);
      if (x * x + y * y >= min2) return {organism[0] + x, organism[1] + y};
    }
  }
  double Direction(const EvaluationSpec&, uint32_t) const override {
    return std::numeric_limits<double>::quiet_NaN();
  }
  Status Check(const EvaluationSpec&) const override { return Status::Ok(); }
};

// The offsets in `fixed_foods`, one per food (the last repeats): foraging and conditional maps.
class FixedPlacement : public FoodPlacement {
 public:
  Vec2 Place(const EvaluationSpec& spec, uint32_t, uint32_t food, const Vec2& organism,
             RandomStream&) const override {
    const Vec2& offset = spec.fixed_foods[std::min<size_t>(food, spec.fixed_foods.size() - 1)];
    return {organism[0] + offset[0], organism[1] + offset[1]};
  }
  double Direction(const EvaluationSpec&, uint32_t) const override { return 0.0; }
  Status Check(const EvaluationSpec& s) const override {
    if (s.fixed_foods.size() != s.foods_per_simulation || s.directions != 1)
      return Status::InvalidInput("fixed placement needs one simulation and one position per food");
    return Status::Ok();
  }
};

}  // namespace

Registry<FoodPlacement>& FoodPlacements() {
  static Registry<FoodPlacement>* registry = [] {
    auto* r = new Registry<FoodPlacement>();  // never destroyed: plugins may outlive main
    r->RegisterBuiltin("directional",
                       "one simulation per primary direction, food_distance away (the paper)",
                       std::make_shared<DirectionalPlacement>());
    r->RegisterBuiltin("random", "uniformly in a square around the organism, none too close",
                       std::make_shared<RandomPlacement>());
    r->RegisterBuiltin("fixed", "the given offsets, one per food (foraging maps)",
                       std::make_shared<FixedPlacement>());
    return r;
  }();
  return *registry;
}

const FoodPlacement* FindFoodPlacement(std::string_view name) {
  return FoodPlacements().FindComponent(name);
}

}  // namespace forage
