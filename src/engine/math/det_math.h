// Elementary functions that give the same bits on every x86-64 CPU: SLEEF's scalar pure-C
// functions, accurate to 1 ulp (docs/determinism.md).
//
// glibc's libm picks an FMA, AVX or SSE2 variant of atan2, sin, exp, log, ... at run time from
// the CPU, and the variants differ in the last bit on a share of inputs. SLEEF's "purec"
// functions are compiled for baseline x86-64 and never dispatch on CPU features, so a result
// computed through them replays bit-exactly on another machine. Every elementary function on
// forage's result path goes through here, and the same functions stand in for ODE's libm
// imports (libm_interposition.cpp), so ODE's joint angles and rotations agree too.
#pragma once

#include "engine/math/fp_guard.h"

namespace forage::det {

// The C library's conventions for special values (NaN, infinities, signed zeros) hold for all.
double Sin(double x);
double Cos(double x);
// Sine and cosine of one argument; the same bits as Sin and Cos.
void SinCos(double x, double* sine, double* cosine);
double Atan(double x);             // in [-pi/2, pi/2]
double Atan2(double y, double x);  // in [-pi, pi]; Atan2(0, 0) = 0
double Asin(double x);             // NaN outside [-1, 1]
double Acos(double x);             // NaN outside [-1, 1]
double Exp(double x);              // +inf above about 709.78, 0 below about -745.13
double Log(double x);              // Log(0) = -inf; NaN below 0
double Log1p(double x);            // log(1 + x), accurate for small x; Log1p(-1) = -inf
double Log10(double x);
double Exp10(double x);
float AsinF(float x);
float AcosF(float x);

// "SLEEF 3.5.1 purec u10": which functions these are, for build fingerprints.
const char* Implementation();

}  // namespace forage::det
