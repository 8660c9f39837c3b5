// forage's definitions of the libm functions that libode imports, so that ODE's joint angles,
// rotations and contact culling use det:: math and give the same bits on every CPU.
//
// The executable defines atan2, sincos, acos, asin, acosf and asinf itself; the dynamic linker
// binds libode's calls (and those of any other library in the process) to these definitions
// before libm's, the same mechanism as ODE's dRandInt override (ode_runtime.h). The other
// libm functions libode imports (sqrt, sqrtf, fmax, frexp, ldexp, nextafter) are exact in
// IEEE arithmetic and so already CPU-independent. OdeSelfCheck proves each binding is live:
// every name resolves to forage's definition, and ODE's own atan2 and sincos calls (the ones on
// the simulation path; acos and asin serve only triangle meshes) arrive and are counted.
#pragma once

#include <cstdint>

namespace forage {

enum class LibmImport : uint8_t { kAtan2 = 0, kSincos, kAcos, kAsin, kAcosf, kAsinf };
inline constexpr int kLibmImportCount = 6;

// The C name, "atan2" and so on.
const char* Name(LibmImport f);
// forage's definition, to compare with what the dynamic linker resolves the name to.
void* InterposedAddress(LibmImport f);
// How many calls reached forage's definition on the calling thread.
uint64_t InterposedCalls(LibmImport f);

// Where the dynamic linker cannot put forage's definitions first (inside python3, libm is
// loaded before forage), libode's own import slots are pointed at them instead
// (src/python/ode_imports.h); that code says so here, and the self-check then checks the calls
// arriving rather than what the names resolve to.
void DeclareLibmImportsBoundInOde();
bool LibmImportsBoundInOde();

}  // namespace forage
