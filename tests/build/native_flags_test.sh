#!/usr/bin/env bash
# Build flags cannot change results. A second build of the engine with -march=native -mfma -O3
# (every instruction this CPU has, FMA asked for explicitly) must evaluate random genomes to the
# same bits as the ordinary build; the build must show it switched FMA off after the user's
# flags; and fast-math flags must be refused at configure time, naming the flag.
set -uo pipefail
source_dir=$1
forage=$2
golden_probe=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"

genomes=()
for s in $(seq 1 30); do
  "$forage" genome random --seed "$s" >"$work/g$s.genome"
  genomes+=("$work/g$s.genome")
done
genomes+=("$source_dir/tests/data/reference-walker.genome")
"$golden_probe" "${genomes[@]}" >"$work/ordinary.txt" 2>"$work/ordinary.flags" ||
  fail "the ordinary build's probe failed"

if cmake -S "$source_dir" -B "$work/native" -DCMAKE_BUILD_TYPE=Release \
  "-DCMAKE_CXX_FLAGS=-march=native -mtune=native -mfma -O3" -DFORAGE_BUILD_BENCH=OFF \
  >"$work/configure.log" 2>&1; then
  pass
  if cmake --build "$work/native" --target golden_probe -j 2 >"$work/build.log" 2>&1; then
    pass
    native_probe=$work/native/tests/golden_probe
    "$native_probe" "${genomes[@]}" >"$work/native.txt" 2>"$work/native.flags" ||
      fail "the -march=native probe failed"
    cmp -s "$work/ordinary.txt" "$work/native.txt" && pass ||
      fail "-march=native gives other bits: $(diff "$work/ordinary.txt" "$work/native.txt" | head -4)"
    grep -q -- "-march=native.*-mno-fma" "$work/native.flags" && pass ||
      fail "the native build's fingerprint does not record -march=native then -mno-fma: $(cat "$work/native.flags")"
    grep -q "^target: x86-64.* avx" "$work/native.flags" && pass ||
      fail "the native build's fingerprint does not show its AVX target: $(cat "$work/native.flags")"
    [ "$(grep -c 'valid 1' "$work/ordinary.txt")" -ge 8 ] && pass ||
      fail "too few valid genomes were compared"
  else
    fail "the -march=native build failed: $(tail -5 "$work/build.log")"
  fi
else
  fail "configure with -march=native was refused: $(tail -5 "$work/configure.log")"
fi

for flag in -ffast-math -Ofast -funsafe-math-optimizations -ffinite-math-only; do
  if cmake -S "$source_dir" -B "$work/fast" "-DCMAKE_CXX_FLAGS=-O2 $flag" \
    >"$work/fast.log" 2>&1; then
    fail "configure accepted $flag"
  else
    grep -q -- "$flag changes floating-point results" "$work/fast.log" && pass ||
      fail "the refusal of $flag does not name it: $(tail -3 "$work/fast.log")"
  fi
  rm -rf "$work/fast"
done

finish
