// Elementary functions of forage's own, built from + - * / and exact bit operations only.
//
// glibc selects FMA or non-FMA variants of log, exp, sin, ... at run time, and they differ
// in the last bit on a small share of inputs (docs/determinism.md). A result that must replay
// bit-exactly on another x86-64 CPU therefore cannot call them. These are accurate to a few
// ulps; their point is that they give the same bits everywhere.
#pragma once

namespace forage::det {

// Natural logarithm. Log(0) = -inf; Log(x < 0) and Log(NaN) = NaN; Log(+inf) = +inf.
double Log(double x);

// Sine and cosine, with Cody-Waite reduction by pi/2: accurate to a few ulps for
// |x| < 1e6, deterministic (though less accurate) beyond. Non-finite x gives NaN.
double Sin(double x);
double Cos(double x);

// e^x: overflows to +inf above about 709.78, underflows to 0 below about -745.
double Exp(double x);
// log(1 + x), accurate for small x. Log1p(-1) = -inf; below -1, NaN.
double Log1p(double x);
// Arctangent in [-pi/2, pi/2].
double Atan(double x);
// The angle of (x, y) in [-pi, pi], following the C library's conventions for signs and
// zeros of finite arguments. Atan2(0, 0) = 0.
double Atan2(double y, double x);

}  // namespace forage::det
