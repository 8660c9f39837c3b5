#!/usr/bin/env bash
# Nothing on the result path reaches a CPU-dependent libm function. Every libm function that
# the libode the binary loads imports must be either exact in IEEE arithmetic (the same bits on
# every CPU) or defined by the forage binary itself (so that libode binds to forage's SLEEF
# definitions); and forage's own sources call no libm transcendental function directly.
# A newer libode that imports, say, `sin` fails here, naming it.
set -uo pipefail
source_dir=$1
forage=$2
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"

exact=" sqrt sqrtf sqrtl fabs fabsf fmax fmaxf fmin fminf frexp frexpf ldexp ldexpf scalbn
  nextafter nextafterf floor floorf ceil ceilf trunc truncf round roundf lround lrint rint
  nearbyint copysign copysignf fmod fmodf modf ilogb logb "
interposed=" atan2 sincos acos asin acosf asinf "

libode=$(ldd "$forage" | awk '/libode\.so/ {print $3}')
libm=$(ldd "$forage" | awk '/libm\.so/ {print $3}')
[ -n "$libode" ] && [ -n "$libm" ] && pass || fail "cannot find libode and libm in ldd $forage"
libm_names=$(nm -D --defined-only "$libm" | awk '{print $3}' | sed 's/@.*//' | sort -u)
imports=$(nm -D --undefined-only "$libode" | awk '{print $2}' | sed 's/@.*//' | sort -u)
from_libm=$(comm -12 <(echo "$imports") <(echo "$libm_names"))
[ -n "$from_libm" ] && pass || fail "libode imports nothing from libm: this check is not looking"
defined=$(nm -D --defined-only "$forage" | awk '{print $3}')
for name in $from_libm; do
  case "$exact" in *" $name "*) pass; continue ;; esac
  case "$interposed" in
    *" $name "*)
      grep -qx "$name" <<<"$defined" && pass ||
        fail "forage does not export its definition of $name, so libode would call libm's"
      ;;
    *) fail "libode imports $name from libm, which forage neither defines nor knows to be exact" ;;
  esac
done

# forage's own code: det:: only (src/engine/math/det_math.h).
# (comments stripped first; det::Name( calls are the allowed ones.)
pattern='(std::|[^a-zA-Z_:.>])(pow|exp|exp2|expm1|log|log2|log10|log1p|sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|hypot|cbrt|erf|erfc|tgamma|lgamma)\('
hits=$(grep -rn '' "$source_dir/src" --include='*.cpp' --include='*.h' | grep -v '/src/engine/math/' |
  sed -E 's#//.*$##; s#det::[A-Za-z0-9]+\(##g' | grep -E "^[^:]+:[0-9]+:.*$pattern" || true)
[ -z "$hits" ] && pass || fail "libm called directly instead of det:: :
$hits"

finish
