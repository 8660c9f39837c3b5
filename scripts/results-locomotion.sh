#!/usr/bin/env bash
# Evidence that locomotion evolves (docs/results.md): runs experiments/demo/locomotion.toml
# (10 repeats, 21 generations) into a store, then re-evaluates each repeat's best organism of
# generations 0, 10 and 20 for one 10 s simulation with the food ahead, on a seed none of them
# evolved on, and reports how far it got *toward* the food (metres closer; negative: it moved
# away) and that approach as a speed over the 10 s.
# Usage: scripts/results-locomotion.sh [STORE]   (about two minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
forage=${FORAGE:-build/forage}
# FORAGE_DESCRIPTION=FILE evolves genomes of that description (for example
# descriptions/ctrnn-walker.desc, the CTRNN brain) under the same protocol, seeds and budget.
db=${1:-results-locomotion.db}
rm -f "$db" "$db-wal" "$db-shm"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
config=experiments/demo/locomotion.toml
if [ -n "${FORAGE_DESCRIPTION:-}" ]; then
  sed "s#^\[experiment\]\$#[experiment]\ndescription = \"$FORAGE_DESCRIPTION\"#" "$config" > "$tmp/config.toml"
  config=$tmp/config.toml
fi
$forage evolve --config "$config" --db "$db" > /dev/null 2>&1
moved=0
runs=$($forage sql "SELECT id FROM runs ORDER BY id" --db "$db" | tail -n +2)
printf 'run  gen0_toward_m  gen10_toward_m  gen20_toward_m  gen20_m_per_s\n'
for run in $runs; do
  line="$run"
  for g in 0 10 20; do
    id=$($forage sql "SELECT organism_id FROM evaluations WHERE run_id = $run AND generation = $g ORDER BY fitness DESC, organism_id LIMIT 1" --db "$db" | tail -1)
    $forage show "$id" --genome --db "$db" > "$tmp/g"
    d=$($forage eval "$tmp/g" --directions 1 --foods 1 --timer 10 --seed 99 --json \
        | grep -o '"first_food_start_distance": [0-9.e+-]*, "first_food_end_distance": [0-9.e+-]*' \
        | head -1 | awk '{gsub(",", ""); print $2 - $4}')
    line="$line  $(printf '%.2f' "${d:-0}")"
    if [ "$g" = 20 ]; then
      line="$line  $(awk "BEGIN {printf \"%.3f\", ${d:-0} / 10}")"
      if awk "BEGIN {exit !(${d:-0} >= 1.0)}"; then moved=$((moved + 1)); fi
    fi
  done
  echo "$line"
done
echo "repeats whose generation-20 best gets at least 1 m closer to the food in 10 s: $moved of $(echo "$runs" | wc -w)"
