// Compile-time refusal of the code generation that changes floating-point results between
// machines or builds (docs/determinism.md). The build passes -ffp-contract=off -mno-fma; this
// header makes any other configuration fail to compile rather than give other bits.
#pragma once

#if defined(__FMA__) || defined(__FMA4__)
#error "forage must be compiled without FMA instructions (-mno-fma): they change result bits"
#endif
#if defined(__FAST_MATH__) || defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "forage must be compiled without fast-math options: they change result bits"
#endif
#if defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ != 0
#error "forage needs SSE2 floating point (no x87 excess precision): -mfpmath=387 changes bits"
#endif
