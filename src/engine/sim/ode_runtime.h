// ODE's process-wide state, made safe for parallel, bit-exact simulation (docs/determinism.md).
//
// 1. dRandInt: quickstep shuffles constraint rows with ODE's one process-wide seed. forage
//    defines dRandInt itself (ode_runtime.cpp); the dynamic linker binds libode's calls to
//    it, and it draws from the state of the world being stepped, selected through a
//    thread-local pointer that OdeWorld::Step sets.
// 2. libm: libode's atan2, sincos, acos and asin calls are bound the same way to forage's
//    CPU-independent definitions (engine/math/libm_interposition.h).
// 3. Threading: every world gets its own self-threaded implementation, and every thread that
//    calls ODE allocates its ODE data first (OdeThread).
#pragma once

#include <ode/ode.h>

#include <cstdint>
#include <string>

#include "engine/util/status.h"

namespace forage {

// The per-world state of the constraint-row shuffle: ODE's own generator (a 32-bit LCG),
// seeded per simulation.
struct WorldRandom {
  uint32_t seed = 0;
};

// dInitODE2 once per process (thread-safe, idempotent).
void InitOde();

// Allocates ODE's per-thread data for the calling thread, for its lifetime.
class OdeThread {
 public:
  OdeThread();
};

// A world, its collision space and contact group, with its own threading implementation;
// destroyed together.
class OdeWorld {
 public:
  // kSimple tests every pair of geoms (cheapest for one creature); kSweepAndPrune sorts their
  // boxes along the axes, so that a world of many creatures collides in about linear time.
  enum class Space { kSimple, kSweepAndPrune };
  explicit OdeWorld(uint32_t shuffle_seed, Space space = Space::kSimple);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }
  dJointGroupID contacts() const { return contacts_; }

  // One quickstep with this world's shuffle state; false when ODE reports failure.
  bool Step(double dt);

  // The shuffle generator's state now: a world rebuilt with it draws what this one would.
  uint32_t shuffle_state() const { return random_.seed; }

  // How many times the override drew for this world (SelfCheck reads it).
  uint64_t shuffle_draws() const { return draws_; }

 private:
  friend int ShuffleDraw(int n);
  dWorldID world_;
  dSpaceID space_;
  dJointGroupID contacts_;
  dThreadingImplementationID threading_;
  WorldRandom random_;
  uint64_t draws_ = 0;
};

// Ok when the dRandInt override and every libm definition are the ones libode calls (each
// is exercised through ODE and its call counted); otherwise a message saying what would
// not be deterministic. Runs once and caches the answer.
const Status& OdeSelfCheck();

// "0.16.2 double" and the like, for build fingerprints.
std::string OdeConfiguration();

}  // namespace forage
