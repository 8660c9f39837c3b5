#!/usr/bin/env bash
# Wall time of foraging maps (60 s timers, 2 threads), for each genome given, by this build and,
# when given, by a baseline build (for instance one before engine version 4, whose cells ran to
# the end of their timers), in the same run; prints seconds, the share of cells whose food was
# reached, and the baseline's time as a ratio of this build's.
# Usage: bench/map_cost.sh [--baseline OLD_FORAGE] [--resolution N] FORAGE GENOME...
#   bench/map_cost.sh --baseline old/forage --resolution 101 build/forage tests/data/reference-walker.genome
set -euo pipefail
baseline=""
resolution=11
while [ $# -gt 0 ]; do
  case $1 in
    --baseline) baseline=$2; shift 2 ;;
    --resolution) resolution=$2; shift 2 ;;
    *) break ;;
  esac
done
forage=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
seconds() {  # seconds FORAGE GENOME: runs the map, prints its wall time
  local start end
  start=$(date +%s.%N)
  "$1" map "$2" --resolution "$resolution" --threads 2 --json --out "$work/map.png" >"$work/map.json" 2>/dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
printf '%-40s %6s %9s %10s %10s %7s\n' genome cells reached "this (s)" "base (s)" ratio
for genome in "$@"; do
  t=$(seconds "$forage" "$genome")
  read -r cells reached < <(python3 -c "
import json, sys
cells = json.load(open(sys.argv[1]))
print(len(cells), sum(1 for c in cells if c['absorbed']))" "$work/map.json")
  if [ -n "$baseline" ]; then
    cp "$work/map.json" "$work/this.json"
    b=$(seconds "$baseline" "$genome")
    cmp -s "$work/map.json" "$work/this.json" || echo "note: the baseline's cells differ from this build's" >&2
    printf '%-40s %6d %8.1f%% %10.1f %10.1f %7.2f\n' "$(basename "$genome")" "$cells" \
      "$(echo "100 * $reached / $cells" | bc -l)" "$t" "$b" "$(echo "$b / $t" | bc -l)"
  else
    printf '%-40s %6d %8.1f%% %10.1f %10s %7s\n' "$(basename "$genome")" "$cells" \
      "$(echo "100 * $reached / $cells" | bc -l)" "$t" - -
  fi
done
