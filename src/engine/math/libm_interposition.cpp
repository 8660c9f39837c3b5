#include "engine/math/libm_interposition.h"

#include <atomic>

#include "engine/math/det_math.h"

// No <cmath> here: this file defines the C library's names itself.

namespace forage {
namespace {
thread_local uint64_t calls[kLibmImportCount] = {};
inline void Count(LibmImport f) {
  ++calls[static_cast<int>(f)];
}
}  // namespace
}  // namespace forage

extern "C" {

double atan2(double y, double x) noexcept {
  forage::Count(forage::LibmImport::kAtan2);
  return forage::det::Atan2(y, x);
}

void sincos(double x, double* sine, double* cosine) noexcept {
  forage::Count(forage::LibmImport::kSincos);
  forage::det::SinCos(x, sine, cosine);
}

double acos(double x) noexcept {
  forage::Count(forage::LibmImport::kAcos);
  return forage::det::Acos(x);
}

double asin(double x) noexcept {
  forage::Count(forage::LibmImport::kAsin);
  return forage::det::Asin(x);
}

float acosf(float x) noexcept {
  forage::Count(forage::LibmImport::kAcosf);
  return forage::det::AcosF(x);
}

float asinf(float x) noexcept {
  forage::Count(forage::LibmImport::kAsinf);
  return forage::det::AsinF(x);
}

}  // extern "C"

namespace forage {

const char* Name(LibmImport f) {
  switch (f) {
    case LibmImport::kAtan2:
      return "atan2";
    case LibmImport::kSincos:
      return "sincos";
    case LibmImport::kAcos:
      return "acos";
    case LibmImport::kAsin:
      return "asin";
    case LibmImport::kAcosf:
      return "acosf";
    case LibmImport::kAsinf:
      return "asinf";
  }
  return "?";
}

void* InterposedAddress(LibmImport f) {
  switch (f) {
    case LibmImport::kAtan2:
      return reinterpret_cast<void*>(&atan2);
    case LibmImport::kSincos:
      return reinterpret_cast<void*>(&sincos);
    case LibmImport::kAcos:
      return reinterpret_cast<void*>(&acos);
    case LibmImport::kAsin:
      return reinterpret_cast<void*>(&asin);
    case LibmImport::kAcosf:
      return reinterpret_cast<void*>(&acosf);
    case LibmImport::kAsinf:
      return reinterpret_cast<void*>(&asinf);
  }
  return nullptr;
}

uint64_t InterposedCalls(LibmImport f) {
  return calls[static_cast<int>(f)];
}

namespace {
std::atomic<bool> bound_in_ode{false};
}  // namespace

void DeclareLibmImportsBoundInOde() {
  bound_in_ode = true;
}

bool LibmImportsBoundInOde() {
  return bound_in_ode.load();
}

}  // namespace forage
