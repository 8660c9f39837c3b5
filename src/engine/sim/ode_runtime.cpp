#include "engine/sim/ode_runtime.h"

#include <mutex>

namespace forage {

namespace {
thread_local OdeWorld* current_world = nullptr;
}  // namespace

// ODE's dRandInt contract: a value in [0, n). Same generator as ODE's (so single-threaded
// behaviour matches ODE with dRandSetSeed), but the state lives in the world being stepped.
int ShuffleDraw(int n) {
  OdeWorld* w = current_world;
  if (w == nullptr || n <= 0) return 0;
  ++w->draws_;
  w->random_.seed = 1664525u * w->random_.seed + 1013904223u;
  const uint64_t wide = static_cast<uint64_t>(w->random_.seed) * static_cast<uint64_t>(n);
  return static_cast<int>(wide >> 32);
}

}  // namespace forage

// forage's definition of ODE's dRandInt; the dynamic linker binds libode's calls here. It
// lives in this file, which every simulation links, so a static-library link keeps it.
extern "C" int dRandInt(int n) {
  return forage::ShuffleDraw(n);
}

namespace forage {

void InitOde() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

OdeThread::OdeThread() {
  InitOde();
  dAllocateODEDataForThread(dAllocateMaskAll);
}

OdeWorld::OdeWorld(uint32_t shuffle_seed) {
  InitOde();
  world_ = dWorldCreate();
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetAutoDisableFlag(world_, 0);
  random_.seed = shuffle_seed;
}

OdeWorld::~OdeWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

bool OdeWorld::Step(double dt) {
  OdeWorld* previous = current_world;
  current_world = this;
  const int ok = dWorldQuickStep(world_, dt);
  current_world = previous;
  return ok != 0;
}

const Status& OdeSelfCheck() {
  static const Status status = [] {
    OdeThread thread;
    OdeWorld w(12345);
    dWorldSetGravity(w.world(), 0, 0, -9.81);
    dWorldSetQuickStepNumIterations(w.world(), 9);  // > 8: quickstep shuffles rows
    dBodyID a = dBodyCreate(w.world());
    dBodyID b = dBodyCreate(w.world());
    dMass m;
    dMassSetBox(&m, 1, 1, 1, 1);
    dBodySetMass(a, &m);
    dBodySetMass(b, &m);
    dBodySetPosition(a, 0, 0, 1);
    dBodySetPosition(b, 1, 0, 1);
    dJointID j = dJointCreateBall(w.world(), nullptr);
    dJointAttach(j, a, b);
    dJointSetBallAnchor(j, 0.5, 0, 1);
    for (int i = 0; i < 3; ++i) w.Step(0.01);
    if (w.shuffle_draws() == 0) {
      return Status::Internal(
          "ODE's dRandInt is not forage's: quickstep would shuffle constraints with one "
          "process-wide seed, so parallel evaluations would not be deterministic (link ODE "
          "dynamically; see docs/determinism.md)");
    }
    return Status::Ok();
  }();
  return status;
}

std::string OdeConfiguration() {
  InitOde();
  const char* config = dGetConfiguration();
  return std::string(config != nullptr ? config : "");
}

}  // namespace forage
