#include "engine/world/world_config.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/sim/physics_keys.h"
#include "engine/util/number_format.h"

namespace forage {

std::string_view DefaultWorldTextEmbedded();  // generated from experiments/world/default.toml

std::string_view DefaultWorldText() {
  return DefaultWorldTextEmbedded();
}

namespace {

// Steps in `seconds` at step `dt`, or 0 when it is not a whole number of steps.
uint64_t WholeSteps(double seconds, double dt) {
  const double steps = seconds / dt;
  const double rounded = std::round(steps);
  if (!(rounded >= 1) || std::fabs(steps - rounded) > 1e-6 * rounded) return 0;
  return static_cast<uint64_t>(rounded);
}

using C = WorldConfig;
using config_keys::Boolean;
using config_keys::Enumerated;
using config_keys::Integer;
using config_keys::Number;
using config_keys::Text;
using config_keys::UnlessDefault;

// Every key of a world config, in canonical order; the physics keys are a stage config's.
const ConfigSchema<C>& Schema() {
  static const ConfigSchema<C> schema = [] {
    ConfigSchema<C> k{
        Text<C>("world.name", &C::name),
        Integer<C>("world.seed", 0, INT64_MAX, &C::seed),
        Number<C>("world.seconds", 0, 1e7, &C::seconds, true),
        Number<C>("world.size", 0, 10000, &C::size, true),
        Boolean<C>("world.collisions", &C::collisions),
        UnlessDefault(Boolean<C>("world.islands", &C::islands)),
        UnlessDefault(Text<C>("world.sensors", &C::sensors, 40, 1)),
        Number<C>("world.epoch", 0, 1e6, &C::epoch, true),
        Number<C>("world.census", 0, 1e6, &C::census, true),
        Number<C>("food.rate", 0, 1000, &C::food_rate, true),
        Integer<C>("food.max_items", 0, 100000, &C::food_max),
        Number<C>("food.energy", 0, 1e9, &C::food_energy),
        Number<C>("food.absorption_radius", 0, 1000, &C::absorption_radius, true),
        Number<C>("food.margin", 0, 1000, &C::food_margin),
        // Keys added after worlds were stored are written only away from their defaults, so
        // that an earlier world's canonical config (and its hash) stays as it was.
        UnlessDefault(Integer<C>("food.patches", 0, 10000, &C::food_patches)),
        UnlessDefault(Integer<C>("food.patch_items", 1, 10000, &C::patch_items)),
        UnlessDefault(Number<C>("food.patch_radius", 0, 1000, &C::patch_radius)),
        UnlessDefault(Number<C>("food.clearance", 0, 10000, &C::food_clearance)),
        Number<C>("energy.initial", 0, 1e9, &C::initial_energy, true),
        Number<C>("energy.basal", 0, 1e9, &C::basal_cost),
        Number<C>("energy.motor", 0, 1e9, &C::motor_cost),
        Number<C>("energy.reproduce_at", 0, 1e12, &C::reproduce_at, true),
        Number<C>("energy.child_share", 0, 1, &C::child_share, true),
        Number<C>("energy.max_age", 0, 1e7, &C::max_age, true),
        Text<C>("population.seed", &C::seed_organism),
        Text<C>("population.genome", &C::genome),
        Integer<C>("population.founders", 1, 100000, &C::founders),
        Integer<C>("population.cap", 1, 100000, &C::cap),
        Number<C>("population.birth_distance", 0, 1000, &C::birth_distance),
        Number<C>("population.settle", 0, 1e4, &C::settle),
        UnlessDefault(Enumerated<C>("population.control", "control", &C::control)),
        UnlessDefault(Text<C>("rival.seed", &C::rival_seed)),
        UnlessDefault(Text<C>("rival.genome", &C::rival_genome)),
        UnlessDefault(Integer<C>("rival.founders", 0, 100000, &C::rival_founders)),
        UnlessDefault(Enumerated<C>("rival.control", "control", &C::rival_control)),
    };
    for (ConfigKey<C>& physics : config_keys::Lift(PhysicsKeys(), &C::physics))
      k.push_back(std::move(physics));
    return k;
  }();
  return schema;
}

}  // namespace

uint64_t WorldConfig::steps() const {
  return WholeSteps(seconds, physics.dt);
}
uint64_t WorldConfig::epoch_steps() const {
  return WholeSteps(epoch, physics.dt);
}
uint64_t WorldConfig::census_steps() const {
  return WholeSteps(census, physics.dt);
}
uint64_t WorldConfig::food_period_steps() const {
  return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(1.0 / (food_rate * physics.dt))));
}
uint64_t WorldConfig::settle_steps() const {
  return static_cast<uint64_t>(std::llround(settle / physics.dt));
}
uint64_t WorldConfig::max_age_steps() const {
  return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(max_age / physics.dt)));
}

