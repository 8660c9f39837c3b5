// An open world, as configured in TOML (docs/world.md): the ground, its food, the energy
// budget of every organism and the population it starts from. Parsing refuses unknown keys,
// wrong types and meaningless values, naming the key and its line, as stage configs do.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/sim/physics_config.h"
#include "engine/util/named_enum.h"
#include "engine/util/status.h"

namespace forage {

// What a founding group is, beside its genome (docs/world.md, "Controls"): itself; food-blind,
// its food sensors on a decoy (as far away as the nearest item, in a direction of its own), so
// that it moves as it would but learns nothing of where food lies; or sessile, its motors held
// still for life. Children inherit their founder's control.
#define FORAGE_WORLD_CONTROLS(X) X(kNone, "none") X(kFoodBlind, "food-blind") X(kSessile, "sessile")
FORAGE_NAMED_ENUM(WorldControl, uint8_t, FORAGE_WORLD_CONTROLS)

struct WorldConfig {
  // [world]
  std::string name = "world";
  uint64_t seed = 1;       // root of the world's streams (food, founders, births)
  double seconds = 300;    // simulated; a whole number of epochs
  double size = 30;        // m: the side of the square ground, walled on its four sides
  bool collisions = true;  // organisms collide with each other (always with ground and walls)
  // Each organism in an ODE world of its own (its own ground, walls and shuffle stream), so
  // that the organisms step in parallel; they then never collide (collisions must be false).
  bool islands = false;
  // The sensor set every organism senses with: the one its founders evolved with (forage world
  // takes the seed experiment's), a built-in or a plugin's.
  std::string sensors = "paper";
  double epoch = 30;   // s between epochs (the world's state is stored, then rebuilt)
  double census = 10;  // s between censuses; an epoch is a whole number of censuses

  // [food]
  double food_rate = 0.5;  // items appearing per second while fewer than food_max lie about
  uint32_t food_max = 30;
  double food_energy = 40;       // energy an item gives
  double absorption_radius = 2;  // m from the root, in the ground plane
  double food_margin = 1;        // m: items appear at least this far inside the walls
  // Patchy food: with patches > 0, food lies in that many patches at once, each of
  // patch_items items within patch_radius of its centre, and a patch eaten to its last item
  // reappears elsewhere at once (rate and max_items then do not apply). A new patch's centre
  // is drawn again while it lies within clearance of a living organism: food must be sought.
  uint32_t food_patches = 0;
  uint32_t patch_items = 5;
  double patch_radius = 1;    // m
  double food_clearance = 0;  // m

  // [energy]
  double initial_energy = 100;  // a founder's
  double basal_cost = 1;        // per second alive
  double motor_cost = 0.001;    // per joule of work the joints do (Creature::MotorPower)
  double reproduce_at = 200;    // an organism at or above this energy gives birth
  double child_share = 0.5;     // of the parent's energy, given to the child
  double max_age = 600;         // s: an organism this old dies

  // [population]
  // Who the founders are clones of: "best" (the best evaluated organism of the store), an
  // organism id ("7513"), "key of STAGE" (that stage's key organism), or, with `genome`, a
  // genome file (then `seed` must be empty).
  std::string seed_organism = "best";
  std::string genome;  // a genome file, relative to the config file
  uint32_t founders = 10;
  uint32_t cap = 100;         // births wait while this many organisms live
  double birth_distance = 2;  // m from the parent's root to the child's
  double settle = 1;          // s a newborn's motors hold still before its brain starts
  WorldControl control = WorldControl::kNone;

  // [rival]: a second founding group, whose lineage competes with the population's: clones of
  // `rival_seed` (as population.seed) or of the file `rival_genome`, or with both empty of the
  // population's own seed, under their own control. Founders 0 .. founders - 1 are the
  // population's (lineage 0), the next rival_founders the rival's (lineage 1).
  std::string rival_seed;
  std::string rival_genome;
  uint32_t rival_founders = 0;
  WorldControl rival_control = WorldControl::kNone;

  // [physics]: the seed organism's experiment's, with any key given here overriding it.
  PhysicsConfig physics;
  std::vector<std::string> physics_keys;  // the physics keys the file set ("physics.dt")

  // Derived step counts (ValidateWorldConfig checks that they are whole).
  uint64_t steps() const;
  uint64_t epoch_steps() const;
  uint64_t census_steps() const;
  uint64_t food_period_steps() const;  // steps between two appearances
  uint64_t settle_steps() const;
  uint64_t max_age_steps() const;
  uint32_t all_founders() const { return founders + rival_founders; }
  WorldControl control_of(uint8_t lineage) const { return lineage == 0 ? control : rival_control; }
};

// Parses TOML text; `source` names it in messages ("world.toml:12: key 'food.rate' ...").
// Its [physics] keys are read over the defaults and listed in physics_keys for
// ResolveWorldPhysics.
Result<WorldConfig> ParseWorldConfig(std::string_view text, std::string_view source);

// The world's physics: `base` (the seed's) with the config's [physics] keys applied.
void ResolveWorldPhysics(WorldConfig& config, const PhysicsConfig& base);

// Semantic checks shared by the parser and command-line overrides (--seconds, --seed).
Status ValidateWorldConfig(const WorldConfig& config);

// Every key with its resolved value (physics included), in a fixed order: stored with the
// world and hashed, and itself a config that parses back to the same values.
std::string CanonicalWorldText(const WorldConfig& config);

// The built-in default world (experiments/world/default.toml).
std::string_view DefaultWorldText();

}  // namespace forage
