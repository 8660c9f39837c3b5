#include "engine/math/det_math.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

#include "engine/math/libm_interposition.h"
#include "engine/rng/distributions.h"

namespace forage {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

uint64_t Bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// The error of `got` in units in the last place of the exact value, with glibc's long double
// (x87, 64-bit significand) functions as the exact value: their own error is about 2^-11 of a
// double ulp, far below what is measured here.
double UlpError(double got, long double exact) {
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(rounded), kInf) - std::fabs(rounded);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

struct Case {
  const char* name;
  std::function<double(double)> det;
  std::function<long double(long double)> exact;
  double lo, hi;
};

// SLEEF's u10 functions promise at most 1 ulp; checked over 20,000 inputs per function.
TEST(DetMath, EveryFunctionIsAccurateToOneUlp) {
  const Case cases[] = {
      {"Sin", det::Sin, [](long double x) { return sinl(x); }, -100, 100},
      {"Cos", det::Cos, [](long double x) { return cosl(x); }, -100, 100},
      {"Atan", det::Atan, [](long double x) { return atanl(x); }, -50, 50},
      {"Asin", det::Asin, [](long double x) { return asinl(x); }, -1, 1},
      {"Acos", det::Acos, [](long double x) { return acosl(x); }, -1, 1},
      {"Exp", det::Exp, [](long double x) { return expl(x); }, -700, 700},
      {"Log", det::Log, [](long double x) { return logl(x); }, 1e-300, 1e300},
      {"Log1p", det::Log1p, [](long double x) { return log1pl(x); }, -0.999, 10},
      {"Log10", det::Log10, [](long double x) { return log10l(x); }, 1e-9, 1e9},
      {"Exp10", det::Exp10, [](long double x) { return exp10l(x); }, -300, 300},
  };
  RandomStream stream(7, Purpose::kTest);
  for (const Case& c : cases) {
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
      const double x = UniformReal(stream, c.lo, c.hi);
      const double e = UlpError(c.det(x), c.exact(x));
      if (e > worst) worst = e;
      ASSERT_LE(e, 1.0) << c.name << "(" << x << ")";
    }
    EXPECT_GT(worst, 0.0) << c.name << " is never inexact: the reference is not independent";
  }
}

TEST(DetMath, Atan2IsAccurateToOneUlpInEveryQuadrant) {
  RandomStream stream(8, Purpose::kTest);
  for (int i = 0; i < 20000; ++i) {
    const double y = UniformReal(stream, -10, 10), x = UniformReal(stream, -10, 10);
    ASSERT_LE(UlpError(det::Atan2(y, x), atan2l(y, x)), 1.0) << y << ", " << x;
  }
}

TEST(DetMath, SinCosGivesTheBitsOfSinAndCos) {
  RandomStream stream(9, Purpose::kTest);
  for (int i = 0; i < 1000; ++i) {
    const double x = UniformReal(stream, -1e4, 1e4);
    double s = 0, c = 0;
    det::SinCos(x, &s, &c);
    ASSERT_EQ(Bits(s), Bits(det::Sin(x)));
    ASSERT_EQ(Bits(c), Bits(det::Cos(x)));
  }
}

// The C library's conventions, which ODE and forage's fitness rely on.
TEST(DetMath, SpecialValues) {
  EXPECT_EQ(det::Log(1.0), 0.0);
  EXPECT_EQ(det::Log(0.0), -kInf);
  EXPECT_TRUE(std::isnan(det::Log(-1.0)));
  EXPECT_TRUE(std::isnan(det::Log(kNaN)));
  EXPECT_EQ(det::Log(kInf), kInf);
  EXPECT_EQ(det::Log1p(-1.0), -kInf);
  EXPECT_TRUE(std::isnan(det::Log1p(-2.0)));
  EXPECT_EQ(Bits(det::Log1p(-0.0)), Bits(-0.0));
  EXPECT_EQ(det::Exp(0.0), 1.0);
  EXPECT_EQ(det::Exp(710.0), kInf);
  EXPECT_EQ(det::Exp(-746.0), 0.0);
  EXPECT_EQ(det::Exp(-kInf), 0.0);
  EXPECT_EQ(det::Sin(0.0), 0.0);
  EXPECT_EQ(Bits(det::Sin(-0.0)), Bits(-0.0));
  EXPECT_EQ(det::Cos(0.0), 1.0);
  EXPECT_TRUE(std::isnan(det::Sin(kInf)));
  EXPECT_TRUE(std::isnan(det::Cos(kNaN)));
  EXPECT_EQ(det::Atan2(0.0, 0.0), 0.0);
  EXPECT_EQ(det::Atan2(0.0, -1.0), M_PI);
  EXPECT_EQ(det::Atan2(-0.0, -1.0), -M_PI);
  EXPECT_EQ(det::Atan2(1.0, 0.0), M_PI / 2);
  EXPECT_EQ(det::Atan2(kInf, kInf), M_PI / 4);
  EXPECT_TRUE(std::isnan(det::Asin(1.5)));
  EXPECT_TRUE(std::isnan(det::Acos(-1.5)));
  EXPECT_EQ(det::Acos(1.0), 0.0);
  EXPECT_EQ(det::Asin(1.0), M_PI / 2);
}

// Exactly representable results come out exact.
TEST(DetMath, HandValues) {
  EXPECT_EQ(det::Log10(1000.0), 3.0);
  EXPECT_EQ(det::Exp10(2.0), 100.0);
  EXPECT_EQ(det::Log(std::exp(1.0)), 1.0);
  EXPECT_EQ(det::Sin(M_PI / 6), 0.49999999999999994);  // pi/6 rounded down, sin of it
  EXPECT_EQ(det::Cos(M_PI), -1.0);
  EXPECT_EQ(det::Atan(1.0), M_PI / 4);
}

