#!/usr/bin/env bash
# Throughput of one experiment (the built-in demo's protocol, 2 repeats x 80 organisms x 6
# generations) on 1 process x 1 thread, 1 process x 2 threads and 2 MPI ranks x 1 thread,
# measured in one run, interleaved, median of N rounds; prints evaluations per second and
# each as a ratio of 1 x 1, and the MPI ranks' efficiency against the thread pool.
# Usage: bench/scale_out.sh [BUILD_DIR] [ROUNDS]   (a few minutes on 2 cores)
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
forage=$build/forage
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(evolve --repeats 2 --population 80 --generations 6 --seed 3)
evaluations=$((2 * 80 * 6))
run() {  # run NAME COMMAND...: prints seconds
  rm -f "$work/s.db"*
  local start end
  start=$(date +%s.%N)
  "$@" --db "$work/s.db" >/dev/null 2>&1
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
declare -A times
for _ in $(seq 1 "$rounds"); do
  times[one]+="$(run "$forage" "${args[@]}" --threads 1) "
  times[threads]+="$(run "$forage" "${args[@]}" --threads 2) "
  times[ranks]+="$(run mpirun --oversubscribe -np 2 "$forage" "${args[@]}" --threads 1) "
done
median() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
one=$(median "${times[one]}")
threads=$(median "${times[threads]}")
ranks=$(median "${times[ranks]}")
printf '%-26s %10s %14s %8s\n' configuration seconds evaluations/s "x 1x1"
for row in "1 process x 1 thread:$one" "1 process x 2 threads:$threads" "2 ranks x 1 thread:$ranks"; do
  name=${row%%:*}
  t=${row##*:}
  printf '%-26s %10.2f %14.1f %8.2f\n' "$name" "$t" "$(echo "$evaluations / $t" | bc -l)" \
    "$(echo "$one / $t" | bc -l)"
done
printf 'MPI efficiency (2 ranks x 1 thread against 1 process x 2 threads): %.2f\n' \
  "$(echo "$threads / $ranks" | bc -l)"
