// Elementary functions of forage's own, built from + - * / and exact bit operations only.
//
// glibc selects FMA or non-FMA variants of log, exp, sin, ... at run time, and they differ
// in the last bit on a small share of inputs (ODE-NOTES.md). A result that must replay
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

}  // namespace forage::det
