#include "engine/sim/ode_runtime.h"

#include <dlfcn.h>

#include <mutex>

#include "engine/math/libm_interposition.h"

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

OdeWorld::OdeWorld(uint32_t shuffle_seed, Space space) {
  InitOde();
  world_ = dWorldCreate();
  if (space == Space::kSweepAndPrune) {
    space_ = dSweepAndPruneSpaceCreate(nullptr, dSAP_AXES_XYZ);
  } else {
    space_ = dSimpleSpaceCreate(nullptr);
  }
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

namespace {

Status CheckShuffleOverride() {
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
}

// ODE operations that call the libm imports on the simulation path (joint angles, contact
// culling, rotations), so that the check sees libode's own calls arrive, not merely that the
// name resolves to forage's definition. libode calls the other imports only for triangle
// meshes, which forage's block creatures never use; for them the resolution is the check.
void CallAtan2ThroughOde() {
  OdeWorld w(1);
  dBodyID a = dBodyCreate(w.world());
  dBodyID b = dBodyCreate(w.world());
  dJointID hinge = dJointCreateHinge(w.world(), nullptr);
  dJointAttach(hinge, a, b);
  dJointSetHingeAxis(hinge, 0, 0, 1);
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, 0.3);
  dBodySetRotation(b, r);
  (void)dJointGetHingeAngle(hinge);  // getHingeAngleFromRelativeQuat: atan2
}

void CallSincosThroughOde() {
  dQuaternion q;
  dQFromAxisAndAngle(q, 0, 0, 1, 0.5);
}

std::string WhereDefined(void* address) {
  Dl_info info{};
  if (address != nullptr && dladdr(address, &info) != 0 && info.dli_fname != nullptr)
    return info.dli_fname;
  return "nowhere";
}

Status CheckLibmInterposition() {
  constexpr LibmImport kAll[] = {LibmImport::kAtan2, LibmImport::kSincos, LibmImport::kAcos,
                                 LibmImport::kAsin,  LibmImport::kAcosf,  LibmImport::kAsinf};
  // Bound by rewriting libode's own slots (the Python module), the names are not the dynamic
  // linker's business; the probes below still check that the calls arrive.
  for (LibmImport f : kAll) {
    if (LibmImportsBoundInOde()) continue;
    void* resolved = dlsym(RTLD_DEFAULT, Name(f));
    if (resolved != InterposedAddress(f)) {
      return Status::Internal(std::string("libode's ") + Name(f) + " resolves to " +
                              WhereDefined(resolved) +
                              ", not to forage's CPU-independent definition: results would "
                              "depend on the CPU's libm variant (see docs/determinism.md)");
    }
  }
  struct Probe {
    LibmImport f;
    void (*call)();
    const char* through;
  };
  const Probe probes[] = {{LibmImport::kAtan2, &CallAtan2ThroughOde, "dJointGetHingeAngle"},
                          {LibmImport::kSincos, &CallSincosThroughOde, "dQFromAxisAndAngle"}};
  for (const Probe& p : probes) {
    const uint64_t before = InterposedCalls(p.f);
    p.call();
    if (InterposedCalls(p.f) == before) {
      return Status::Internal(std::string("ODE's call to ") + Name(p.f) + " (through " + p.through +
                              ") did not reach forage's definition: results would depend on "
                              "the CPU's libm variant (link ODE dynamically; see "
                              "docs/determinism.md)");
    }
  }
  return Status::Ok();
}

}  // namespace

const Status& OdeSelfCheck() {
  static const Status status = [] {
    OdeThread thread;
    if (Status s = CheckShuffleOverride(); !s.ok()) return s;
    return CheckLibmInterposition();
  }();
  return status;
}

std::string OdeConfiguration() {
  InitOde();
  const char* config = dGetConfiguration();
  return std::string(config != nullptr ? config : "");
}

}  // namespace forage
