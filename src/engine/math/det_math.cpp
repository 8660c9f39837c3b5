#include "engine/math/det_math.h"

#include <cmath>
#include <limits>

namespace forage::det {

double Log(double x) {
  if (std::isnan(x) || x < 0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0) return -std::numeric_limits<double>::infinity();
  if (std::isinf(x)) return x;

  // x = m * 2^e with m in [sqrt(1/2), sqrt(2)); frexp is exact bit manipulation.
  int e = 0;
  double m = std::frexp(x, &e);  // m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    e -= 1;
  }
  // log(m) = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + ...), s = (m - 1) / (m + 1), |s| < 0.1716,
  // so twelve terms leave a truncation error below 1e-19 relative.
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double series = 1.0 / 23.0;
  series = 1.0 / 21.0 + s2 * series;
  series = 1.0 / 19.0 + s2 * series;
  series = 1.0 / 17.0 + s2 * series;
  series = 1.0 / 15.0 + s2 * series;
  series = 1.0 / 13.0 + s2 * series;
  series = 1.0 / 11.0 + s2 * series;
  series = 1.0 / 9.0 + s2 * series;
  series = 1.0 / 7.0 + s2 * series;
  series = 1.0 / 5.0 + s2 * series;
  series = 1.0 / 3.0 + s2 * series;
  const double log_m = 2.0 * s + 2.0 * s * (s2 * series);

  // ln 2 split so that e * kLn2High is exact for every exponent.
  constexpr double kLn2High = 6.93147180369123816490e-01;
  constexpr double kLn2Low = 1.90821492927058770002e-10;
  const double exponent = static_cast<double>(e);
  return exponent * kLn2High + (log_m + exponent * kLn2Low);
}

namespace {

// Taylor polynomials on |r| <= pi/4, where the first omitted term is below 1e-19.
double SinKernel(double r) {
  const double r2 = r * r;
  double p = -1.0 / 121645100408832000.0;  // -1/19!
  p = 1.0 / 355687428096000.0 + r2 * p;    // 1/17!
  p = -1.0 / 1307674368000.0 + r2 * p;     // -1/15!
  p = 1.0 / 6227020800.0 + r2 * p;         // 1/13!
  p = -1.0 / 39916800.0 + r2 * p;          // -1/11!
  p = 1.0 / 362880.0 + r2 * p;             // 1/9!
  p = -1.0 / 5040.0 + r2 * p;              // -1/7!
  p = 1.0 / 120.0 + r2 * p;                // 1/5!
  p = -1.0 / 6.0 + r2 * p;                 // -1/3!
  return r + r * (r2 * p);
}

double CosKernel(double r) {
  const double r2 = r * r;
  double p = -1.0 / 6402373705728000.0;  // -1/18!
  p = 1.0 / 20922789888000.0 + r2 * p;   // 1/16!
  p = -1.0 / 87178291200.0 + r2 * p;     // -1/14!
  p = 1.0 / 479001600.0 + r2 * p;        // 1/12!
  p = -1.0 / 3628800.0 + r2 * p;         // -1/10!
  p = 1.0 / 40320.0 + r2 * p;            // 1/8!
  p = -1.0 / 720.0 + r2 * p;             // -1/6!
  p = 1.0 / 24.0 + r2 * p;               // 1/4!
  p = -0.5 + r2 * p;                     // -1/2!
  return 1.0 + r2 * p;
}

// x = k * pi/2 + r with |r| <= pi/4 (about); returns k mod 4.
int ReduceQuarterPi(double x, double* r) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  // pi/2 in three parts of 33 bits each (fdlibm), so k * part is exact for |k| < 2^20.
  constexpr double kPio2Part1 = 1.57079632673412561417e+00;
  constexpr double kPio2Part2 = 6.07710050630396597660e-11;
  constexpr double kPio2Part3 = 2.02226624871116645580e-21;
  const double k = std::floor(x * kTwoOverPi + 0.5);
  *r = ((x - k * kPio2Part1) - k * kPio2Part2) - k * kPio2Part3;
  const double quadrant = k - 4.0 * std::floor(k / 4.0);
  return static_cast<int>(quadrant);
}

}  // namespace

double Sin(double x) {
  if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  double r = 0;
  switch (ReduceQuarterPi(x, &r)) {
    case 0:
      return SinKernel(r);
    case 1:
      return CosKernel(r);
    case 2:
      return -SinKernel(r);
    default:
      return -CosKernel(r);
  }
}

