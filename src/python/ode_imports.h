// libode's imports of atan2, sincos, acos, asin, acosf, asinf and dRandInt pointed at forage's
// definitions, for a process where the dynamic linker bound them elsewhere: python3 loads libm
// before any module, so libode's calls would reach glibc's CPU-dependent functions and results
// would differ between CPUs. The forage executable needs none of this (its own definitions
// come first in the lookup order). Each of libode's import slots (its GOT entries for those
// names) is rewritten once, and read back.
#pragma once

#include "engine/util/status.h"

namespace forage::python {

// Idempotent; an error names the import it could not bind.
Status BindOdeImports();

}  // namespace forage::python
