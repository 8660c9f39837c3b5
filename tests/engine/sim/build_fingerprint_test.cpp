#include "engine/sim/build_fingerprint.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "engine/sim/evaluation_spec.h"

namespace forage {
namespace {

std::string Field(const std::string& name) {
  for (const FingerprintField& f : ThisBuild())
    if (f.name == name) return f.value;
  return "<missing>";
}

TEST(BuildFingerprint, RecordsWhatReallyBuiltAndRunsThis) {
  EXPECT_EQ(Field("engine"), std::to_string(kEngineVersion));
  EXPECT_EQ(Field("math"), "SLEEF 3.5.1 purec u10");
  EXPECT_NE(Field("ode").find("ODE_double_precision"), std::string::npos);
#if defined(__clang__)
  EXPECT_EQ(Field("compiler").rfind("clang ", 0), 0u) << Field("compiler");
#else
  EXPECT_EQ(Field("compiler").rfind("GCC ", 0), 0u) << Field("compiler");
#endif
  // The flags the build really used, FMA switched off after anything the user passed.
  const std::string flags = Field("flags");
  EXPECT_NE(flags.find("-ffp-contract=off"), std::string::npos) << flags;
#if defined(__x86_64__)
  EXPECT_NE(flags.find("-mno-fma"), std::string::npos) << flags;
  EXPECT_EQ(Field("target").rfind("x86-64", 0), 0u);
  EXPECT_NE(Field("cpu").find("("), std::string::npos);
#endif
  EXPECT_NE(Field("glibc").find("libm variant "), std::string::npos);
}

// The libm variant is read from glibc's own view of the CPU, so it agrees with what glibc's
// dispatch does under GLIBC_TUNABLES; the test suite runs once unpinned and once pinned
// (golden_pinned_libm), where this must read sse2.
TEST(BuildFingerprint, LibmVariantIsGlibcsOwnReading) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string glibc = Field("glibc");
  if (tunables != nullptr && std::string(tunables) == "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX") {
    EXPECT_NE(glibc.find("libm variant sse2"), std::string::npos) << glibc;
  }
  if (tunables == nullptr) {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2")) {
      EXPECT_NE(glibc.find("libm variant fma"), std::string::npos) << glibc;
    }
  }
}

TEST(BuildFingerprint, ParsesBackIntoItsFields) {
  const std::vector<FingerprintField> parsed = ParseFingerprint(BuildFingerprint());
  ASSERT_EQ(parsed.size(), ThisBuild().size());
  for (size_t i = 0; i < parsed.size(); ++i) {
    EXPECT_EQ(parsed[i].name, ThisBuild()[i].name);
    EXPECT_EQ(parsed[i].value, ThisBuild()[i].value);
  }
}

TEST(BuildFingerprint, ComparisonNamesWhatDiffersAndWhetherItMayChangeResults) {
  const std::string a = "forage 0.1.0; engine 3; ode 0.16.2 (x); math m; compiler GCC 12; cpu A";
  EXPECT_TRUE(CompareFingerprints(a, a).same());
  const FingerprintComparison cpu = CompareFingerprints(
      a, "forage 0.1.0; engine 3; ode 0.16.2 (x); math m; compiler GCC 12; cpu B");
  ASSERT_EQ(cpu.differing, std::vector<std::string>{"cpu"});
  EXPECT_FALSE(cpu.results_may_differ);
  const FingerprintComparison engine = CompareFingerprints(
      a, "forage 0.1.0; engine 4; ode 0.16.2 (x); math m; compiler clang 14; cpu A");
  EXPECT_EQ(engine.differing, (std::vector<std::string>{"engine", "compiler"}));
  EXPECT_TRUE(engine.results_may_differ);
  // A field only one side has counts as differing.
  EXPECT_EQ(CompareFingerprints(a + "; glibc 2.36", a).differing,
            std::vector<std::string>{"glibc"});
}

TEST(BuildFingerprint, NoteOnlyForAnotherBuild) {
  EXPECT_EQ(FingerprintNote(BuildFingerprint()), "");
  // A store written before engine 3 (the old one-line form).
  const std::string old =
      "forage 0.1.0; engine 2; ODE 0.16.2 (ODE_double_precision); GCC 12.2.0; "
      "-ffp-contract=off; glibc 2.36; libm not pinned; cpu x86-64 avx2 fma";
  const std::string note = FingerprintNote(old);
  EXPECT_NE(note.find("differs in: engine"), std::string::npos) << note;
  EXPECT_NE(note.find("results may legitimately differ"), std::string::npos) << note;
  EXPECT_NE(note.find("stored: " + old), std::string::npos) << note;
  std::string same_engine = BuildFingerprint();
  const size_t cpu = same_engine.find("; cpu ");
  same_engine = same_engine.substr(0, cpu) + "; cpu Another CPU (sse4.2)" +
                same_engine.substr(same_engine.find("; glibc "));
  const std::string cpu_note = FingerprintNote(same_engine);
  EXPECT_NE(cpu_note.find("differs in: cpu)"), std::string::npos) << cpu_note;
  EXPECT_NE(cpu_note.find("any difference below is a defect"), std::string::npos) << cpu_note;
}

}  // namespace
}  // namespace forage
