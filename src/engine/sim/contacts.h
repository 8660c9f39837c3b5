// What every simulation of bodies on the ground shares, an evaluation's one creature as a
// world's many: how a touching pair becomes contact joints, and when a body's motion is no
// longer physics.
#pragma once

#include <ode/ode.h>

#include <string>

#include "engine/sim/creature.h"
#include "engine/sim/physics_config.h"

namespace forage {

// The contact joints of one pair of geoms: at most physics.max_contacts (16 at most), in the
// order dCollide returns them, with the pinned friction and softness. Returns how many.
int AddContacts(dWorldID world, dJointGroupID group, const PhysicsConfig& physics, dGeomID a,
                dGeomID b);

// The plausibility monitor on a creature after a step: "" or what no real body does (a root
// faster than the limit, a block deep in the ground). The settle phase's energy check is the
// evaluation's own.
std::string ImplausibleMotion(const Creature& creature, const PhysicsConfig& physics);

}  // namespace forage
