#!/usr/bin/env bash
# Throughput of a batch of worlds (forage world --seeds 1-4: the built-in world of the
# quickstart's steerer, 120 s each) on 1 process x 1 thread, 1 process x 2 threads and 2 MPI
# ranks x 1 thread, measured in one run, interleaved, median of N rounds; prints simulated
# world-seconds per wall second and each as a ratio of 1 x 1. Every configuration must give
# the same store (its content hash is printed, and checked).
# Usage: bench/world_batch.sh [BUILD_DIR] [ROUNDS]   (a few minutes on 2 cores)
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
forage=$(cd "$build" && pwd)/forage
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/../examples/foragers/stage1-forager-56545.genome" "$work/steerer.genome"
sed -e 's/^seed = "best"/seed = ""\ngenome = "steerer.genome"/' \
  "$here/../experiments/world/default.toml" > "$work/steerer.toml"
args=(world --config "$work/steerer.toml" --seeds 1-4 --seconds "${SECONDS_PER_WORLD:-120}")
world_seconds=$((4 * ${SECONDS_PER_WORLD:-120}))
run() {  # run COMMAND...: prints seconds
  rm -f "$work/s.db"*
  local start end
  start=$(date +%s.%N)
  "$@" --db "$work/s.db" >/dev/null 2>&1
  end=$(date +%s.%N)
  # run is called in $(...): its hash goes to a file, not a variable of the caller
  "$forage" verify --db "$work/s.db" | sed -n 's/^content hash.*: //p' >>"$work/hashes"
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
printf '%-26s %10s %18s %8s\n' configuration seconds "world-s per s" "x 1x1"
for row in "1 process x 1 thread:$one" "1 process x 2 threads:$threads" "2 ranks x 1 thread:$ranks"; do
  name=${row%%:*}
  t=${row##*:}
  printf '%-26s %10.2f %18.2f %8.2f\n' "$name" "$t" "$(echo "$world_seconds / $t" | bc -l)" \
    "$(echo "$one / $t" | bc -l)"
done
distinct=$(sort -u "$work/hashes")
echo "content hash of every store: $distinct"
[ "$(wc -l <<<"$distinct")" = 1 ]
