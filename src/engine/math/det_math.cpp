#include "engine/math/det_math.h"

#include <sleef.h>

namespace forage::det {

// Only the *purec* entry points: SLEEF's unsuffixed and dispatching functions pick AVX2/FMA
// code by CPU, which is exactly the dependence these functions exist to remove.
double Sin(double x) {
  return Sleef_sind1_u10purec(x);
}
double Cos(double x) {
  return Sleef_cosd1_u10purec(x);
}
void SinCos(double x, double* sine, double* cosine) {
  *sine = Sleef_sind1_u10purec(x);
  *cosine = Sleef_cosd1_u10purec(x);
}
double Atan(double x) {
  return Sleef_atand1_u10purec(x);
}
double Atan2(double y, double x) {
  return Sleef_atan2d1_u10purec(y, x);
}
double Asin(double x) {
  return Sleef_asind1_u10purec(x);
}
double Acos(double x) {
  return Sleef_acosd1_u10purec(x);
}
double Exp(double x) {
  return Sleef_expd1_u10purec(x);
}
double Log(double x) {
  return Sleef_logd1_u10purec(x);
}
double Log1p(double x) {
  return Sleef_log1pd1_u10purec(x);
}
double Log10(double x) {
  return Sleef_log10d1_u10purec(x);
}
double Exp10(double x) {
  return Sleef_exp10d1_u10purec(x);
}
float AsinF(float x) {
  return Sleef_asinf1_u10purec(x);
}
float AcosF(float x) {
  return Sleef_acosf1_u10purec(x);
}

#define FORAGE_STRINGIFY_(x) #x
#define FORAGE_STRINGIFY(x) FORAGE_STRINGIFY_(x)
const char* Implementation() {
  return "SLEEF " FORAGE_STRINGIFY(SLEEF_VERSION_MAJOR) "." FORAGE_STRINGIFY(
      SLEEF_VERSION_MINOR) "." FORAGE_STRINGIFY(SLEEF_VERSION_PATCHLEVEL) " purec u10";
}

}  // namespace forage::det
