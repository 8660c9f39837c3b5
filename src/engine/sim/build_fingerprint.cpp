#include "engine/sim/build_fingerprint.h"

#include <gnu/libc-version.h>

#include <algorithm>

#include "engine/math/det_math.h"
#include "engine/sim/evaluation_spec.h"
#include "engine/sim/ode_runtime.h"

#if defined(__x86_64__)
#include <cpuid.h>
// glibc's header spells its return type _Bool, which only GCC accepts in C++.
#if defined(__clang__)
#define _Bool bool
#include <sys/platform/x86.h>
#undef _Bool
#else
#include <sys/platform/x86.h>
#endif
#endif

namespace forage {
namespace {

std::string Compiler() {
#if defined(__clang__)
  return "clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " __VERSION__;
#else
  return FORAGE_COMPILER_ID;
#endif
}

// The instruction sets this code was compiled to use (the compiler's predefined macros).
std::string Target() {
  std::string t;
#if defined(__x86_64__)
  t = "x86-64";
#if defined(__SSE3__)
  t += " sse3";
#endif
#if defined(__SSE4_2__)
  t += " sse4.2";
#endif
#if defined(__AVX__)
  t += " avx";
#endif
#if defined(__AVX2__)
  t += " avx2";
#endif
#if defined(__AVX512F__)
  t += " avx512f";
#endif
#else
  t = "not x86-64";
#endif
  return t;
}

std::string Trim(std::string s) {
  const auto blank = [](char c) { return c == ' ' || c == '\0'; };
  while (!s.empty() && blank(s.back())) s.pop_back();
  size_t start = 0;
  while (start < s.size() && blank(s[start])) ++start;
  return s.substr(start);
}

// The CPU's name and the features that matter to floating point, from CPUID itself.
std::string Cpu() {
#if defined(__x86_64__)
  std::string brand;
  unsigned regs[4];
  if (__get_cpuid(0x80000000u, &regs[0], &regs[1], &regs[2], &regs[3]) && regs[0] >= 0x80000004u) {
    for (unsigned leaf = 0x80000002u; leaf <= 0x80000004u; ++leaf) {
      __get_cpuid(leaf, &regs[0], &regs[1], &regs[2], &regs[3]);
      brand.append(reinterpret_cast<const char*>(regs), sizeof(regs));
    }
  }
  brand = Trim(brand);
  __builtin_cpu_init();
  std::string features;
  const auto add = [&](bool has, const char* name) {
    if (has) features += std::string(features.empty() ? "" : " ") + name;
  };
  add(__builtin_cpu_supports("sse4.2"), "sse4.2");
  add(__builtin_cpu_supports("avx"), "avx");
  add(__builtin_cpu_supports("avx2"), "avx2");
  add(__builtin_cpu_supports("fma"), "fma");
  add(__builtin_cpu_supports("fma4"), "fma4");
  add(__builtin_cpu_supports("avx512f"), "avx512f");
  return (brand.empty() ? "unnamed" : brand) + " (" + features + ")";
#else
  return "unknown";
#endif
}

// Which variant glibc's own dispatch would pick for atan2 & co., from the features glibc
// considers active (after any GLIBC_TUNABLES): a reading, not a match on the variable.
std::string Glibc() {
  std::string variant = "generic";
#if defined(__x86_64__)
  if (CPU_FEATURE_ACTIVE(FMA) && CPU_FEATURE_ACTIVE(AVX2)) {
    variant = "fma";
  } else if (CPU_FEATURE_ACTIVE(FMA4)) {
    variant = "fma4";
  } else if (CPU_FEATURE_ACTIVE(AVX)) {
    variant = "avx";
  } else {
    variant = "sse2";
  }
#endif
  return std::string(gnu_get_libc_version()) + " (libm variant " + variant +
         ", not used for results)";
}

}  // namespace

const std::vector<FingerprintField>& ThisBuild() {
  static const std::vector<FingerprintField> fields = {
      {"forage", FORAGE_VERSION},
      {"engine", std::to_string(kEngineVersion)},
      {"ode", std::string(FORAGE_ODE_VERSION) + " (" + OdeConfiguration() + ")"},
      {"math", det::Implementation()},
      {"compiler", Compiler()},
      {"flags", FORAGE_COMPILE_FLAGS},
      {"target", Target()},
      {"cpu", Cpu()},
      {"glibc", Glibc()},
  };
  return fields;
}

std::string BuildFingerprint() {
  std::string text;
  for (const FingerprintField& f : ThisBuild())
    text += (text.empty() ? "" : "; ") + f.name + " " + f.value;
  return text;
}

std::vector<FingerprintField> ParseFingerprint(const std::string& text) {
  std::vector<FingerprintField> fields;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find("; ", start);
    if (end == std::string::npos) end = text.size();
    const std::string part = text.substr(start, end - start);
    const size_t space = part.find(' ');
    if (!part.empty()) {
      fields.push_back(space == std::string::npos
                           ? FingerprintField{part, ""}
                           : FingerprintField{part.substr(0, space), part.substr(space + 1)});
    }
    start = end + 2;
  }
  return fields;
}

FingerprintComparison CompareFingerprints(const std::string& stored, const std::string& here) {
  const std::vector<FingerprintField> a = ParseFingerprint(stored);
  const std::vector<FingerprintField> b = ParseFingerprint(here);
  FingerprintComparison c;
  const auto find = [](const std::vector<FingerprintField>& fs, const std::string& name) {
    return std::find_if(fs.begin(), fs.end(),
                        [&](const FingerprintField& f) { return f.name == name; });
  };
  const auto differs = [&](const std::string& name) {
    if (std::find(c.differing.begin(), c.differing.end(), name) != c.differing.end()) return;
    c.differing.push_back(name);
    if (name == "engine" || name == "ode" || name == "math") c.results_may_differ = true;
  };
  for (const FingerprintField& f : b) {
    auto other = find(a, f.name);
    if (other == a.end() || other->value != f.value) differs(f.name);
  }
  for (const FingerprintField& f : a) {
    if (find(b, f.name) == b.end()) differs(f.name);
  }
  return c;
}

std::string FingerprintNote(const std::string& stored) {
  const std::string here = BuildFingerprint();
  const FingerprintComparison c = CompareFingerprints(stored, here);
  if (c.same()) return "";
  std::string names;
  for (const std::string& n : c.differing) names += (names.empty() ? "" : ", ") + n;
  std::string note =
      "note: the store was written by another build or machine (differs in: " + names +
      "); comparing anyway. ";
  note += c.results_may_differ
              ? "The engine, ODE or math library differs, so results may legitimately differ."
              : "None of these may change results by design, so any difference below is a "
                "defect of forage (docs/determinism.md).";
  note += "\n  stored: " + stored + "\n  here:   " + here;
  return note;
}

}  // namespace forage
