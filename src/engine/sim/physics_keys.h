// The [physics] keys of every config (a stage's and a world's): one list, so that a world's
// physics keys mean, check and print exactly what a stage's do.
#pragma once

#include "engine/sim/physics_config.h"
#include "engine/util/config_schema.h"

namespace forage {

// In canonical order; each names "physics.KEY".
const ConfigSchema<PhysicsConfig>& PhysicsKeys();

}  // namespace forage