double Cos(double x) {
  if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
  double r = 0;
  switch (ReduceQuarterPi(x, &r)) {
    case 0:
      return CosKernel(r);
    case 1:
      return -SinKernel(r);
    case 2:
      return -CosKernel(r);
    default:
      return SinKernel(r);
  }
}

double Exp(double x) {
  if (std::isnan(x)) return x;
  if (x > 709.782712893384) return std::numeric_limits<double>::infinity();
  if (x < -745.1332191019412) return 0.0;
  // x = k ln2 + r, |r| <= ln2 / 2; e^x = 2^k e^r, with ln 2 split so k * kLn2High is exact.
  constexpr double kLn2High = 6.93147180369123816490e-01;
  constexpr double kLn2Low = 1.90821492927058770002e-10;
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  const double k = std::floor(x * kInvLn2 + 0.5);
  const double r = (x - k * kLn2High) - k * kLn2Low;
  // Taylor to r^14 / 14!: the first omitted term is below 4e-18 for |r| <= 0.347.
  double p = 1.0 / 87178291200.0;  // 1/14!
  p = 1.0 / 6227020800.0 + r * p;  // 1/13!
  p = 1.0 / 479001600.0 + r * p;
  p = 1.0 / 39916800.0 + r * p;
  p = 1.0 / 3628800.0 + r * p;
  p = 1.0 / 362880.0 + r * p;
  p = 1.0 / 40320.0 + r * p;
  p = 1.0 / 5040.0 + r * p;
  p = 1.0 / 720.0 + r * p;
  p = 1.0 / 120.0 + r * p;
  p = 1.0 / 24.0 + r * p;
  p = 1.0 / 6.0 + r * p;
  p = 0.5 + r * p;
  p = 1.0 + r * p;
  const double er = 1.0 + r * p;
  // ldexp is exact scaling by a power of two; split k so neither factor overflows early.
  const int ki = static_cast<int>(k);
  if (ki > 1000) return std::ldexp(std::ldexp(er, ki - 1000), 1000);
  if (ki < -1000) return std::ldexp(std::ldexp(er, ki + 1000), -1000);
  return std::ldexp(er, ki);
}

double Log1p(double x) {
  if (std::isnan(x) || x < -1.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == -1.0) return -std::numeric_limits<double>::infinity();
  const double u = 1.0 + x;
  if (u == 1.0) return x;
  // Corrects the rounding of 1 + x (Goldberg's identity).
  return Log(u) * (x / (u - 1.0));
}

double Atan(double x) {
  if (std::isnan(x)) return x;
  constexpr double kPiOver2 = 1.57079632679489661923;
  constexpr double kPiOver6 = 0.52359877559829887308;
  constexpr double kSqrt3 = 1.73205080756887729353;
  constexpr double kTanPiOver12 = 0.26794919243112270647;
  const bool negative = x < 0;
  double a = negative ? -x : x;
  bool inverted = false;
  if (a > 1.0) {
    a = 1.0 / a;  // atan(a) = pi/2 - atan(1/a); 1/inf = 0 gives pi/2
    inverted = true;
  }
  bool shifted = false;
  if (a > kTanPiOver12) {
    a = (a * kSqrt3 - 1.0) / (a + kSqrt3);  // atan(a) = pi/6 + atan(that)
    shifted = true;
  }
  // Taylor series on |a| <= tan(pi/12): 16 terms leave an error below 1e-19.
  const double a2 = a * a;
  double p = -1.0 / 31.0;
  for (int n = 14; n >= 1; --n) {
    p = (n % 2 == 0 ? 1.0 : -1.0) / static_cast<double>(2 * n + 1) + a2 * p;
  }
  double result = a + a * (a2 * p);
  if (shifted) result += kPiOver6;
  if (inverted) result = kPiOver2 - result;
  return negative ? -result : result;
}

double Atan2(double y, double x) {
  constexpr double kPi = 3.14159265358979323846;
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0 && y == 0.0) return 0.0;
  if (x == 0.0) return y > 0 ? kPi / 2 : -kPi / 2;
  const double base = Atan(y / x);
  if (x > 0) return base;
  return y >= 0 ? base + kPi : base - kPi;
}

}  // namespace forage::det