Status ValidateWorldConfig(const WorldConfig& c) {
  if (c.seed > static_cast<uint64_t>(INT64_MAX))
    return Status::InvalidInput("world.seed: " + std::to_string(c.seed) + " exceeds 2^63 - 1");
  if (!(c.seconds > 0) || !std::isfinite(c.seconds))
    return Status::InvalidInput("world.seconds: " + FormatDouble(c.seconds) + " is not positive");
  if (c.epoch_steps() == 0) {
    return Status::InvalidInput("world.epoch: " + FormatDouble(c.epoch) +
                                " s is not a whole number of physics steps (physics.dt = " +
                                FormatDouble(c.physics.dt) + " s)");
  }
  if (c.census_steps() == 0 || c.epoch_steps() % c.census_steps() != 0) {
    return Status::InvalidInput("world.census: " + FormatDouble(c.census) +
                                " s does not divide world.epoch (" + FormatDouble(c.epoch) +
                                " s) into whole censuses");
  }
  if (c.steps() == 0 || c.steps() % c.epoch_steps() != 0) {
    return Status::InvalidInput(
        "world.seconds: " + FormatDouble(c.seconds) +
        " s is not a whole number of epochs (world.epoch = " + FormatDouble(c.epoch) + " s)");
  }
  if (!(c.food_margin * 2 < c.size)) {
    return Status::InvalidInput("food.margin: " + FormatDouble(c.food_margin) +
                                " m leaves no ground inside walls " + FormatDouble(c.size) +
                                " m apart (world.size)");
  }
  if (c.islands && c.collisions) {
    return Status::InvalidInput(
        "world.islands: organisms on islands of their own never collide; set world.collisions "
        "= false with it");
  }
  if (c.all_founders() > c.cap) {
    return Status::InvalidInput(
        "population.founders: " + std::to_string(c.founders) +
        (c.rival_founders > 0 ? " with rival.founders " + std::to_string(c.rival_founders) : "") +
        " exceeds population.cap (" + std::to_string(c.cap) + ")");
  }
  if (c.rival_founders == 0 &&
      (!c.rival_seed.empty() || !c.rival_genome.empty() || c.rival_control != WorldControl::kNone))
    return Status::InvalidInput("rival: keys set, but rival.founders is 0 (no rival founded)");
  if (!c.rival_seed.empty() && !c.rival_genome.empty()) {
    return Status::InvalidInput("rival.genome: set together with rival.seed ('" + c.rival_seed +
                                "'); give one, or neither for clones of the population's seed");
  }
  if (c.food_patches > 0) {
    if (!(c.patch_radius < c.size / 2 - c.food_margin)) {
      return Status::InvalidInput("food.patch_radius: " + FormatDouble(c.patch_radius) +
                                  " m does not fit inside the walls, food.margin (" +
                                  FormatDouble(c.food_margin) + " m) from them");
    }
    if (static_cast<uint64_t>(c.food_patches) * c.patch_items > 100000) {
      return Status::InvalidInput("food.patches: " + std::to_string(c.food_patches) + " of " +
                                  std::to_string(c.patch_items) +
                                  " items each exceed 100000 items on the ground");
    }
  }
  if (!c.genome.empty() && !c.seed_organism.empty()) {
    return Status::InvalidInput("population.genome: set together with population.seed ('" +
                                c.seed_organism + "'); give one (set seed = \"\" with a genome)");
  }
  if (c.genome.empty() && c.seed_organism.empty())
    return Status::InvalidInput("population.seed: empty, and no population.genome either");
  if (c.physics.dt <= 0 || !std::isfinite(c.physics.dt))
    return Status::InvalidInput("physics.dt: " + FormatDouble(c.physics.dt) + " is not positive");
  return Status::Ok();
}

Result<WorldConfig> ParseWorldConfig(std::string_view text, std::string_view source) {
  WorldConfig config;
  std::set<std::string> keys_set;
  if (Status s =
          ReadConfig(Schema(), text, source, config, {.read_last = {}, .keys_set = &keys_set});
      !s.ok())
    return s;
  for (const std::string& name : keys_set) {
    if (name.rfind("physics.", 0) == 0) config.physics_keys.push_back(name);
  }
  if (Status s = ValidateWorldConfig(config); !s.ok()) return s.WithContext(std::string(source));
  return config;
}

void ResolveWorldPhysics(WorldConfig& config, const PhysicsConfig& base) {
  // The file's keys keep the file's values; every other key takes the seed's.
  PhysicsConfig resolved = base;
  for (const ConfigKey<PhysicsConfig>& key : PhysicsKeys()) {
    if (std::find(config.physics_keys.begin(), config.physics_keys.end(), key.name) !=
        config.physics_keys.end())
      key.copy(config.physics, resolved);
  }
  config.physics = resolved;
}

std::string CanonicalWorldText(const WorldConfig& config) {
  return CanonicalText(Schema(), config);
}

}  // namespace forage
