#!/usr/bin/env bash
# forage's per-step overhead over the bare ODE loop, as a ratio measured in one run.
# Wall time on a shared 2-core machine drifts by more than the overhead itself, so this counts
# instructions with callgrind (the same count on every run of the same binary, whatever else
# the machine does) inside BM_BareOde and BM_Evaluate only, and prints the ratio per creature
# size. Usage: bench/sim_overhead.sh [BUILD_DIR]   (needs valgrind)
set -euo pipefail
build=${1:-build}
bench=$build/bench/forage_bench_sim
[ -x "$bench" ] || { echo "sim_overhead: no $bench (build with FORAGE_BUILD_BENCH=ON)" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "sim_overhead: valgrind is not installed" >&2; exit 1; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT

# Instructions per benchmark iteration inside the named benchmark function.
instructions() {
  local filter=$1 function=$2 iterations total
  iterations=$(valgrind --tool=callgrind --toggle-collect="*${function}*" \
    --callgrind-out-file="$out" "$bench" --benchmark_filter="^${filter}\$" \
    --benchmark_min_time=0.01 2>/dev/null | awk '/^BM_/ {print $(NF-1)}')
  total=$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  echo $((total / iterations))
}

printf '%-9s %14s %14s %14s %8s %14s %8s\n' creature "bare ODE" "forage still" "forage walks" \
  ratio "ctrnn still" ratio
for blocks in 4 12; do
  bare=$(instructions "BM_BareOde/$blocks" BM_BareOde)
  still=$(instructions "BM_Evaluate/$blocks/0/0" BM_Evaluate)
  walks=$(instructions "BM_Evaluate/$blocks/1/0" BM_Evaluate)
  ctrnn=$(instructions "BM_Evaluate/$blocks/0/1" BM_Evaluate)
  printf '%-9s %14s %14s %14s %8s %14s %8s\n' "$blocks blocks" "$bare" "$still" "$walks" \
    "$(awk -v a="$still" -v b="$bare" 'BEGIN {printf "%.3f", a / b}')" "$ctrnn" \
    "$(awk -v a="$ctrnn" -v b="$bare" 'BEGIN {printf "%.3f", a / b}')"
done
echo "(instructions per 600-step simulation; ratio = forage still / bare ODE, like for like;"
echo " ctrnn still: the same network as a CTRNN, same bodies and motions)"
