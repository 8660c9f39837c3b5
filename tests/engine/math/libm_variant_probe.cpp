// Prints which libm variant glibc selected in this process, a hash of glibc's own results
// for atan2, sin, cos, exp, log and asin over fixed inputs, and a hash of forage's det::
// results for the same inputs. libm_variants_test.sh runs it under each GLIBC_TUNABLES
// variant: glibc's hash must change between variants (so the variants are real on this CPU)
// while forage's must not.
#include <dlfcn.h>
// glibc's header spells its return type _Bool, which only GCC accepts in C++.
#if defined(__clang__)
#define _Bool bool
#include <sys/platform/x86.h>
#undef _Bool
#else
#include <sys/platform/x86.h>
#endif
#include <xxhash.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/math/det_math.h"
#include "engine/rng/distributions.h"

namespace {

using Unary = double (*)(double);
using Binary = double (*)(double, double);

void Add(std::vector<double>& out, double v) {
  out.push_back(v);
}

}  // namespace

int main() {
  void* libm = dlopen("libm.so.6", RTLD_NOW);
  if (libm == nullptr) {
    std::fprintf(stderr, "libm_variant_probe: cannot open libm.so.6: %s\n", dlerror());
    return 1;
  }
  // glibc's definitions, not the names the executable interposes.
  const auto atan2_glibc = reinterpret_cast<Binary>(dlsym(libm, "atan2"));
  const Unary glibc[] = {
      reinterpret_cast<Unary>(dlsym(libm, "sin")), reinterpret_cast<Unary>(dlsym(libm, "cos")),
      reinterpret_cast<Unary>(dlsym(libm, "exp")), reinterpret_cast<Unary>(dlsym(libm, "log")),
      reinterpret_cast<Unary>(dlsym(libm, "asin"))};
  const Unary mine[] = {forage::det::Sin, forage::det::Cos, forage::det::Exp, forage::det::Log,
                        forage::det::Asin};
  std::vector<double> from_glibc, from_det;
  forage::RandomStream stream(12, forage::Purpose::kTest);
  for (int i = 0; i < 200000; ++i) {
    const double y = forage::UniformReal(stream, -4, 4), x = forage::UniformReal(stream, -4, 4);
    const double unit = forage::UniformReal(stream, -1, 1), positive = std::abs(x) + 1e-3;
    const double args[] = {y, y, x, positive, unit};
    Add(from_glibc, atan2_glibc(y, x));
    Add(from_det, forage::det::Atan2(y, x));
    for (int f = 0; f < 5; ++f) {
      Add(from_glibc, glibc[f](args[f]));
      Add(from_det, mine[f](args[f]));
    }
  }
  const char* variant = CPU_FEATURE_ACTIVE(FMA) && CPU_FEATURE_ACTIVE(AVX2) ? "fma"
                        : CPU_FEATURE_ACTIVE(FMA4)                          ? "fma4"
                        : CPU_FEATURE_ACTIVE(AVX)                           ? "avx"
                                                                            : "sse2";
  std::printf("variant %s glibc %016llx det %016llx\n", variant,
              static_cast<unsigned long long>(
                  XXH3_64bits(from_glibc.data(), from_glibc.size() * sizeof(double))),
              static_cast<unsigned long long>(
                  XXH3_64bits(from_det.data(), from_det.size() * sizeof(double))));
  return 0;
}
