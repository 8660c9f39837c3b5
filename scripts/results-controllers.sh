#!/usr/bin/env bash
# Sims brain against CTRNN brain on the same protocols, seeds and budgets (docs/results.md):
#  1. locomotion: scripts/results-locomotion.sh with each description;
#  2. steering: scripts/results-steering.sh with each description (the steering assay);
#  3. food absorbed: the built-in demo (experiments/demo/default.toml and its CTRNN twin
#     experiments/demo/ctrnn.toml) with seeds 1-5; each final best re-evaluated on the demo's
#     protocol (2 directions, 3 foods 4 m away, 5 % noise, 10 s timers) on seed 99, which none
#     evolved on: foods absorbed of 6, and fitness.
# Usage: scripts/results-controllers.sh [FOLDER]   (about ten minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
forage=${FORAGE:-build/forage}
out=${1:-results-controllers}
mkdir -p "$out"
for brain in sims ctrnn; do
  desc=""
  [ "$brain" = ctrnn ] && desc=descriptions/ctrnn-walker.desc
  echo "== $brain: locomotion"
  FORAGE_DESCRIPTION=$desc scripts/results-locomotion.sh "$out/locomotion-$brain.db" | tail -1
  echo "== $brain: steering"
  rm -f "$out/steering-$brain.db" "$out/steering-$brain.db-wal" "$out/steering-$brain.db-shm"
  FORAGE_DESCRIPTION=$desc scripts/results-steering.sh experiments/demo/stage1.toml 10 "" \
    "$out/steering-$brain.db" | sed -n '2,12p'
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '== food absorbed by the demo'"'"'s final best, seed 99\nseed  sims_foods  sims_fitness  ctrnn_foods  ctrnn_fitness\n'
for seed in 1 2 3 4 5; do
  line="$seed"
  for brain in sims ctrnn; do
    db="$out/demo-$brain-$seed.db"
    rm -f "$db" "$db-wal" "$db-shm"
    config=experiments/demo/default.toml
    [ "$brain" = ctrnn ] && config=experiments/demo/ctrnn.toml
    $forage evolve --config "$config" --seed "$seed" --db "$db" > /dev/null 2>&1
    id=$($forage sql "SELECT organism_id FROM evaluations WHERE generation = (SELECT MAX(generation) FROM evaluations) ORDER BY fitness DESC, organism_id LIMIT 1" --db "$db" | tail -1)
    $forage show "$id" --genome --db "$db" > "$tmp/g"
    json=$($forage eval "$tmp/g" --directions 2 --foods 3 --food-distance 4 --noise 0.05 --timer 10 --seed 99 --json)
    foods=$(echo "$json" | grep -o '"foods_absorbed": [0-9]*' | awk '{s += $2} END {print s + 0}')
    fitness=$(echo "$json" | grep -o '"fitness": [-0-9.e+]*' | head -1 | awk '{printf "%.3g", $2}')
    line="$line  $foods  $fitness"
  done
  echo "$line"
done