// The bits themselves (each is also the correctly rounded value): what stored results were
// computed with, on any CPU.
TEST(DetMath, PinnedBits) {
  EXPECT_EQ(Bits(det::Log(0.5)), 0xbfe62e42fefa39efULL);
  EXPECT_EQ(Bits(det::Log(10.0)), 0x40026bb1bbb55516ULL);
  EXPECT_EQ(Bits(det::Log(1e-300)), 0xc085963447f87fb5ULL);
  EXPECT_EQ(Bits(det::Log(123456.789)), 0x40277281cad8a844ULL);
  EXPECT_EQ(Bits(det::Sin(1.0)), 0x3feaed548f090ceeULL);
  EXPECT_EQ(Bits(det::Atan2(0.3, -0.7)), 0x4005e4c36ca0118aULL);
  EXPECT_EQ(Bits(det::Exp(-2.5)), 0x3fb50385c094f425ULL);
}

// What libode calls by the C names reaches det:: (the dynamic linker's view of the name).
TEST(LibmInterposition, TheCNamesAreForagesAndGiveDetBits) {
  using D1 = double (*)(double);
  auto atan2_fn = reinterpret_cast<double (*)(double, double)>(dlsym(RTLD_DEFAULT, "atan2"));
  auto sincos_fn =
      reinterpret_cast<void (*)(double, double*, double*)>(dlsym(RTLD_DEFAULT, "sincos"));
  auto acos_fn = reinterpret_cast<D1>(dlsym(RTLD_DEFAULT, "acos"));
  auto asin_fn = reinterpret_cast<D1>(dlsym(RTLD_DEFAULT, "asin"));
  auto acosf_fn = reinterpret_cast<float (*)(float)>(dlsym(RTLD_DEFAULT, "acosf"));
  auto asinf_fn = reinterpret_cast<float (*)(float)>(dlsym(RTLD_DEFAULT, "asinf"));
  ASSERT_EQ(reinterpret_cast<void*>(atan2_fn), InterposedAddress(LibmImport::kAtan2));
  ASSERT_EQ(reinterpret_cast<void*>(sincos_fn), InterposedAddress(LibmImport::kSincos));
  ASSERT_EQ(reinterpret_cast<void*>(acos_fn), InterposedAddress(LibmImport::kAcos));
  ASSERT_EQ(reinterpret_cast<void*>(asin_fn), InterposedAddress(LibmImport::kAsin));
  ASSERT_EQ(reinterpret_cast<void*>(acosf_fn), InterposedAddress(LibmImport::kAcosf));
  ASSERT_EQ(reinterpret_cast<void*>(asinf_fn), InterposedAddress(LibmImport::kAsinf));
  RandomStream stream(10, Purpose::kTest);
  const uint64_t before = InterposedCalls(LibmImport::kAtan2);
  for (int i = 0; i < 1000; ++i) {
    const double a = UniformReal(stream, -3, 3), b = UniformReal(stream, -1, 1);
    ASSERT_EQ(Bits(atan2_fn(a, b)), Bits(det::Atan2(a, b)));
    double s = 0, c = 0;
    sincos_fn(a, &s, &c);
    ASSERT_EQ(Bits(s), Bits(det::Sin(a)));
    ASSERT_EQ(Bits(c), Bits(det::Cos(a)));
    ASSERT_EQ(Bits(acos_fn(b)), Bits(det::Acos(b)));
    ASSERT_EQ(Bits(asin_fn(b)), Bits(det::Asin(b)));
    ASSERT_EQ(acosf_fn(static_cast<float>(b)), det::AcosF(static_cast<float>(b)));
    ASSERT_EQ(asinf_fn(static_cast<float>(b)), det::AsinF(static_cast<float>(b)));
  }
  EXPECT_EQ(InterposedCalls(LibmImport::kAtan2), before + 1000);
}

// glibc's own atan2 (not the interposed name) is a different function: the interposition
// is what the tests above observe, not an accident of glibc agreeing with SLEEF.
TEST(LibmInterposition, GlibcsAtan2IsStillThereAndDiffersSomewhere) {
  void* libm = dlopen("libm.so.6", RTLD_NOW | RTLD_NOLOAD);
  if (libm == nullptr) libm = dlopen("libm.so.6", RTLD_NOW);
  ASSERT_NE(libm, nullptr);
  auto glibc_atan2 = reinterpret_cast<double (*)(double, double)>(dlsym(libm, "atan2"));
  ASSERT_NE(reinterpret_cast<void*>(glibc_atan2), InterposedAddress(LibmImport::kAtan2));
  RandomStream stream(11, Purpose::kTest);
  int differ = 0;
  for (int i = 0; i < 100000; ++i) {
    const double a = UniformReal(stream, -3, 3), b = UniformReal(stream, -3, 3);
    const double g = glibc_atan2(a, b);
    ASSERT_LE(UlpError(g, atan2l(a, b)), 1.0);
    if (Bits(g) != Bits(det::Atan2(a, b))) ++differ;
  }
  EXPECT_GT(differ, 0);
}

TEST(DetMath, NamesItsImplementation) {
  EXPECT_EQ(std::string(det::Implementation()), "SLEEF 3.5.1 purec u10");
}

}  // namespace
}  // namespace forage
